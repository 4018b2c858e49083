#include "model/train/batch.h"

#include <algorithm>

namespace reactgan {

namespace {
// Zero-padded [B, T, dims] positions of the motions (T: the longest).
torch::Tensor pad(const std::vector<const Motion*>& motions, int64_t frames, int64_t dims) {
  torch::Tensor out = torch::zeros({static_cast<int64_t>(motions.size()), frames, dims});
  for (size_t i = 0; i < motions.size(); ++i)
    std::copy(motions[i]->positions.begin(), motions[i]->positions.end(),
              out[static_cast<int64_t>(i)].data_ptr<float>());
  return out;
}
}  // namespace

Batch make_input_batch(const std::vector<const Motion*>& a,
                       const std::vector<const float*>& starts) {
  const int64_t count = static_cast<int64_t>(a.size());
  int64_t frames = 0;
  for (const Motion* motion : a) frames = std::max<int64_t>(frames, motion->frames);
  const int64_t dims = static_cast<int64_t>(a.front()->joints) * 3;
  Batch batch;
  batch.a = pad(a, frames, dims);
  batch.mask = torch::zeros({count, frames});
  batch.lengths = torch::zeros({count}, torch::kLong);
  for (int64_t i = 0; i < count; ++i) {
    batch.mask[i].slice(0, 0, a[i]->frames).fill_(1.0f);
    batch.lengths[i] = a[i]->frames;
  }
  if (!starts.empty() && starts.front()) {
    batch.start = torch::zeros({count, dims});
    for (int64_t i = 0; i < count; ++i)
      std::copy(starts[i], starts[i] + dims, batch.start[i].data_ptr<float>());
  }
  return batch;
}

Batch make_batch(const std::vector<const Interaction*>& items, const ModelConfig& config) {
  std::vector<const Motion*> a, b;
  for (const Interaction* item : items) a.push_back(&item->a), b.push_back(&item->b);
  Batch batch = make_input_batch(a);
  batch.b = pad(b, batch.a.size(1), batch.a.size(2));
  batch.labels = torch::zeros({static_cast<int64_t>(items.size())}, torch::kLong);
  for (size_t i = 0; i < items.size(); ++i)
    batch.labels[static_cast<int64_t>(i)] = config.class_index(items[i]->label);
  batch.start = batch.b.select(1, 0).clone();  // the real B's first frame
  return batch;
}

namespace {
// The batch with change applied to each of its defined tensors.
template <typename Change>
Batch with_each_tensor(const Batch& batch, Change change) {
  Batch out;
  for (auto [from, to] : {std::pair{&batch.a, &out.a},
                          {&batch.b, &out.b},
                          {&batch.mask, &out.mask},
                          {&batch.lengths, &out.lengths},
                          {&batch.labels, &out.labels},
                          {&batch.start, &out.start}})
    if (from->defined()) *to = change(*from);
  return out;
}
}  // namespace

Batch to_device(const Batch& batch, const torch::Device& device) {
  if (device.is_cpu()) return batch;
  return with_each_tensor(batch, [&](const torch::Tensor& t) { return t.to(device); });
}

Batch repeated(const Batch& batch, int times) {
  return with_each_tensor(batch, [times](const torch::Tensor& t) {
    return torch::cat(std::vector<torch::Tensor>(times, t), 0);
  });
}

Batch with_sensor_noise(Batch batch, float sd) {
  batch.a = batch.a + sd * torch::randn_like(batch.a) * batch.mask.unsqueeze(-1);
  return batch;
}

torch::Device preferred_device() {
  return torch::cuda::is_available() ? torch::kCUDA : torch::kCPU;
}

Batch make_input_batch(const Motion& a) { return make_input_batch(std::vector<const Motion*>{&a}); }

Motion tensor_to_motion(const torch::Tensor& poses, int row, int frames, int joints, float fps) {
  Motion motion(frames, joints, fps);
  const torch::Tensor part = poses[row].slice(0, 0, frames).contiguous().to(torch::kCPU);
  std::copy(part.data_ptr<float>(), part.data_ptr<float>() + motion.positions.size(),
            motion.positions.begin());
  return motion;
}

}  // namespace reactgan
