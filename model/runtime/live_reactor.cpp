#include "model/runtime/live_reactor.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/normalisation.h"
#include "core/rest_pose_start.h"
#include "model/runtime/motion_gate.h"
#include "model/runtime/reaction_pipeline.h"

namespace reactgan::runtime {

namespace {

float caller_rate(float a_fps, float model_fps) {
  if (a_fps == 0) return model_fps;
  if (!std::isfinite(a_fps) || !plausible_frame_rate(a_fps))
    throw InputError("the live reactor's frame rate " + std::to_string(a_fps) +
                     " is no frame rate reactgan accepts (0.1 to 10,000 fps; 0: the model's)");
  return a_fps;
}

}  // namespace

LiveReactor::LiveReactor(const RuntimeGenerator& generator, const float* start_world,
                         bool start_as_posed, float a_fps)
    : generator_(generator),
      a_fps_(caller_rate(a_fps, generator.shape().fps)),
      reactor_(generator),
      idle_lead_(idle_lead_frames(generator.shape().fps)),
      standing_(settle_frames(generator.shape().fps)) {
  const GeneratorShape& shape = generator.shape();
  // As react_in_world: A within 1% of the model's rate is taken as at it.
  if (std::abs(a_fps_ - shape.fps) > 0.01f * shape.fps) {
    a_to_model_.emplace(a_fps_, shape.fps, shape.dims());
    b_to_caller_.emplace(shape.fps, a_fps_, shape.dims());
    a_model_frame_.resize(static_cast<size_t>(shape.dims()));
  }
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
  frames_kept_ = frames_pushed_ = 0;
  first_a_.clear(), unseen_a_.clear(), ready_.clear();
  if (a_to_model_) {
    a_to_model_->reset();
    b_to_caller_->reset();
  }
  wait_.reset(), standing_.reset(), last_b_.clear(), before_b_.clear();
  waited_frames_ = 0;
  const GeneratorShape& shape = generator_.shape();
  // As react_in_world: B waits at its start, or at the model's default start without one.
  waiting_ = shape.conditioned && (!start_world_.empty() || !shape.default_start.empty());
  // As react_in_world: only a start-conditioned model starts from B's pose and keeps its
  // body (without a start, its first frame's); another places B itself.
  if (start_world_.empty()) {
    if (shape.conditioned) keeper_.emplace(shape.joints, a_fps_);
    return;
  }
  reactor_.set_start(start_world_.data());
  if (shape.conditioned) keeper_.emplace(pose_motion(start_world_.data(), shape.joints, a_fps_));
}

std::optional<std::vector<float>> LiveReactor::step(const float* a_world) {
  ++frames_pushed_;
  if (!a_to_model_) {
    model_step(a_world);
  } else {
    a_to_model_->push(a_world);
    while (a_to_model_->pop_into(a_model_frame_.data())) model_step(a_model_frame_.data());
  }
  return next_ready();
}

void LiveReactor::model_step(const float* a_world) {
  if (waiting_)
    while_waiting(a_world);
  else
    through(a_world);
}

void LiveReactor::through(const float* a_world) {
  if (std::optional<std::vector<float>> pose = reactor_.push(a_world)) made(std::move(*pose));
  // Only a start-conditioned model can go on from where B settles.
  if (!generator_.shape().conditioned) return;
  standing_.push(a_world, generator_.shape().dims());
  if (standing_.stood()) settle();
}

void LiveReactor::made(std::vector<float> pose) {
  before_b_ = std::move(last_b_);
  last_b_ = pose;
  ready_.push_back(std::move(pose));
}

void LiveReactor::settle() {
  // The model's frames up to A's latest, as offline the stretch ends here.
  for (std::vector<float>& pose : reactor_.finish()) made(std::move(pose));
  wait_ = WaitingB{last_b_, before_b_.empty() ? last_b_ : before_b_, generator_.shape().fps};
  waiting_ = true;
  waited_frames_ = 0;
  first_a_.clear();
  standing_.reset();
}

void LiveReactor::while_waiting(const float* a_world) {
  const int dims = generator_.shape().dims();
  if (first_a_.empty()) {
    first_a_.assign(a_world, a_world + dims);
    if (!wait_)
      wait_ = WaitingB{start_world_.empty() ? default_start_in_world() : start_world_,
                       {},
                       generator_.shape().fps};
  }
  unseen_a_.emplace_back(a_world, a_world + dims);
  if (distance_from_first(first_a_.data(), a_world, dims) >= kIdleDistance) {
    // A moves: the model starts the idle lead's frames back (or at A's first frame), as offline.
    waiting_ = false;
    start_model_where_b_waited();
    for (const std::vector<float>& frame : unseen_a_) through(frame.data());
    unseen_a_.clear();
    return;
  }
  // A has stood the idle lead's frames past the oldest unseen one: B waits at that frame.
  if (static_cast<int>(unseen_a_.size()) > idle_lead_) {
    ready_.push_back(wait_->at(waited_frames_++));
    unseen_a_.pop_front();
  }
}

std::vector<float> LiveReactor::default_start_in_world() const {
  const GeneratorShape& shape = generator_.shape();
  const NormalisingTransform by_first_a =
      normalising_transform(pose_motion(first_a_.data(), shape.joints, shape.fps));
  return invert_transform(by_first_a,
                          pose_motion(shape.default_start.data(), shape.joints, shape.fps))
      .positions;
}

void LiveReactor::start_model_where_b_waited() {
  // Once B has settled the model starts afresh from where B stands now, as react_take does
  // offline; at the opening idle too when B waited without a start (otherwise the model
  // has B's start already, or places B itself).
  if (wait_->settled()) {
    reactor_.reset();
    reactor_.set_start(wait_->at(waited_frames_).data());
  } else if (start_world_.empty() && waited_frames_ > 0) {
    reactor_.set_start(wait_->last.data());
  }
}

std::optional<std::vector<float>> LiveReactor::next_ready() {
  std::optional<std::vector<float>> pose;
  if (b_to_caller_) {
    for (std::vector<float>& made : ready_) b_to_caller_->push(std::move(made));
    ready_.clear();
    pose = b_to_caller_->pop();
  } else if (!ready_.empty()) {
    pose = std::move(ready_.front());
    ready_.pop_front();
  }
  if (pose) keep(*pose);
  return pose;
}

std::vector<std::vector<float>> LiveReactor::finish() {
  // A's last frames at the model's rate, as many as cover A's frames (as resample_motion).
  if (a_to_model_)
    for (const std::vector<float>& a_model :
         a_to_model_->finish(a_to_model_->frames_out(frames_pushed_)))
      model_step(a_model.data());
  if (waiting_ && !unseen_a_.empty()) {
    // A never moved: B waits to the end, the last frame the model's (as offline).
    for (size_t k = 0; k + 1 < unseen_a_.size(); ++k) ready_.push_back(wait_->at(waited_frames_++));
    // Offline waits out every frame: the model starts at the last, from the pose B has there.
    if (!wait_->settled()) ++waited_frames_;
    start_model_where_b_waited();
    through(unseen_a_.back().data());
    unseen_a_.clear();
  }
  waiting_ = false;
  for (std::vector<float>& pose : reactor_.finish()) ready_.push_back(std::move(pose));
  std::vector<std::vector<float>> poses;
  while (std::optional<std::vector<float>> pose = next_ready()) poses.push_back(std::move(*pose));
  // B back at the caller's rate: as many frames as A gave, the last held past the model's.
  if (b_to_caller_)
    for (std::vector<float>& pose : b_to_caller_->finish(frames_pushed_)) {
      keep(pose);
      poses.push_back(std::move(pose));
    }
  return poses;
}

void LiveReactor::keep(std::vector<float>& pose) {
  if (keeper_) keeper_->keep(pose.data());
  if (!rest_pose_.empty())
    ease_frame_out_of_rest_pose(pose.data(), rest_pose_, frames_kept_,
                                rest_pose_ease_frames(a_fps_));
  ++frames_kept_;
}

}  // namespace reactgan::runtime
