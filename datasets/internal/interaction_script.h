#pragma once
// The choreography of the synthetic interactions: for each of the paper's six classes, how
// the active character A moves over time and how B reacts to it.
#include <vector>

#include "datasets/internal/body_pose.h"
#include "datasets/random.h"

namespace reactgan {

struct ScriptedInteraction {
  std::vector<BodyPose> a;  // one pose per frame
  std::vector<BodyPose> b;
  float standing_distance = 1.2f;  // pelvis to pelvis at the start, metres
  float impact_time = 0.0f;        // seconds: when A's action lands or the contact starts
};

// label: SBU class id, one of 3 kick, 4 push, 5 shake hands, 6 hug, 7 exchange, 8 punch.
// Random timing, speed, reach and distance; throws std::invalid_argument for other labels.
ScriptedInteraction script_interaction(int label, int frames, float fps, Random& rng);

}  // namespace reactgan
