#pragma once
// Two-bone IK on joint positions: where the middle joint (knee, elbow) goes for a root
// (hip, shoulder) and an end (foot, hand), keeping both bone lengths and bending in the
// plane the middle joint was bent in before. Past the limb's reach the limb straightens
// towards the end.
#include <Eigen/Core>

namespace reactgan {

Eigen::Vector3f solve_middle_joint(const Eigen::Vector3f& root, const Eigen::Vector3f& end,
                                   const Eigen::Vector3f& old_middle, float upper, float lower);

}  // namespace reactgan
