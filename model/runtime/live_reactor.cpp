#include "model/runtime/live_reactor.h"

namespace reactgan::runtime {

LiveReactor::LiveReactor(const RuntimeGenerator& generator, const float* start_world)
    : generator_(generator), reactor_(generator) {
  const GeneratorShape& shape = generator.shape();
  if (start_world) start_world_.assign(start_world, start_world + shape.dims());
  reset();
}

void LiveReactor::reset() {
  reactor_.reset();
  keeper_.reset();
  if (start_world_.empty()) return;
  reactor_.set_start(start_world_.data());
  // As react_in_world: only a start-conditioned model starts from B's pose and keeps its
  // body; another places B itself.
  if (generator_.shape().conditioned)
    keeper_.emplace(
        pose_motion(start_world_.data(), generator_.shape().joints, generator_.shape().fps));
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
}

}  // namespace reactgan::runtime
