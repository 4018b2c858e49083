#include "pipeline/internal/bvh_motion.h"

#include "core/skeleton.h"
#include "core/units.h"
#include "retarget/joint_mapping.h"

namespace reactgan {

Motion sbu_motion_from_bvh(const BvhFile& bvh, const std::string& source) {
  const std::vector<int> mapping = map_to_sbu_joints(bvh.rig.joint_names, source);
  const std::vector<Eigen::Vector3f> first = forward_kinematics(bvh.rig, bvh.animation, 0);
  const Eigen::Vector3f pelvis =
      0.5f * (first[mapping[sbu::kLeftHip]] + first[mapping[sbu::kRightHip]]);
  const float scale = metres_per_file_unit((first[mapping[sbu::kHead]] - pelvis).norm());
  Motion motion(bvh.animation.frames, sbu::kJointCount, bvh.animation.fps);
  for (int f = 0; f < bvh.animation.frames; ++f) {
    const std::vector<Eigen::Vector3f> positions = forward_kinematics(bvh.rig, bvh.animation, f);
    for (int j = 0; j < sbu::kJointCount; ++j) motion.at(f, j) = scale * positions[mapping[j]];
  }
  return motion;
}

}  // namespace reactgan
