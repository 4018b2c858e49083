#include "rig_retarget.h"

#include <map>
#include <stdexcept>

#include "bone_frame.h"
#include "core/skeleton.h"

namespace reactgan {

namespace {

using Vec = Eigen::Vector3f;
using Mat = Eigen::Matrix3f;
using Quat = Eigen::Quaternionf;

// The SBU joint a humanoid joint aims at (its bone's far end), or -1.
int aimed_sbu_joint(int sbu_joint) {
  static const std::map<int, int> aims = {{sbu::kTorso, sbu::kNeck},
                                          {sbu::kNeck, sbu::kHead},
                                          {sbu::kLeftShoulder, sbu::kLeftElbow},
                                          {sbu::kLeftElbow, sbu::kLeftHand},
                                          {sbu::kRightShoulder, sbu::kRightElbow},
                                          {sbu::kRightElbow, sbu::kRightHand},
                                          {sbu::kLeftHip, sbu::kLeftKnee},
                                          {sbu::kLeftKnee, sbu::kLeftFoot},
                                          {sbu::kRightHip, sbu::kRightKnee},
                                          {sbu::kRightKnee, sbu::kRightFoot}};
  const auto aim = aims.find(sbu_joint);
  return aim == aims.end() ? -1 : aim->second;
}

bool is_arm(int sbu_joint) {
  return sbu_joint == sbu::kLeftShoulder || sbu_joint == sbu::kLeftElbow ||
         sbu_joint == sbu::kRightShoulder || sbu_joint == sbu::kRightElbow;
}

}  // namespace

IkResult retarget_to_rig(const Motion& motion, const UserRig& target, const IkOptions& options) {
  if (target.sbu_to_rig.size() != static_cast<size_t>(sbu::kJointCount))
    throw std::invalid_argument("retarget_to_rig: the rig has no SBU mapping");
  const IkResult humanoid = fit_humanoid(motion, options);
  const Rig& rig = target.rig;
  const int joints = rig.joint_count();
  const RestPose rest = rest_pose(rig);
  auto rest_at = [&](int sbu_joint) { return rest.positions[target.sbu_to_rig[sbu_joint]]; };

  // The user's rest pose: which way the character faces, and its shoulder line. Up and
  // left are measured from the hip centre, as the humanoid's pelvis frame is.
  const Vec hip_centre = 0.5f * (rest_at(sbu::kLeftHip) + rest_at(sbu::kRightHip));
  const Vec left = rest_at(sbu::kLeftHip) - rest_at(sbu::kRightHip);
  const Vec up = rest_at(sbu::kTorso) - hip_centre;
  const Vec forward = left.cross(up).normalized();
  const Vec shoulder_line = rest_at(sbu::kLeftShoulder) - rest_at(sbu::kRightShoulder);

  // Per user joint: the humanoid joint it follows, and the constant rotation taking the
  // user's rest frame onto the humanoid's (rest_alignment * user rest frame = humanoid's).
  std::vector<int> follows(joints, -1);
  std::vector<Mat> rest_alignment(joints, Mat::Identity());
  std::vector<int> humanoid_of_sbu(sbu::kJointCount, -1);
  for (int h = 0; h < humanoid.rig.joint_count(); ++h)
    if (humanoid.rig_to_motion[h] >= 0) humanoid_of_sbu[humanoid.rig_to_motion[h]] = h;
  follows[0] = 0;  // the pelvis follows the humanoid's pelvis
  rest_alignment[0] = humanoid_rest_frame(humanoid.rig, 0) * frame_of(up, left).transpose();
  for (int s = 0; s < sbu::kJointCount; ++s) {
    const int aimed = aimed_sbu_joint(s);
    const int j = target.sbu_to_rig[s];
    if (aimed < 0 || j == 0) continue;
    const Vec bone = rest_at(aimed) - rest_at(s);
    if (bone.norm() < 1e-6f) continue;  // two SBU joints on one rig joint: nothing to aim
    Vec reference = shoulder_line;
    if (s != sbu::kTorso && s != sbu::kNeck)
      reference = is_arm(s) ? Vec(bone.cross(forward)) : Vec(bone.cross(-forward));
    follows[j] = humanoid_of_sbu[s];
    rest_alignment[j] = humanoid_rest_frame(humanoid.rig, humanoid_of_sbu[s]) *
                        frame_of(bone, reference).transpose();
  }

  IkResult out;
  out.rig = rig;
  out.rig_to_motion.assign(joints, -1);
  for (int s = 0; s < sbu::kJointCount; ++s) out.rig_to_motion[target.sbu_to_rig[s]] = s;
  out.planted_foot_frames = humanoid.planted_foot_frames;
  out.limited_turns = humanoid.limited_turns;
  RigAnimation& animation = out.animation;
  animation.fps = humanoid.animation.fps;
  animation.frames = humanoid.animation.frames;
  // The pelvis joint sits off the hip line's midpoint by this much, in the rest pose.
  const Vec pelvis_from_hip_centre = rest.positions[0] - hip_centre;
  for (int f = 0; f < animation.frames; ++f) {
    std::vector<Quat> humanoid_world;
    forward_kinematics(humanoid.rig, humanoid.animation, f, nullptr, &humanoid_world);
    std::vector<Mat> world(joints);
    std::vector<Quat> local(joints);
    for (int j = 0; j < joints; ++j) {
      const int parent = rig.parents[j];
      if (follows[j] >= 0)
        world[j] = humanoid_world[follows[j]].toRotationMatrix() * rest_alignment[j] *
                   rest.rotations[j].toRotationMatrix();
      else
        world[j] = world[parent] * rig.rest_rotation(j).toRotationMatrix();
      local[j] =
          Quat(parent < 0 ? world[j] : Mat(world[parent].transpose() * world[j])).normalized();
      if (f > 0 && options.quaternion_continuity && local[j].dot(animation.rotations[f - 1][j]) < 0)
        local[j].coeffs() = -local[j].coeffs();
    }
    animation.rotations.push_back(local);
    // The humanoid's root is the hip centre; the user's pelvis sits where its own offset says.
    animation.root_translation.push_back(
        humanoid.animation.root_translation[f] +
        world[0] * rest.rotations[0].conjugate().toRotationMatrix() * pelvis_from_hip_centre);
  }

  double sum = 0;
  for (int f = 0; f < animation.frames; ++f) {
    const std::vector<Vec> positions = forward_kinematics(rig, animation, f);
    for (int s = 0; s < sbu::kJointCount; ++s) {
      const double error = (positions[target.sbu_to_rig[s]] - motion.at(f, s)).norm();
      sum += error;
      out.max_error_m = std::max(out.max_error_m, error);
    }
  }
  out.mean_error_m = sum / (static_cast<double>(animation.frames) * sbu::kJointCount);
  return out;
}

}  // namespace reactgan
