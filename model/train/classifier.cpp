#include "model/train/classifier.h"

#include <torch/torch.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/atomic_file.h"
#include "datasets/random.h"
#include "model/train/generator.h"
#include "model/train/internal/flush_denormals.h"

namespace reactgan {

namespace {

struct ClassifierNetImpl : torch::nn::Module {
  ClassifierNetImpl(int64_t input, int64_t units, int64_t layers, int64_t classes) {
    lstm = register_module(
        "lstm",
        torch::nn::LSTM(torch::nn::LSTMOptions(input, units).num_layers(layers).batch_first(true)));
    head = register_module("head", torch::nn::Linear(units, classes));
  }
  // The penultimate layer: the last LSTM layer's state at each sequence's last frame.
  torch::Tensor features(const torch::Tensor& x, const torch::Tensor& lengths) {
    return last_valid(std::get<0>(lstm->forward(x)), lengths);
  }
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& lengths) {
    return head->forward(features(x, lengths));
  }
  torch::nn::LSTM lstm{nullptr};
  torch::nn::Linear head{nullptr};
};
TORCH_MODULE(ClassifierNet);

// [B, T, (Ja + Jb) * 3] of A and B side by side, and the lengths.
std::pair<torch::Tensor, torch::Tensor> pack(const std::vector<const Motion*>& a,
                                             const std::vector<const Motion*>& b) {
  int64_t frames = 0;
  for (const Motion* m : a) frames = std::max<int64_t>(frames, m->frames);
  const int64_t dims = a.front()->joints * 3;
  torch::Tensor x = torch::zeros({static_cast<int64_t>(a.size()), frames, 2 * dims});
  torch::Tensor lengths = torch::zeros({static_cast<int64_t>(a.size())}, torch::kLong);
  auto access = x.accessor<float, 3>();
  for (size_t i = 0; i < a.size(); ++i) {
    lengths[i] = a[i]->frames;
    for (int64_t t = 0; t < a[i]->frames; ++t)
      for (int64_t d = 0; d < dims; ++d) {
        access[i][t][d] = a[i]->positions[t * dims + d];
        access[i][t][dims + d] = b[i]->positions[t * dims + d];
      }
  }
  return {x, lengths};
}

}  // namespace

struct InteractionClassifier::Impl {
  ClassifierNet net{nullptr};
  std::vector<int> class_ids;
};

InteractionClassifier InteractionClassifier::untrained(const std::vector<const Interaction*>& data,
                                                       const std::vector<int>& class_ids,
                                                       const ClassifierOptions& options) {
  InteractionClassifier classifier;
  classifier.impl_ = std::make_shared<Impl>();
  classifier.impl_->class_ids = class_ids;
  classifier.impl_->net = ClassifierNet(2 * data.front()->a.joints * 3, options.units,
                                        options.layers, static_cast<int64_t>(class_ids.size()));
  return classifier;
}

InteractionClassifier InteractionClassifier::train(
    const std::vector<const Interaction*>& data, const std::vector<int>& class_ids,
    const ClassifierOptions& options, const std::function<void(int, double)>& on_epoch) {
  const FlushDenormals flush;  // see flush_denormals.h: gradients through saturated gates
  torch::manual_seed(options.seed);
  InteractionClassifier classifier = untrained(data, class_ids, options);
  ClassifierNet& net = classifier.impl_->net;
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(options.learning_rate));
  std::vector<const Interaction*> usable;
  for (const Interaction* item : data)
    if (std::find(class_ids.begin(), class_ids.end(), item->label) != class_ids.end())
      usable.push_back(item);
  for (int epoch = 0; epoch < options.epochs; ++epoch) {
    Random rng(derive_seed(options.seed, "classifier" + std::to_string(epoch)));
    for (size_t i = usable.size(); i > 1; --i) std::swap(usable[i - 1], usable[rng.next() % i]);
    double loss_sum = 0.0;
    int batches = 0;
    for (size_t begin = 0; begin < usable.size(); begin += options.batch_size) {
      std::vector<const Motion*> a, b;
      std::vector<int64_t> labels;
      for (size_t i = begin; i < std::min(usable.size(), begin + options.batch_size); ++i) {
        a.push_back(&usable[i]->a);
        b.push_back(&usable[i]->b);
        labels.push_back(std::find(class_ids.begin(), class_ids.end(), usable[i]->label) -
                         class_ids.begin());
      }
      auto [x, lengths] = pack(a, b);
      const torch::Tensor loss =
          torch::nn::functional::cross_entropy(net->forward(x, lengths), torch::tensor(labels));
      optimizer.zero_grad();
      loss.backward();
      optimizer.step();
      loss_sum += loss.item<double>();
      ++batches;
    }
    if (on_epoch) on_epoch(epoch + 1, loss_sum / std::max(batches, 1));
  }
  net->eval();
  return classifier;
}

std::vector<int> InteractionClassifier::predict(const std::vector<const Motion*>& a,
                                                const std::vector<const Motion*>& b) const {
  torch::NoGradGuard no_grad;
  std::vector<int> out;
  for (size_t begin = 0; begin < a.size(); begin += 64) {
    const size_t end = std::min(a.size(), begin + 64);
    auto [x, lengths] =
        pack({a.begin() + begin, a.begin() + end}, {b.begin() + begin, b.begin() + end});
    const torch::Tensor best = impl_->net->forward(x, lengths).argmax(1);
    for (int64_t i = 0; i < best.size(0); ++i)
      out.push_back(impl_->class_ids[best[i].item<int64_t>()]);
  }
  return out;
}

std::vector<std::vector<float>> InteractionClassifier::features(
    const std::vector<const Motion*>& a, const std::vector<const Motion*>& b) const {
  torch::NoGradGuard no_grad;
  std::vector<std::vector<float>> out;
  for (size_t begin = 0; begin < a.size(); begin += 64) {
    const size_t end = std::min(a.size(), begin + 64);
    auto [x, lengths] =
        pack({a.begin() + begin, a.begin() + end}, {b.begin() + begin, b.begin() + end});
    const torch::Tensor features = impl_->net->features(x, lengths).contiguous();
    for (int64_t i = 0; i < features.size(0); ++i) {
      const float* row = features[i].data_ptr<float>();
      out.emplace_back(row, row + features.size(1));
    }
  }
  return out;
}

namespace {

// FNV-1a, 64 bits: a stable hash of bytes (std::hash may differ between builds).
struct Fnv1a {
  uint64_t value = 1469598103934665603ull;
  void add(const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) value = (value ^ p[i]) * 1099511628211ull;
  }
  template <typename T>
  void add(const T& plain) {
    add(&plain, sizeof plain);
  }
  void add(const Motion& m) {
    add(m.frames), add(m.joints);
    add(m.positions.data(), m.positions.size() * sizeof(float));
  }
};

}  // namespace

std::string classifier_cache_key(const std::vector<const Interaction*>& data,
                                 const std::vector<int>& class_ids,
                                 const ClassifierOptions& options) {
  Fnv1a hash;
  for (int value : {options.units, options.layers, options.epochs, options.batch_size})
    hash.add(value);
  hash.add(options.learning_rate), hash.add(options.seed);
  for (int id : class_ids) hash.add(id);
  hash.add(data.size());
  for (const Interaction* item : data) hash.add(item->label), hash.add(item->a), hash.add(item->b);
  char key[17];
  std::snprintf(key, sizeof key, "%016llx", static_cast<unsigned long long>(hash.value));
  return key;
}

InteractionClassifier InteractionClassifier::train_or_load(
    const std::vector<const Interaction*>& data, const std::vector<int>& class_ids,
    const ClassifierOptions& options, bool* cached) {
  if (cached) *cached = false;
  if (options.cache_dir.empty()) return train(data, class_ids, options);
  namespace fs = std::filesystem;
  const fs::path path = fs::path(options.cache_dir) /
                        ("classifier-" + classifier_cache_key(data, class_ids, options) + ".pt");
  if (fs::is_regular_file(path)) {
    try {
      InteractionClassifier classifier = untrained(data, class_ids, options);
      torch::serialize::InputArchive archive;
      archive.load_from(path.string());
      classifier.impl_->net->load(archive);
      classifier.impl_->net->eval();
      if (cached) *cached = true;
      return classifier;
    } catch (const c10::Error&) {
      // Not one of ours (or cut short): train it again below, and replace it.
    }
  }
  InteractionClassifier classifier = train(data, class_ids, options);
  try {
    fs::create_directories(path.parent_path());
    std::ostringstream bytes;
    torch::serialize::OutputArchive archive;
    classifier.impl_->net->save(archive);
    archive.save_to(bytes);
    write_file_atomically(path.string(), bytes.str());
  } catch (const std::exception&) {
    // The cache only saves time: a folder that cannot be written (an installed model's)
    // means the next evaluation trains it again.
  }
  return classifier;
}

}  // namespace reactgan
