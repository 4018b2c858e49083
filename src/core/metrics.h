#pragma once
// Evaluation metrics on motions of equal shape (normalised space, metres).
#include "core/motion.h"

namespace reactgan {

// Average frame distance as the paper reports it: the mean over frames of the squared L2
// distance between whole pose vectors (all joints, xyz), in square metres.
double average_frame_distance(const Motion& predicted, const Motion& truth);
// Mean per-joint position error: the mean over frames and joints of the Euclidean joint
// distance, in centimetres.
double mpjpe_cm(const Motion& predicted, const Motion& truth);

}  // namespace reactgan
