#include "train/batch.h"

#include <algorithm>

namespace reactgan {

Batch make_batch(const std::vector<const Interaction*>& items, const ModelConfig& config) {
  const int64_t count = static_cast<int64_t>(items.size());
  int64_t frames = 0;
  for (const Interaction* item : items) frames = std::max<int64_t>(frames, item->a.frames);
  const int64_t dims = static_cast<int64_t>(config.joints) * 3;
  Batch batch;
  batch.a = torch::zeros({count, frames, dims});
  batch.b = torch::zeros({count, frames, dims});
  batch.mask = torch::zeros({count, frames});
  batch.lengths = torch::zeros({count}, torch::kLong);
  batch.labels = torch::zeros({count}, torch::kLong);
  auto a = batch.a.accessor<float, 3>();
  auto b = batch.b.accessor<float, 3>();
  auto mask = batch.mask.accessor<float, 2>();
  for (int64_t i = 0; i < count; ++i) {
    const Interaction& item = *items[i];
    for (int64_t t = 0; t < item.a.frames; ++t) {
      mask[i][t] = 1.0f;
      for (int64_t d = 0; d < dims; ++d) {
        a[i][t][d] = item.a.positions[t * dims + d];
        b[i][t][d] = item.b.positions[t * dims + d];
      }
    }
    batch.lengths[i] = item.a.frames;
    batch.labels[i] = config.class_index(item.label);
  }
  return batch;
}

Batch to_device(const Batch& batch, const torch::Device& device) {
  if (device.is_cpu()) return batch;
  Batch out;
  for (auto [from, to] : {std::pair{&batch.a, &out.a},
                          {&batch.b, &out.b},
                          {&batch.mask, &out.mask},
                          {&batch.lengths, &out.lengths},
                          {&batch.labels, &out.labels}})
    if (from->defined()) *to = from->to(device);
  return out;
}

torch::Device preferred_device() {
  return torch::cuda::is_available() ? torch::kCUDA : torch::kCPU;
}

Batch make_input_batch(const Motion& a) {
  Batch batch;
  const int64_t dims = static_cast<int64_t>(a.joints) * 3;
  batch.a = torch::from_blob(const_cast<float*>(a.positions.data()), {1, a.frames, dims}).clone();
  batch.mask = torch::ones({1, a.frames});
  batch.lengths = torch::full({1}, a.frames, torch::kLong);
  return batch;
}

Motion tensor_to_motion(const torch::Tensor& poses, int row, int frames, int joints, float fps) {
  Motion motion(frames, joints, fps);
  const torch::Tensor part = poses[row].slice(0, 0, frames).contiguous().to(torch::kCPU);
  std::copy(part.data_ptr<float>(), part.data_ptr<float>() + motion.positions.size(),
            motion.positions.begin());
  return motion;
}

}  // namespace reactgan
