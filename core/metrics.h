#pragma once
// Evaluation metrics on motions of equal shape (normalised space, metres).
#include "core/motion.h"

namespace reactgan {

// Average frame distance as the paper reports it: the mean over frames of the squared
// distance between predicted and true poses, averaged over joints, in square metres.
// (Summing over joints instead gives 15x the paper's 0.4-0.9 range on SBU.)
double average_frame_distance(const Motion& predicted, const Motion& truth);
// Mean per-joint position error: the mean over frames and joints of the Euclidean joint
// distance, in centimetres.
double mpjpe_cm(const Motion& predicted, const Motion& truth);

}  // namespace reactgan
