#include "retarget/rig_retarget.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "core/error.h"
#include "core/skeleton.h"
#include "retarget/internal/bone_frame.h"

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

// A stretch of the spine or neck from a mapped joint (the torso, the neck) through joints
// the mapping does not name (Rigify's spine.003, a second neck bone) to the next mapped one.
struct SpreadChain {
  int top = -1;
  std::vector<int> between;
  int end = -1;
};

std::vector<SpreadChain> spread_chains(const std::vector<int>& chain,
                                       const std::vector<int>& follows) {
  std::vector<SpreadChain> out;
  for (size_t k = 1; k < chain.size(); ++k) {  // the pelvis's own stretch stays rigid
    if (follows[chain[k]] < 0) continue;
    SpreadChain stretch;
    stretch.top = chain[k];
    size_t next = k + 1;
    while (next < chain.size() && follows[chain[next]] < 0)
      stretch.between.push_back(chain[next++]);
    if (next < chain.size() && !stretch.between.empty()) {
      stretch.end = chain[next];
      out.push_back(stretch);
    }
  }
  return out;
}

// The stretch bends evenly instead of turning as one piece: each joint takes its share of
// the top joint's turn from its parent's (slerped rotations from rest), then the whole
// stretch turns about the top joint so that it ends on the same line as the rigid one did,
// which is where the fitted joints are.
void spread_turn(const SpreadChain& stretch, const Rig& rig, const RestPose& rest,
                 std::vector<Mat>& world) {
  auto delta = [&](int j) {
    return Quat(world[j] * rest.rotations[j].conjugate().toRotationMatrix());
  };
  const Quat from = delta(rig.parents[stretch.top]).normalized();
  const Quat to = delta(stretch.top).normalized();
  std::vector<int> joints = {stretch.top};
  joints.insert(joints.end(), stretch.between.begin(), stretch.between.end());
  const int n = static_cast<int>(joints.size());
  std::vector<Quat> share(n);
  for (int i = 0; i < n; ++i) share[i] = from.slerp(static_cast<float>(i + 1) / n, to).normalized();
  // Where the stretch ends, bent and rigid, relative to its top.
  Vec bent = Vec::Zero();
  for (int i = 0; i < n; ++i) {
    const int next = i + 1 < n ? joints[i + 1] : stretch.end;
    bent += share[i] * (rest.positions[next] - rest.positions[joints[i]]);
  }
  const Vec rigid = to * (rest.positions[stretch.end] - rest.positions[stretch.top]);
  const Quat align = Quat::FromTwoVectors(bent, rigid);
  for (int i = 0; i < n; ++i)
    world[joints[i]] = (align * share[i]).normalized().toRotationMatrix() *
                       rest.rotations[joints[i]].toRotationMatrix();
}

// Per user joint: the humanoid joint it follows (-1: none), and the constant rotation taking
// the user's rest frame onto the humanoid's (rest_alignment * user rest frame = humanoid's).
struct Following {
  std::vector<int> follows;
  std::vector<Mat> rest_alignment;
};

Following follow_humanoid(const IkResult& humanoid, const Rig& rig, const RestPose& rest,
                          const std::vector<int>& sbu_to_rig) {
  const int joints = rig.joint_count();
  auto rest_at = [&](int sbu_joint) { return rest.positions[sbu_to_rig[sbu_joint]]; };
  // The user's rest pose: which way the character faces, and its shoulder line. Up and
  // left are measured from the hip centre, as the humanoid's pelvis frame is.
  const Vec hip_centre = 0.5f * (rest_at(sbu::kLeftHip) + rest_at(sbu::kRightHip));
  const Vec left = rest_at(sbu::kLeftHip) - rest_at(sbu::kRightHip);
  const Vec up = rest_at(sbu::kTorso) - hip_centre;
  const Vec forward = left.cross(up).normalized();
  const Vec shoulder_line = rest_at(sbu::kLeftShoulder) - rest_at(sbu::kRightShoulder);

  Following out{std::vector<int>(joints, -1), std::vector<Mat>(joints, Mat::Identity())};
  std::vector<int> humanoid_of_sbu(sbu::kJointCount, -1);
  for (int h = 0; h < humanoid.rig.joint_count(); ++h)
    if (humanoid.rig_to_motion[h] >= 0) humanoid_of_sbu[humanoid.rig_to_motion[h]] = h;
  out.follows[0] = 0;  // the pelvis follows the humanoid's pelvis
  out.rest_alignment[0] = humanoid_rest_frame(humanoid.rig, 0) * frame_of(up, left).transpose();
  for (int s = 0; s < sbu::kJointCount; ++s) {
    const int aimed = aimed_sbu_joint(s);
    const int j = sbu_to_rig[s];
    if (aimed < 0 || j == 0) continue;
    const Vec bone = rest_at(aimed) - rest_at(s);
    if (bone.norm() < 1e-6f) continue;  // two SBU joints on one rig joint: nothing to aim
    Vec reference = shoulder_line;
    if (s != sbu::kTorso && s != sbu::kNeck)
      reference = is_arm(s) ? Vec(bone.cross(forward)) : Vec(bone.cross(-forward));
    out.follows[j] = humanoid_of_sbu[s];
    out.rest_alignment[j] = humanoid_rest_frame(humanoid.rig, humanoid_of_sbu[s]) *
                            frame_of(bone, reference).transpose();
  }
  return out;
}

// The spine's and neck's stretches, indexed by joint: the stretch a joint tops (-1: none),
// and whether a joint lies inside one (its rotation is set with the stretch's top).
struct StretchIndex {
  std::vector<SpreadChain> stretches;
  std::vector<int> stretch_at;
  std::vector<char> spread_joint;
};

StretchIndex index_stretches(const std::vector<int>& chain, const std::vector<int>& follows) {
  StretchIndex index{spread_chains(chain, follows), std::vector<int>(follows.size(), -1),
                     std::vector<char>(follows.size(), 0)};
  for (size_t k = 0; k < index.stretches.size(); ++k) {
    index.stretch_at[index.stretches[k].top] = static_cast<int>(k);
    for (int j : index.stretches[k].between) index.spread_joint[j] = 1;
  }
  return index;
}

// Frame f of the user's rig: every joint's world rotation from the humanoid's, then local
// rotations (kept on the previous frame's side of the quaternion double cover), appended to
// animation; returns the pelvis's world rotation.
Mat pose_frame(const IkResult& humanoid, int f, const Rig& rig, const RestPose& rest,
               const Following& following, const StretchIndex& index, const IkOptions& options,
               RigAnimation& animation) {
  const int joints = rig.joint_count();
  std::vector<Quat> humanoid_world;
  forward_kinematics(humanoid.rig, humanoid.animation, f, nullptr, &humanoid_world);
  std::vector<Mat> world(joints);
  std::vector<Quat> local(joints);
  for (int j = 0; j < joints; ++j) {
    const int parent = rig.parents[j];
    if (following.follows[j] >= 0)
      world[j] = humanoid_world[following.follows[j]].toRotationMatrix() *
                 following.rest_alignment[j] * rest.rotations[j].toRotationMatrix();
    else if (!index.spread_joint[j])  // spread joints were set with their stretch's top
      world[j] = world[parent] * rig.rest_rotation(j).toRotationMatrix();
    if (index.stretch_at[j] >= 0)
      spread_turn(index.stretches[index.stretch_at[j]], rig, rest, world);
    local[j] = Quat(parent < 0 ? world[j] : Mat(world[parent].transpose() * world[j])).normalized();
    if (f > 0 && options.quaternion_continuity && local[j].dot(animation.rotations[f - 1][j]) < 0)
      local[j].coeffs() = -local[j].coeffs();
  }
  animation.rotations.push_back(local);
  return world[0];
}

// The fit's mean and largest distance from the motion's joints, over all frames.
void measure_fit_error(const Motion& motion, const std::vector<int>& sbu_to_rig, IkResult& out) {
  double sum = 0;
  for (int f = 0; f < out.animation.frames; ++f) {
    const std::vector<Vec> positions = forward_kinematics(out.rig, out.animation, f);
    for (int s = 0; s < sbu::kJointCount; ++s) {
      const double error = (positions[sbu_to_rig[s]] - motion.at(f, s)).norm();
      sum += error;
      out.max_error_m = std::max(out.max_error_m, error);
    }
  }
  out.mean_error_m = sum / (static_cast<double>(out.animation.frames) * sbu::kJointCount);
}

// A rig whose joints all hang from the pelvis (joint 0), each mapped joint turning as the
// humanoid's does; the spine and neck (`chain`, pelvis to head) bend evenly through the
// joints between mapped ones; other joints keep their rest pose relative to their parent.
IkResult retarget_connected(const Motion& motion, const Rig& rig,
                            const std::vector<int>& sbu_to_rig, const std::vector<int>& chain,
                            const IkOptions& options) {
  const IkResult humanoid = fit_humanoid(motion, options);
  const RestPose rest = rest_pose(rig);
  const Following following = follow_humanoid(humanoid, rig, rest, sbu_to_rig);
  const StretchIndex index = index_stretches(chain, following.follows);

  IkResult out;
  out.rig = rig;
  out.rig_to_motion.assign(rig.joint_count(), -1);
  for (int s = 0; s < sbu::kJointCount; ++s) out.rig_to_motion[sbu_to_rig[s]] = s;
  out.planted_foot_frames = humanoid.planted_foot_frames;
  out.limited_turns = humanoid.limited_turns;
  RigAnimation& animation = out.animation;
  animation.fps = humanoid.animation.fps;
  animation.frames = humanoid.animation.frames;
  // The pelvis joint sits off the hip line's midpoint by this much, in the rest pose.
  const Vec hip_centre = 0.5f * (rest.positions[sbu_to_rig[sbu::kLeftHip]] +
                                 rest.positions[sbu_to_rig[sbu::kRightHip]]);
  const Vec pelvis_from_hip_centre = rest.positions[0] - hip_centre;
  for (int f = 0; f < animation.frames; ++f) {
    const Mat pelvis = pose_frame(humanoid, f, rig, rest, following, index, options, animation);
    // The humanoid's root is the hip centre; the user's pelvis sits where its own offset says.
    animation.root_translation.push_back(humanoid.animation.root_translation[f] +
                                         pelvis * rest.rotations[0].conjugate().toRotationMatrix() *
                                             pelvis_from_hip_centre);
  }
  measure_fit_error(motion, sbu_to_rig, out);
  return out;
}

// The rig as its joints move: rooted at the pelvis, each joint under its motion parent,
// with the rest pose of the file. `file_joint` lists, per joint of it, the file's joint.
Rig motion_rig(const UserRig& target, std::vector<int>& file_joint) {
  const Rig& rig = target.rig;
  const RestPose rest = rest_pose(rig);
  file_joint = {target.pelvis};
  std::vector<int> index(rig.joint_count(), -1);
  index[target.pelvis] = 0;
  for (size_t k = 0; k < file_joint.size(); ++k)
    for (int j = 0; j < rig.joint_count(); ++j)
      if (j != target.pelvis && target.motion_parents[j] == file_joint[k] && index[j] < 0) {
        index[j] = static_cast<int>(file_joint.size());
        file_joint.push_back(j);
      }
  Rig out;
  for (int j : file_joint) {
    const bool root = j == target.pelvis;
    const int parent = target.motion_parents[j];
    out.joint_names.push_back(rig.joint_names[j]);
    out.parents.push_back(root ? -1 : index[parent]);
    out.offsets.push_back(root ? Vec::Zero()
                               : Vec(rest.rotations[parent].conjugate() *
                                     (rest.positions[j] - rest.positions[parent])));
    out.rest_rotations.push_back(root ? rest.rotations[j]
                                      : (rest.rotations[parent].conjugate() * rest.rotations[j]));
    out.end_sites.push_back(rig.end_sites[j]);
  }
  return out;
}

// A pole target (UserRig::ik_targets) stands off the knee or elbow in the direction the joint
// bends, as far as it does at rest, so that an IK chain bends where the fit does; while the
// limb is nearly straight it keeps the place it has riding with the upper bone.
struct Pole {
  int joint = -1;                         // in the moving rig
  int upper = -1, middle = -1, end = -1;  // hip, knee, ankle (or shoulder, elbow, wrist)
  float distance = 0;                     // from the middle joint, at rest
};

std::vector<Pole> poles_of(const UserRig& target, const std::vector<int>& file_joint) {
  auto moving = [&](int rig_joint) {
    return static_cast<int>(std::find(file_joint.begin(), file_joint.end(), rig_joint) -
                            file_joint.begin());
  };
  const RestPose rest = rest_pose(target.rig);
  std::vector<Pole> poles;
  for (const UserRig::IkTarget& ik : target.ik_targets) {
    const int upper = ik.moves_with_sbu_joint;
    const bool is_pole = upper == sbu::kLeftHip || upper == sbu::kRightHip ||
                         upper == sbu::kLeftShoulder || upper == sbu::kRightShoulder;
    if (!is_pole || moving(ik.joint) >= static_cast<int>(file_joint.size())) continue;
    Pole pole;
    pole.joint = moving(ik.joint);
    pole.upper = moving(target.sbu_to_rig[upper]);
    pole.middle = moving(target.sbu_to_rig[upper + 1]);
    pole.end = moving(target.sbu_to_rig[upper + 2]);
    pole.distance =
        (rest.positions[ik.joint] - rest.positions[target.sbu_to_rig[upper + 1]]).norm();
    poles.push_back(pole);
  }
  return poles;
}

// Moves each pole (and what hangs from it) to where the limb bends, in the moving rig's
// world positions of one frame.
void place_poles(const std::vector<Pole>& poles, const Rig& moving, std::vector<Vec>& positions) {
  std::vector<Vec> shift(positions.size(), Vec::Zero());
  std::vector<char> shifted(positions.size(), 0);
  for (const Pole& pole : poles) {
    const Vec upper = positions[pole.upper], middle = positions[pole.middle];
    const Vec line = positions[pole.end] - upper;
    const float length = line.norm() + (middle - upper).norm();
    const Vec along = line.norm() > 1e-6f ? Vec(line.normalized()) : Vec::UnitY();
    const Vec bend = (middle - upper) - along.dot(middle - upper) * along;
    const Vec riding = positions[pole.joint] - middle;
    if (riding.norm() < 1e-6f) continue;
    // Straight (bend under 1% of the limb): the place riding with the upper bone.
    const float weight = std::clamp(bend.norm() / (0.01f * length + 1e-6f), 0.0f, 1.0f);
    const Vec direction =
        (weight * bend.normalized() + (1 - weight) * riding.normalized()).normalized();
    if (!direction.allFinite()) continue;
    shift[pole.joint] = middle + pole.distance * direction - positions[pole.joint];
    shifted[pole.joint] = 1;
  }
  for (size_t j = 0; j < positions.size(); ++j) {  // parents come before children
    const int parent = moving.parents[j];
    if (!shifted[j] && parent >= 0 && shifted[parent]) shift[j] = shift[parent], shifted[j] = 1;
    positions[j] += shift[j];
  }
}

// The motion rig's animation as the file's hierarchy holds it: local rotations, and
// translations for the bones that move apart from their file parent. Joints outside the
// motion rig (the armature above the pelvis) keep their rest pose, the root at the origin.
RigAnimation to_file_hierarchy(const UserRig& target, const Rig& moving,
                               const std::vector<int>& file_joint, const RigAnimation& animation,
                               bool quaternion_continuity) {
  const Rig& rig = target.rig;
  const int joints = rig.joint_count();
  std::vector<int> moving_index(joints, -1);
  for (size_t k = 0; k < file_joint.size(); ++k) moving_index[file_joint[k]] = static_cast<int>(k);
  const std::vector<Pole> poles = poles_of(target, file_joint);
  RigAnimation out;
  out.fps = animation.fps;
  out.frames = animation.frames;
  for (int f = 0; f < animation.frames; ++f) {
    std::vector<Quat> moving_world;
    std::vector<Vec> moving_positions =
        forward_kinematics(moving, animation, f, nullptr, &moving_world);
    place_poles(poles, moving, moving_positions);
    std::vector<Vec> position(joints);
    std::vector<Quat> world(joints);
    std::vector<Quat> local(joints);
    std::vector<Vec> translation(joints);
    for (int j = 0; j < joints; ++j) {
      const int parent = rig.parents[j];
      if (moving_index[j] >= 0) {
        position[j] = moving_positions[moving_index[j]];
        world[j] = moving_world[moving_index[j]];
      } else {
        world[j] = parent < 0 ? rig.rest_rotation(j) : world[parent] * rig.rest_rotation(j);
        position[j] =
            parent < 0 ? Vec::Zero() : Vec(position[parent] + world[parent] * rig.offsets[j]);
      }
      local[j] = (parent < 0 ? world[j] : world[parent].conjugate() * world[j]).normalized();
      translation[j] = parent < 0
                           ? rig.offsets[j]
                           : Vec(world[parent].conjugate() * (position[j] - position[parent]));
      if (f > 0 && quaternion_continuity && local[j].dot(out.rotations[f - 1][j]) < 0)
        local[j].coeffs() = -local[j].coeffs();
    }
    out.root_translation.push_back(position[0] - rig.offsets[0]);
    out.rotations.push_back(local);
    out.translations.push_back(translation);
  }
  return out;
}

}  // namespace

IkResult retarget_to_rig(const Motion& motion, const UserRig& target, const IkOptions& options) {
  if (target.sbu_to_rig.size() != static_cast<size_t>(sbu::kJointCount))
    throw std::invalid_argument("retarget_to_rig: the rig has no SBU mapping");
  const bool connected = target.pelvis == 0 && (target.motion_parents.empty() ||
                                                target.motion_parents == target.rig.parents);
  std::vector<int> chain = target.spine;
  chain.insert(chain.end(), target.neck.begin(), target.neck.end());
  if (connected) return retarget_connected(motion, target.rig, target.sbu_to_rig, chain, options);
  std::vector<int> file_joint;
  const Rig moving = motion_rig(target, file_joint);
  std::vector<int> moving_of_sbu;
  for (int rig_joint : target.sbu_to_rig)
    moving_of_sbu.push_back(static_cast<int>(
        std::find(file_joint.begin(), file_joint.end(), rig_joint) - file_joint.begin()));
  for (int s = 0; s < sbu::kJointCount; ++s)
    if (moving_of_sbu[s] >= static_cast<int>(file_joint.size()))
      throw InputError(target.source + ": " + target.rig.joint_names[target.sbu_to_rig[s]] + " (" +
                       sbu_skeleton().joint_names[s] + ") does not move with the pelvis " +
                       target.rig.joint_names[target.pelvis]);
  for (int& joint : chain)
    joint = static_cast<int>(std::find(file_joint.begin(), file_joint.end(), joint) -
                             file_joint.begin());
  chain.erase(std::remove(chain.begin(), chain.end(), static_cast<int>(file_joint.size())),
              chain.end());
  IkResult fit = retarget_connected(motion, moving, moving_of_sbu, chain, options);
  fit.animation =
      to_file_hierarchy(target, moving, file_joint, fit.animation, options.quaternion_continuity);
  fit.rig = target.rig;
  fit.rig_to_motion.assign(target.rig.joint_count(), -1);
  for (int s = 0; s < sbu::kJointCount; ++s) fit.rig_to_motion[target.sbu_to_rig[s]] = s;
  return fit;
}

}  // namespace reactgan
