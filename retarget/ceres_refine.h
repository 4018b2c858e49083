#pragma once
// Optional refinement of an IK fit with Ceres, frame by frame: robust joint-position
// residuals (a Kinect glitch pulls less than a least-squares fit would let it), a
// smoothness term towards the previous frame's pose, and hinge limits that keep elbows and
// knees from bending backwards.
#include <vector>

#include "core/motion.h"
#include "retarget/rig.h"

namespace reactgan {

struct RefineOptions {
  double robust_scale_m = 0.03;  // Huber loss: errors beyond this count linearly
  double smoothness = 0.05;      // weight of each joint's rotation change (radians) per frame
  double hinge_weight = 1.0;     // weight of a hinge bent the wrong way (per unit of sine)
  int max_iterations = 15;
};

struct Hinge {
  int joint;        // rig joint whose local rotation bends the limb (elbow, knee)
  int child;        // its child, whose rest offset is the bone that bends
  float direction;  // +1: the bone must bend towards the parent's +Z (elbows), -1: -Z (knees)
};

// rig_to_motion: the motion joint each rig joint follows (-1: none). Rewrites the
// animation's rotations and root translation.
void refine_fit(const Rig& rig, RigAnimation& animation, const std::vector<int>& rig_to_motion,
                const Motion& targets, const std::vector<Hinge>& hinges,
                const RefineOptions& options = {});

}  // namespace reactgan
