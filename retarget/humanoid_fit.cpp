#include "retarget/humanoid_fit.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/skeleton.h"
#include "retarget/internal/bone_frame.h"
#include "retarget/internal/statistics.h"

namespace reactgan {

namespace {

using Vec = Eigen::Vector3f;
using Mat = Eigen::Matrix3f;

enum RigJoint {
  kPelvis,
  kTorso,
  kNeck,
  kHead,
  kLShoulder,
  kLElbow,
  kLHand,
  kRShoulder,
  kRElbow,
  kRHand,
  kLHip,
  kLKnee,
  kLFoot,
  kRHip,
  kRKnee,
  kRFoot,
  kRigJoints
};
// The shoulders hang from the torso (the upper spine), not the neck: a nodding head must
// not swing the arms.
constexpr int kParents[kRigJoints] = {-1,      kPelvis, kTorso,     kNeck,   kTorso,  kLShoulder,
                                      kLElbow, kTorso,  kRShoulder, kRElbow, kPelvis, kLHip,
                                      kLKnee,  kPelvis, kRHip,      kRKnee};
constexpr int kToSbu[kRigJoints] = {-1,
                                    sbu::kTorso,
                                    sbu::kNeck,
                                    sbu::kHead,
                                    sbu::kLeftShoulder,
                                    sbu::kLeftElbow,
                                    sbu::kLeftHand,
                                    sbu::kRightShoulder,
                                    sbu::kRightElbow,
                                    sbu::kRightHand,
                                    sbu::kLeftHip,
                                    sbu::kLeftKnee,
                                    sbu::kLeftFoot,
                                    sbu::kRightHip,
                                    sbu::kRightKnee,
                                    sbu::kRightFoot};

// How a joint's world rotation is found: the direction to its primary child, and a
// reference vector fixing the twist about it.
enum class Twist { None, ShoulderLine, BendPlane };
struct JointRule {
  int primary;  // child whose direction is the swing (-1: leaf or root)
  Twist twist;
  int bend_end;  // for BendPlane: the joint after the primary child (hand, foot)
  Vec rest_reference;
};

JointRule rule(int joint) {
  switch (joint) {
    case kTorso:
      return {kNeck, Twist::ShoulderLine, -1, Vec::UnitX()};
    case kNeck:
      return {kHead, Twist::ShoulderLine, -1, Vec::UnitX()};
    // Elbows flex the forearm forward (+Z) from the T-pose: bend normal -Y (left), +Y (right).
    case kLShoulder:
      return {kLElbow, Twist::BendPlane, kLHand, -Vec::UnitY()};
    case kLElbow:
      return {kLHand, Twist::BendPlane, -2, -Vec::UnitY()};
    case kRShoulder:
      return {kRElbow, Twist::BendPlane, kRHand, Vec::UnitY()};
    case kRElbow:
      return {kRHand, Twist::BendPlane, -2, Vec::UnitY()};
    // Knees flex the shin backward (-Z): bend normal +X for both legs.
    case kLHip:
      return {kLKnee, Twist::BendPlane, kLFoot, Vec::UnitX()};
    case kLKnee:
      return {kLFoot, Twist::BendPlane, -2, Vec::UnitX()};
    case kRHip:
      return {kRKnee, Twist::BendPlane, kRFoot, Vec::UnitX()};
    case kRKnee:
      return {kRFoot, Twist::BendPlane, -2, Vec::UnitX()};
    default:
      return {-1, Twist::None, -1, Vec::Zero()};
  }
}

Vec observed(const Motion& m, int frame, int rig_joint) {
  if (rig_joint == kPelvis)
    return 0.5f * (m.at(frame, sbu::kLeftHip) + m.at(frame, sbu::kRightHip));
  return m.at(frame, kToSbu[rig_joint]);
}

// Least-squares rotation taking rest vectors onto observed ones, never a reflection.
Mat kabsch(const std::vector<Vec>& rest, const std::vector<Vec>& seen) {
  Mat h = Mat::Zero();
  for (size_t i = 0; i < rest.size(); ++i) h += rest[i] * seen[i].transpose();
  Eigen::JacobiSVD<Mat> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat correction = Mat::Identity();
  correction(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0f : 1.0f;
  return svd.matrixV() * correction * svd.matrixU().transpose();
}

// The pelvis's world rotation: the rest hip line and spine onto the observed ones.
Mat pelvis_rotation(const Rig& rig, const Motion& m, int f) {
  const Vec pelvis = observed(m, f, kPelvis);
  return kabsch({rig.offsets[kTorso], rig.offsets[kLHip], rig.offsets[kRHip]},
                {observed(m, f, kTorso) - pelvis, observed(m, f, kLHip) - pelvis,
                 observed(m, f, kRHip) - pelvis});
}

// World rotations of every rig joint at one frame, for the rig's current offsets.
// previous_references: each joint's twist reference at the previous frame (empty at the
// first), so a bend normal keeps its side from frame to frame; updated in place.
std::vector<Mat> world_rotations(const Rig& rig, const Motion& m, int f,
                                 std::vector<Vec>& previous_references) {
  const bool first = previous_references.empty();
  if (first) previous_references.assign(kRigJoints, Vec::Zero());
  std::vector<Mat> world(kRigJoints, Mat::Identity());
  world[kPelvis] = pelvis_rotation(rig, m, f);
  const Vec shoulder_line = observed(m, f, kLShoulder) - observed(m, f, kRShoulder);
  // Each bone aims from where the rig has put its joint (FK so far) at the observed child,
  // so errors do not add up along a limb: a hand or a planted foot lands on its target
  // whenever the bone lengths allow.
  std::vector<Vec> fk(kRigJoints);
  fk[kPelvis] = observed(m, f, kPelvis);
  for (int j = 1; j < kRigJoints; ++j) {
    const JointRule r = rule(j);
    const Mat& parent = world[kParents[j]];
    fk[j] = fk[kParents[j]] + parent * rig.offsets[j];
    if (r.primary < 0) {
      world[j] = parent;  // leaves keep their parent's orientation
      continue;
    }
    const Vec bone = observed(m, f, r.primary) - fk[j];
    const Vec rest_bone = rig.offsets[r.primary];
    // No twist: the rest reference carried along by the shortest swing from the rest bone
    // to this bone, in the parent's frame.
    const Eigen::Quaternionf swing = Eigen::Quaternionf::FromTwoVectors(
        rest_bone.normalized(), (parent.transpose() * bone).normalized());
    const Vec fallback = parent * (swing * r.rest_reference);
    Vec reference = fallback;
    if (r.twist == Twist::ShoulderLine) {
      reference = shoulder_line;
    } else if (r.twist == Twist::BendPlane) {
      // The bend normal of the limb this joint belongs to (upper joint, middle, end).
      const int upper = r.bend_end == -2 ? kParents[j] : j;
      const int middle = rule(upper).primary, end = rule(upper).bend_end;
      const Vec a = observed(m, f, middle) - observed(m, f, upper),
                b = observed(m, f, end) - observed(m, f, middle);
      Vec normal = a.cross(b);
      const float sine = normal.norm() / std::max(a.norm() * b.norm(), 1e-9f);
      // A nearly straight limb has no bend plane: fade to the twist-free reference.
      // (Kinect's bend normals are noise below ~12 degrees of bend; trusted fully from 30.)
      const float weight = std::clamp((sine - 0.2f) / 0.3f, 0.0f, 1.0f);
      // Keep the normal on the parent's side: a Kinect limb that seems to bend backwards
      // must not flip the twist by 180 degrees.
      const Vec& side =
          first || previous_references[j].isZero() ? fallback : previous_references[j];
      if (normal.dot(side) < 0) normal = -normal;
      reference = weight * normal.normalized() + (1.0f - weight) * fallback;
      previous_references[j] = reference;
    }
    world[j] = frame_of(bone, reference) * frame_of(rest_bone, r.rest_reference).transpose();
  }
  return world;
}

}  // namespace

const std::vector<std::string>& humanoid_joint_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out = {"pelvis"};
    for (int j = 1; j < kRigJoints; ++j) out.push_back(sbu_skeleton().joint_names[kToSbu[j]]);
    return out;
  }();
  return names;
}

namespace {

// rig: the humanoid's T-pose with the motion's median bone lengths; the joints that are not their
// parent's primary child (torso and hips on the pelvis, shoulders on the neck) sit where
// the data puts them on average, in the parent's frame.
void build_humanoid_rig(const Motion& all, Rig& rig, bool first_frame_only) {
  const Motion m = first_frame_only ? all.slice(0, 1) : all;
  rig.joint_names = humanoid_joint_names();
  rig.parents.assign(kParents, kParents + kRigJoints);
  auto length = [&](int joint) {
    std::vector<float> values;
    for (int f = 0; f < m.frames; ++f)
      values.push_back((observed(m, f, joint) - observed(m, f, kParents[joint])).norm());
    return std::max(median(values), 1e-3f);
  };
  const Vec up = Vec::UnitY(), left = Vec::UnitX();
  const Vec direction[kRigJoints] = {Vec::Zero(), up,    up,   up,  left, left,  left, -left,
                                     -left,       -left, left, -up, -up,  -left, -up,  -up};
  rig.offsets.assign(kRigJoints, Vec::Zero());
  for (int j = 1; j < kRigJoints; ++j) rig.offsets[j] = length(j) * direction[j];
  rig.end_sites.assign(kRigJoints, Vec::Zero());
  rig.end_sites[kHead] = 0.1f * up;
  rig.end_sites[kLHand] = 0.08f * left;
  rig.end_sites[kRHand] = -0.08f * left;
  rig.end_sites[kLFoot] = 0.12f * Vec::UnitZ();
  rig.end_sites[kRFoot] = 0.12f * Vec::UnitZ();
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Vec> sums(kRigJoints, Vec::Zero());
    std::vector<Vec> references;
    for (int f = 0; f < m.frames; ++f) {
      const std::vector<Mat> world = world_rotations(rig, m, f, references);
      for (int j : {kTorso, kLHip, kRHip, kLShoulder, kRShoulder})
        sums[j] +=
            world[kParents[j]].transpose() * (observed(m, f, j) - observed(m, f, kParents[j]));
    }
    for (int j : {kTorso, kLHip, kRHip, kLShoulder, kRShoulder})
      rig.offsets[j] = sums[j] / static_cast<float>(m.frames);
  }
}

// The targets with planted feet pinned, the legs re-solved for the rig's own hips and bone
// lengths, so that the rig's feet (not just the targets) stay on their spots.
Motion pin_planted_feet(const Rig& rig, Motion m, const IkOptions& options, IkResult& fit) {
  const FootContacts contacts = detect_foot_contacts(m, options.contact_options);
  fit.planted_foot_frames = contacts.planted_frames();
  const LegLengths legs[2] = {{rig.offsets[kLKnee].norm(), rig.offsets[kLFoot].norm()},
                              {rig.offsets[kRKnee].norm(), rig.offsets[kRFoot].norm()}};
  const Motion unpinned = std::move(m);
  return pin_foot_contacts(
      unpinned, contacts,
      [&rig, &unpinned](int frame, int side) -> Vec {
        return observed(unpinned, frame, kPelvis) +
               pelvis_rotation(rig, unpinned, frame) * rig.offsets[side == 0 ? kLHip : kRHip];
      },
      legs);
}

// Local joint rotations per frame that aim the rig's bones at the targets, kept on one
// quaternion hemisphere and capped at options.max_turn_degrees a frame.
RigAnimation solve_rotations(const Rig& rig, const Motion& m, const IkOptions& options,
                             int& limited_turns) {
  RigAnimation animation;
  animation.fps = m.fps;
  animation.frames = m.frames;
  std::vector<Vec> references;
  // A hair under the limit, so that rounding never lets a capped turn exceed it.
  const float max_turn = options.max_turn_degrees * 0.9999f * static_cast<float>(M_PI) / 180.0f;
  for (int f = 0; f < m.frames; ++f) {
    const std::vector<Mat> world = world_rotations(rig, m, f, references);
    std::vector<Eigen::Quaternionf> local(kRigJoints);
    for (int j = 0; j < kRigJoints; ++j) {
      const Mat parent = kParents[j] < 0 ? Mat::Identity() : world[kParents[j]];
      local[j] = Eigen::Quaternionf(parent.transpose() * world[j]).normalized();
      if (f == 0) continue;
      const Eigen::Quaternionf& before = animation.rotations[f - 1][j];
      if (options.quaternion_continuity && local[j].dot(before) < 0)
        local[j].coeffs() = -local[j].coeffs();
      const float turn = before.angularDistance(local[j]);
      if (options.max_turn_degrees > 0 && turn > max_turn) {
        local[j] = before.slerp(max_turn / turn, local[j]).normalized();
        ++limited_turns;
      }
    }
    animation.rotations.push_back(local);
    animation.root_translation.push_back(observed(m, f, kPelvis));
  }
  return animation;
}

// Mean and worst distance of the rig's joints (FK) from the input's, over every frame.
void measure_fit(const Motion& input, IkResult& fit) {
  double sum = 0;
  for (int f = 0; f < fit.animation.frames; ++f) {
    const std::vector<Vec> positions = forward_kinematics(fit.rig, fit.animation, f);
    for (int j = 1; j < kRigJoints; ++j) {
      const double error = (positions[j] - input.at(f, kToSbu[j])).norm();
      sum += error;
      fit.max_error_m = std::max(fit.max_error_m, error);
    }
  }
  fit.mean_error_m = sum / (static_cast<double>(fit.animation.frames) * (kRigJoints - 1));
}

}  // namespace

IkResult fit_humanoid(const Motion& input, const IkOptions& options) {
  if (input.joints != sbu::kJointCount || input.frames == 0)
    throw std::invalid_argument("fit_humanoid: expects a non-empty motion of SBU's 15 joints");
  IkResult fit;
  fit.rig_to_motion.assign(kToSbu, kToSbu + kRigJoints);
  // The positions the rig follows: the input, optionally smoothed, feet optionally pinned.
  Motion targets = smooth_motion(input, options.smoothing);
  build_humanoid_rig(targets, fit.rig, options.body_from_first_frame);
  if (options.foot_contacts) targets = pin_planted_feet(fit.rig, std::move(targets), options, fit);
  fit.animation = solve_rotations(fit.rig, targets, options, fit.limited_turns);
  if (options.refine)
    refine_fit(fit.rig, fit.animation, fit.rig_to_motion, targets,
               {{kLElbow, kLHand, 1.0f},
                {kRElbow, kRHand, 1.0f},
                {kLKnee, kLFoot, -1.0f},
                {kRKnee, kRFoot, -1.0f}},
               options.refine_options);
  measure_fit(input, fit);
  return fit;
}

Motion motion_from_rig(const IkResult& fit) {
  Motion out(fit.animation.frames, sbu::kJointCount, fit.animation.fps);
  for (int f = 0; f < fit.animation.frames; ++f) {
    const std::vector<Vec> positions = forward_kinematics(fit.rig, fit.animation, f);
    for (int j = 0; j < fit.rig.joint_count(); ++j)
      if (fit.rig_to_motion[j] >= 0) out.at(f, fit.rig_to_motion[j]) = positions[j];
  }
  return out;
}

Eigen::Matrix3f humanoid_rest_frame(const Rig& rig, int rig_joint) {
  if (rig_joint == kPelvis)
    return frame_of(rig.offsets[kTorso], rig.offsets[kLHip] - rig.offsets[kRHip]);
  const JointRule r = rule(rig_joint);
  if (r.primary < 0) return Mat::Identity();
  return frame_of(rig.offsets[r.primary], r.rest_reference);
}

}  // namespace reactgan
