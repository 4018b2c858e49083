#include "model/train/internal/decoder_frames.h"

#include <vector>

#include "core/skeleton.h"
#include "model/runtime/decoder_frame.h"

namespace reactgan {

DecoderFrames decoder_frames_of(const torch::Tensor& initial_pose, int joints, bool path_in_a) {
  const torch::Tensor pose = initial_pose.detach().to(torch::kCPU, torch::kFloat).contiguous();
  const int64_t batch = pose.size(0), dims = pose.size(1);
  torch::Tensor start = pose.clone();
  torch::Tensor placement = torch::empty({batch, runtime::DecoderFrame::kPlacementDims});
  std::vector<float> sin_yaw(batch), cos_yaw(batch), x(batch), z(batch), torso_x(batch),
      torso_z(batch);
  for (int64_t k = 0; k < batch; ++k) {
    float* row = start.data_ptr<float>() + k * dims;
    const auto frame = runtime::DecoderFrame::of_start(row, joints, path_in_a);
    frame.to_frame(row, joints);
    const auto values = frame.placement();
    std::copy(values.begin(), values.end(), placement.data_ptr<float>() + k * values.size());
    sin_yaw[k] = frame.sin_yaw, cos_yaw[k] = frame.cos_yaw, x[k] = frame.x, z[k] = frame.z;
    torso_x[k] = frame.torso_x, torso_z[k] = frame.torso_z;
  }
  const auto options = initial_pose.options().requires_grad(false);
  auto column = [&](const std::vector<float>& v, int64_t dims_after) {
    std::vector<int64_t> shape = {batch};
    shape.insert(shape.end(), dims_after, 1);
    return torch::tensor(v).view(shape).to(options);
  };
  DecoderFrames frames;
  frames.start = start.to(options), frames.placement = placement.to(options);
  frames.sin_yaw = column(sin_yaw, 2), frames.cos_yaw = column(cos_yaw, 2);
  frames.x = column(x, 2), frames.z = column(z, 2);
  frames.path_in_a = path_in_a;
  frames.torso_x = column(torso_x, 1), frames.torso_z = column(torso_z, 1);
  return frames;
}

torch::Tensor from_decoder_frames(const torch::Tensor& poses, const DecoderFrames& frames) {
  const torch::Tensor p = poses.reshape({poses.size(0), poses.size(1), -1, 3});
  const torch::Tensor bx = p.select(3, 0), by = p.select(3, 1), bz = p.select(3, 2);  // [B, T, J]
  torch::Tensor ax = bx * frames.cos_yaw + bz * frames.sin_yaw + frames.x;
  torch::Tensor az = bz * frames.cos_yaw - bx * frames.sin_yaw + frames.z;
  if (frames.path_in_a) {
    // runtime::DecoderFrame::from_frame: the torso's displacement d stays unturned.
    const torch::Tensor dx = bx.select(2, sbu::kTorso) - frames.torso_x;  // [B, T]
    const torch::Tensor dz = bz.select(2, sbu::kTorso) - frames.torso_z;
    const torch::Tensor cos_yaw = frames.cos_yaw.squeeze(2), sin_yaw = frames.sin_yaw.squeeze(2);
    ax = ax + (dx - (cos_yaw * dx + sin_yaw * dz)).unsqueeze(2);
    az = az + (dz - (cos_yaw * dz - sin_yaw * dx)).unsqueeze(2);
  }
  return torch::stack({ax, by, az}, 3).reshape(poses.sizes());
}

}  // namespace reactgan
