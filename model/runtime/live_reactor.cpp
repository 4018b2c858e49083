#include "model/runtime/live_reactor.h"

#include "core/rest_pose_start.h"

namespace reactgan::runtime {

LiveReactor::LiveReactor(const RuntimeGenerator& generator, const float* start_world,
                         bool start_as_posed)
    : generator_(generator), reactor_(generator) {
  const GeneratorShape& shape = generator.shape();
  if (start_world) start_world_.assign(start_world, start_world + shape.dims());
  if (start_world && shape.conditioned && !start_as_posed) {
    Motion start = pose_motion(start_world, shape.joints, shape.fps);
    rest_pose_ = replace_rest_pose(start, shape.default_start);
    start_world_ = start.positions;
  }
  reset();
}

void LiveReactor::reset() {
  reactor_.reset();
  keeper_.reset();
  frames_kept_ = 0;
  const GeneratorShape& shape = generator_.shape();
  // As react_in_world: only a start-conditioned model starts from B's pose and keeps its
  // body (without a start, its first frame's); another places B itself.
  if (start_world_.empty()) {
    if (shape.conditioned) keeper_.emplace(shape.joints, shape.fps);
    return;
  }
  reactor_.set_start(start_world_.data());
  if (shape.conditioned) keeper_.emplace(pose_motion(start_world_.data(), shape.joints, shape.fps));
}

std::optional<std::vector<float>> LiveReactor::step(const float* a_world) {
  std::optional<std::vector<float>> pose = reactor_.push(a_world);
  if (pose) keep(*pose);
  return pose;
}

std::vector<std::vector<float>> LiveReactor::finish() {
  std::vector<std::vector<float>> poses = reactor_.finish();
  for (std::vector<float>& pose : poses) keep(pose);
  return poses;
}

void LiveReactor::keep(std::vector<float>& pose) {
  if (keeper_) keeper_->keep(pose.data());
  if (!rest_pose_.empty())
    ease_frame_out_of_rest_pose(pose.data(), rest_pose_, frames_kept_,
                                rest_pose_ease_frames(generator_.shape().fps));
  ++frames_kept_;
}

}  // namespace reactgan::runtime
