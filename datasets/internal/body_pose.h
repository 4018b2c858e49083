#pragma once
// A procedural body for the synthetic generator: a few joint angles and a root placement
// turned into SBU's 15 joint positions.
#include <Eigen/Geometry>
#include <array>

namespace reactgan {

// Segment lengths in metres.
struct BodyShape {
  float pelvis_height = 0.93f;
  float hip_half_width = 0.10f;
  float pelvis_to_torso = 0.22f;
  float torso_to_neck = 0.28f;
  float neck_to_head = 0.20f;
  float shoulder_half_width = 0.18f;
  float upper_arm = 0.28f;
  float forearm = 0.27f;  // elbow to hand
  float thigh = 0.44f;
  float shin = 0.45f;  // knee to foot

  // An adult of the given height (1.75 m gives the defaults), with per-segment proportions.
  static BodyShape of_height(float height_m);
  BodyShape scaled_segments(const std::array<float, 8>& factors) const;
};

struct ArmAngles {
  float raise = 0.0f;   // flexion forward from hanging down (pi/2: pointing forward)
  float abduct = 0.1f;  // sideways away from the body
  float elbow = 0.2f;   // elbow flexion (0: straight)
  float inward = 0.0f;  // turns the elbow bend toward the body's midline (hugs)
};

struct LegAngles {
  float hip_flex = 0.0f;    // thigh forward from vertical
  float knee_flex = 0.05f;  // shin bent backward
  float abduct = 0.03f;
};

struct BodyPose {
  float forward = 0.0f;  // root displacement along the character's own facing, metres
  float lateral = 0.0f;  // toward the character's left
  float drop = 0.0f;     // pelvis lowered, metres
  float yaw = 0.0f;      // extra turn about +Y, radians
  float lean = 0.0f;     // trunk pitch forward (negative: back)
  float side_lean = 0.0f;
  float head_pitch = 0.0f;
  ArmAngles left_arm, right_arm;
  LegAngles left_leg, right_leg;
};

// A character standing at ground point `base` facing the horizontal `facing` direction.
// Writes 15 positions (SBU order) into out, metres, +Y up.
void pose_joints(const BodyShape& shape, const Eigen::Vector3f& base, float facing_yaw,
                 const BodyPose& pose, Eigen::Vector3f* out);

}  // namespace reactgan
