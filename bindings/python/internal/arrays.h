#pragma once
// NumPy arrays in and out of reactgan's motions: (frames, 15, 3) float32, metres, +Y up, in
// SBU's joint order. Every array coming in is checked for its shape and for NaN and inf.
#include <pybind11/numpy.h>

#include <string>
#include <vector>

#include "core/motion.h"

namespace reactgan::python {

namespace py = pybind11;
// Any array-like of numbers converts (lists, float64, non-contiguous views).
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// (frames, 15, 3) at fps; what names the argument in errors ("a", "start").
// Throws InputError for a wrong shape, no frames or a value that is not finite.
Motion motion_from_array(const FloatArray& array, float fps, const std::string& what);
// One pose: (15, 3), or the first frame of (frames, 15, 3).
Motion pose_from_array(const FloatArray& array, const std::string& what);
// A's or B's next frame: (15, 3) or 45 values.
std::vector<float> frame_from_array(const FloatArray& array, const std::string& what);

FloatArray array_from_motion(const Motion& motion);                 // (frames, joints, 3)
FloatArray array_from_motions(const std::vector<Motion>& motions);  // (count, frames, joints, 3)
FloatArray array_from_pose(const std::vector<float>& pose, int joints);  // (joints, 3)
FloatArray array_from_poses(const std::vector<std::vector<float>>& poses, int joints);

}  // namespace reactgan::python
