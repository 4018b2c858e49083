#include "bindings/python/internal/arrays.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/skeleton.h"

namespace reactgan::python {

namespace {

constexpr int kJoints = sbu::kJointCount;

std::string shape_of(const FloatArray& array) {
  std::ostringstream text;
  text << "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) text << (d ? ", " : "") << array.shape(d);
  text << (array.ndim() == 1 ? ",)" : ")");
  return text.str();
}

void require_finite(const float* values, size_t count, const std::string& what) {
  for (size_t i = 0; i < count; ++i)
    if (!std::isfinite(values[i]))
      throw InputError(what + ": frame " + std::to_string(i / (3 * kJoints)) + ", joint " +
                       std::to_string(i / 3 % kJoints) + " is not a finite number");
}

Motion copy_frames(const FloatArray& array, int frames, float fps, const std::string& what) {
  Motion motion(frames, kJoints, fps);
  require_finite(array.data(), motion.positions.size(), what);
  std::copy(array.data(), array.data() + motion.positions.size(), motion.positions.begin());
  return motion;
}

}  // namespace

Motion motion_from_array(const FloatArray& array, float fps, const std::string& what) {
  if (array.ndim() != 3 || array.shape(1) != kJoints || array.shape(2) != 3)
    throw InputError(what + ": expected an array of shape (frames, 15, 3), in metres; got " +
                     shape_of(array));
  if (array.shape(0) < 1) throw InputError(what + ": no frames");
  if (array.shape(0) > 10'000'000) throw InputError(what + ": more than 10 million frames");
  return copy_frames(array, static_cast<int>(array.shape(0)), fps, what);
}

Motion pose_from_array(const FloatArray& array, const std::string& what) {
  if (array.ndim() == 2 && array.shape(0) == kJoints && array.shape(1) == 3)
    return copy_frames(array, 1, 15.0f, what);
  if (array.ndim() == 3 && array.shape(0) >= 1 && array.shape(1) == kJoints && array.shape(2) == 3)
    return copy_frames(array, 1, 15.0f, what);  // its first frame
  throw InputError(what +
                   ": expected a pose of shape (15, 3), or frames (frames, 15, 3) whose "
                   "first is used; got " +
                   shape_of(array));
}

std::vector<float> frame_from_array(const FloatArray& array, const std::string& what) {
  const bool pose = array.ndim() == 2 && array.shape(0) == kJoints && array.shape(1) == 3;
  const bool flat = array.ndim() == 1 && array.shape(0) == 3 * kJoints;
  if (!pose && !flat)
    throw InputError(what + ": expected one frame of shape (15, 3) or (45,); got " +
                     shape_of(array));
  require_finite(array.data(), 3 * kJoints, what);
  return std::vector<float>(array.data(), array.data() + 3 * kJoints);
}

FloatArray array_from_motion(const Motion& motion) {
  FloatArray array({motion.frames, motion.joints, 3});
  std::copy(motion.positions.begin(), motion.positions.end(), array.mutable_data());
  return array;
}

FloatArray array_from_motions(const std::vector<Motion>& motions) {
  const Motion& first = motions.front();
  FloatArray array({static_cast<int>(motions.size()), first.frames, first.joints, 3});
  float* out = array.mutable_data();
  for (const Motion& motion : motions)
    out = std::copy(motion.positions.begin(), motion.positions.end(), out);
  return array;
}

FloatArray array_from_pose(const std::vector<float>& pose, int joints) {
  FloatArray array({joints, 3});
  std::copy(pose.begin(), pose.end(), array.mutable_data());
  return array;
}

FloatArray array_from_poses(const std::vector<std::vector<float>>& poses, int joints) {
  FloatArray array({static_cast<int>(poses.size()), joints, 3});
  float* out = array.mutable_data();
  for (const std::vector<float>& pose : poses) out = std::copy(pose.begin(), pose.end(), out);
  return array;
}

}  // namespace reactgan::python
