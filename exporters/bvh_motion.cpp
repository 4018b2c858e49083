#include "bvh_motion.h"

#include "core/skeleton.h"
#include "retarget/joint_mapping.h"

namespace reactgan {

Motion sbu_motion_from_bvh(const BvhFile& bvh, const std::string& source) {
  const std::vector<int> mapping = map_to_sbu_joints(bvh.rig.joint_names, source);
  const std::vector<Eigen::Vector3f> first = forward_kinematics(bvh.rig, bvh.animation, 0);
  float low = first[0].y(), high = first[0].y();
  for (const Eigen::Vector3f& p : first) low = std::min(low, p.y()), high = std::max(high, p.y());
  const float scale = high - low > 10.0f ? 0.01f : 1.0f;
  Motion motion(bvh.animation.frames, sbu::kJointCount, bvh.animation.fps);
  for (int f = 0; f < bvh.animation.frames; ++f) {
    const std::vector<Eigen::Vector3f> positions = forward_kinematics(bvh.rig, bvh.animation, f);
    for (int j = 0; j < sbu::kJointCount; ++j) motion.at(f, j) = scale * positions[mapping[j]];
  }
  return motion;
}

}  // namespace reactgan
