#pragma once
// A motion: frames x joints x 3 floats (metres, +Y up) sampled at fps.
#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace reactgan {

struct Motion {
  int frames = 0;
  int joints = 0;
  float fps = 15.0f;
  std::vector<float> positions;  // row-major [frame][joint][xyz]

  Motion() = default;
  Motion(int frame_count, int joint_count, float frames_per_second)
      : frames(frame_count),
        joints(joint_count),
        fps(frames_per_second),
        positions(static_cast<size_t>(frame_count) * joint_count * 3, 0.0f) {}

  Eigen::Map<Eigen::Vector3f> at(int frame, int joint) {
    return Eigen::Map<Eigen::Vector3f>(&positions[index(frame, joint)]);
  }
  Eigen::Map<const Eigen::Vector3f> at(int frame, int joint) const {
    return Eigen::Map<const Eigen::Vector3f>(&positions[index(frame, joint)]);
  }
  // One frame as a (joints*3) pose vector.
  Eigen::Map<const Eigen::VectorXf> pose(int frame) const {
    return Eigen::Map<const Eigen::VectorXf>(&positions[index(frame, 0)], joints * 3);
  }
  bool empty() const { return frames == 0; }
  float duration_seconds() const { return fps > 0 ? frames / fps : 0.0f; }
  // Frames [begin, begin + count) as a new motion.
  Motion slice(int begin, int count) const;
  // The first frame held for the motion's length: a person who stands still.
  Motion held_first_frame() const;

 private:
  size_t index(int frame, int joint) const {
    return (static_cast<size_t>(frame) * joints + joint) * 3;
  }
};

// Frame rates reactgan accepts anywhere (files, options, models): 0.1 to 10,000 fps. Past
// these, resampling would make billions of frames or none.
inline constexpr float kMinFrameRate = 0.1f, kMaxFrameRate = 10000.0f;
inline bool plausible_frame_rate(float fps) { return fps >= kMinFrameRate && fps <= kMaxFrameRate; }

// A time in frames at fps, rounded, at least one: the waits and eases that are times, not
// frames (a model trained at 30 fps waits as long as one trained at 15).
inline int frames_in(float seconds, float fps) {
  return std::max(1, static_cast<int>(seconds * fps + 0.5f));
}

// The motion at another frame rate: `frames` samples at t = i / fps, linearly interpolated
// (the last frame held past the end). A model trained at 15 fps must see A at 15 fps.
Motion resample_motion(const Motion& motion, float fps, int frames);
// As many frames at `fps` as cover the motion's duration (at least one).
Motion resample_motion(const Motion& motion, float fps);

}  // namespace reactgan
