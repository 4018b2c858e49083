#pragma once
// Joint positions of SBU's 15-joint layout onto a humanoid rig by inverse kinematics.
// The rig: a root "pelvis" at the centre of the hips (SBU has none) and the 15 joints, in
// a T-pose (Y up, facing +Z, the character's left at +X) with bone lengths fitted per
// character from its motion (median over frames).
#include "core/motion.h"
#include "retarget/ceres_refine.h"
#include "retarget/foot_contacts.h"
#include "retarget/rig.h"
#include "retarget/smoothing.h"

namespace reactgan {

struct IkOptions {
  bool quaternion_continuity = true;  // flip signs so consecutive frames stay close
  // A joint's local rotation may change at most this much between two frames (0: no
  // limit). Real motion stays far below it at 15 fps or more; Kinect glitches (a joint
  // that jumps half a metre for a frame, a bend plane that flips) do not, and would spin a
  // rigged arm round. Past the limit the rotation moves the limit's way towards the data
  // and catches up over the next frames.
  float max_turn_degrees = 89.0f;
  SmoothingOptions smoothing;  // off by default: the fit then reproduces the input
  bool foot_contacts = false;  // pin planted feet and re-solve the legs
  FootContactOptions contact_options;
  bool refine = false;  // Ceres: robust positions, smoothness, elbow and knee limits
  RefineOptions refine_options;
  // The rig's proportions from the first frame instead of the whole motion: for a generated
  // B, which starts exactly as it stood and keeps that body, so that its first frame on the
  // rig is where the character stood (the whole clip's averages moved it by centimetres).
  bool body_from_first_frame = false;
};

struct IkResult {
  Rig rig;
  RigAnimation animation;
  std::vector<int> rig_to_motion;  // rig joint -> SBU joint index (-1: the pelvis)
  double mean_error_m = 0;         // FK of the fit against the input, over the 15 joints
  double max_error_m = 0;
  int planted_foot_frames = 0;  // with foot_contacts: frames a foot was pinned (both feet)
  int limited_turns = 0;        // joint-frames whose turn max_turn_degrees capped
};

// Root orientation from the hip line and spine by least squares (Kabsch, never a
// reflection); each limb's swing from its bone direction and its twist from the bend
// plane (elbow, knee) or the shoulder line (spine, neck), so forearms and shins do not spin.
IkResult fit_humanoid(const Motion& motion, const IkOptions& options = {});

// The rig joint names, in rig order: pelvis, then SBU's 15 (torso first).
const std::vector<std::string>& humanoid_joint_names();
// The rest-pose frame (bone direction, twist reference; see bone_frame.h) that the fit
// rotates onto the observed one, per humanoid rig joint: retargeting onto another rig
// maps that rig's rest frames onto these. For the pelvis: spine up and hip line; for
// joints the fit gives no bone of their own (head, hands, feet): identity.
Eigen::Matrix3f humanoid_rest_frame(const Rig& rig, int rig_joint);
// The positions of the 15 SBU joints from the fitted rig (FK), as a Motion.
Motion motion_from_rig(const IkResult& fit);

}  // namespace reactgan
