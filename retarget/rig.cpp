#include "retarget/rig.h"

namespace reactgan {

std::vector<int> Rig::children(int joint) const {
  std::vector<int> out;
  for (int j = 0; j < joint_count(); ++j)
    if (parents[j] == joint) out.push_back(j);
  return out;
}

int Rig::find(const std::string& name) const {
  for (int j = 0; j < joint_count(); ++j)
    if (joint_names[j] == name) return j;
  return -1;
}

bool RigAnimation::moves_apart(const Rig& rig, int joint) const {
  if (translations.empty() || rig.parents[joint] < 0) return false;
  for (const std::vector<Eigen::Vector3f>& frame : translations)
    if ((frame[joint] - rig.offsets[joint]).norm() > 1e-6f) return true;
  return false;
}

RestPose rest_pose(const Rig& rig) {
  const int n = rig.joint_count();
  RestPose pose{std::vector<Eigen::Vector3f>(n), std::vector<Eigen::Quaternionf>(n)};
  for (int j = 0; j < n; ++j) {
    const int p = rig.parents[j];
    pose.positions[j] =
        p < 0 ? rig.offsets[j] : pose.positions[p] + pose.rotations[p] * rig.offsets[j];
    pose.rotations[j] = p < 0 ? rig.rest_rotation(j) : pose.rotations[p] * rig.rest_rotation(j);
  }
  return pose;
}

std::vector<Eigen::Vector3f> forward_kinematics(const Rig& rig, const RigAnimation& animation,
                                                int frame, std::vector<Eigen::Vector3f>* end_sites,
                                                std::vector<Eigen::Quaternionf>* world_rotations) {
  const int n = rig.joint_count();
  std::vector<Eigen::Vector3f> positions(n);
  std::vector<Eigen::Quaternionf> world(n);
  for (int j = 0; j < n; ++j) {
    const Eigen::Quaternionf& local = animation.rotations[frame][j];
    if (rig.parents[j] < 0) {
      positions[j] = animation.root_translation[frame] + rig.offsets[j];
      world[j] = local;
    } else {
      const int p = rig.parents[j];
      const Eigen::Vector3f& offset =
          animation.translations.empty() ? rig.offsets[j] : animation.translations[frame][j];
      positions[j] = positions[p] + world[p] * offset;
      world[j] = world[p] * local;
    }
  }
  if (end_sites) {
    end_sites->assign(n, Eigen::Vector3f::Zero());
    for (int j = 0; j < n; ++j)
      if (!rig.end_sites[j].isZero()) (*end_sites)[j] = positions[j] + world[j] * rig.end_sites[j];
  }
  if (world_rotations) *world_rotations = std::move(world);
  return positions;
}

}  // namespace reactgan
