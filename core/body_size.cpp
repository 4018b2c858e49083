#include "core/body_size.h"

#include <algorithm>
#include <stdexcept>

#include "core/skeleton.h"

namespace reactgan {

namespace {
// Joints ordered so that every parent comes before its children (a breadth-first walk
// from the root; the skeleton's own order does not promise it).
std::vector<int> parents_first(const Skeleton& skeleton) {
  std::vector<int> order = {skeleton.root()};
  for (size_t i = 0; i < order.size(); ++i)
    for (int j = 0; j < skeleton.joint_count(); ++j)
      if (skeleton.parents[j] == order[i]) order.push_back(j);
  return order;
}
}  // namespace

std::vector<float> bone_lengths_at(const Motion& motion, int frame) {
  const Skeleton& skeleton = sbu_skeleton();
  std::vector<float> lengths;
  for (int j = 0; j < skeleton.joint_count(); ++j)
    if (skeleton.parents[j] >= 0)
      lengths.push_back((motion.at(frame, j) - motion.at(frame, skeleton.parents[j])).norm());
  return lengths;
}

Motion with_bone_lengths(const Motion& motion, const std::vector<float>& lengths) {
  const Skeleton& skeleton = sbu_skeleton();
  if (motion.joints != skeleton.joint_count())
    throw std::invalid_argument("with_bone_lengths: needs the 15-joint skeleton");
  std::vector<int> bone_of(skeleton.joint_count(), -1);
  for (int j = 0, bone = 0; j < skeleton.joint_count(); ++j)
    if (skeleton.parents[j] >= 0) bone_of[j] = bone++;
  if (lengths.size() != static_cast<size_t>(skeleton.joint_count() - 1))
    throw std::invalid_argument("with_bone_lengths: one length per bone");
  const std::vector<int> order = parents_first(skeleton);
  Motion out = motion;
  for (int f = 0; f < motion.frames; ++f)
    for (int j : order) {
      const int parent = skeleton.parents[j];
      if (parent < 0) continue;
      const Eigen::Vector3f bone = motion.at(f, j) - motion.at(f, parent);
      const float length = bone.norm();
      // A collapsed bone keeps its (zero) direction: nothing to point it along.
      const Eigen::Vector3f direction =
          length > 1e-6f ? Eigen::Vector3f(bone / length) : Eigen::Vector3f::Zero();
      out.at(f, j) = out.at(f, parent) + direction * lengths[bone_of[j]];
    }
  return out;
}

Motion pose_motion(const float* pose, int joints, float fps) {
  Motion motion(1, joints, fps);
  std::copy(pose, pose + static_cast<size_t>(joints) * 3, motion.positions.begin());
  return motion;
}

Motion from_start(const Motion& generated, const Motion& start, int ease_frames) {
  Motion kept = generated;
  if (generated.empty() || start.empty()) return kept;
  StartKeeper keeper(start, ease_frames);
  for (int f = 0; f < kept.frames; ++f)
    keeper.keep(kept.positions.data() + static_cast<size_t>(f) * kept.joints * 3);
  return kept;
}

int start_ease_frames(float fps) { return frames_in(kStartEaseSeconds, fps); }

Motion from_start(const Motion& generated, const Motion& start) {
  return from_start(generated, start, start_ease_frames(generated.fps));
}

Motion on_own_first_body(const Motion& generated) {
  return generated.empty() ? generated : from_start(generated, generated.slice(0, 1));
}

StartKeeper::StartKeeper(const Motion& start, int ease_frames)
    : start_(start.slice(0, 1)),
      lengths_(bone_lengths_at(start, 0)),
      joints_(start.joints),
      fps_(start.fps),
      ease_frames_(ease_frames) {}

StartKeeper::StartKeeper(const Motion& start) : StartKeeper(start, start_ease_frames(start.fps)) {}

StartKeeper::StartKeeper(int joints, float fps)
    : joints_(joints),
      fps_(fps),
      starts_at_first_pose_(true),
      ease_frames_(start_ease_frames(fps)) {}

void StartKeeper::reset() {
  frame_ = 0;
  if (starts_at_first_pose_) start_ = Motion();
}

void StartKeeper::keep(float* pose) {
  if (start_.empty()) {  // B's own first frame is its start: no offset to ease out
    start_ = pose_motion(pose, joints_, fps_);
    lengths_ = bone_lengths_at(start_, 0);
  }
  const int values = joints_ * 3;
  if (frame_ == 0) {
    first_offset_.resize(values);
    for (int i = 0; i < values; ++i) first_offset_[i] = start_.positions[i] - pose[i];
  }
  Motion frame = pose_motion(pose, start_.joints, start_.fps);
  if (frame_ < ease_frames_) {
    const float weight = 1.0f - static_cast<float>(frame_) / ease_frames_;
    for (int i = 0; i < values; ++i) frame.positions[i] += weight * first_offset_[i];
  }
  frame = with_bone_lengths(frame, lengths_);
  std::copy(frame.positions.begin(), frame.positions.end(), pose);
  ++frame_;
}

}  // namespace reactgan
