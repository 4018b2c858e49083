#pragma once
// Contacts between two characters on joint positions, before the IK fit: where A's and B's
// hands approach (a handshake, an object handed over), B's arm is re-solved so that the
// hands meet at their closest, blended in and out with the distance; and B's feet never sink
// below the floor
// (the lowest foot of A over the clip and of B's first frame), the whole frame lifted as
// far as its lower foot has sunk. For SBU's 15-joint layout.
#include "core/motion.h"

namespace reactgan {

struct ContactOptions {
  // Hands closer than this are in contact. Kinect's "hand" joints are wrists: a recorded
  // SBU handshake brings them to 17 cm at the closest, never to 10.
  float hand_reach_m = 0.25f;
  // Hands that approach within this reach for each other: they meet at the approach's
  // closest frame even when that stays beyond hand_reach_m, blended in from this distance.
  float hand_approach_m = 0.6f;
  // Where solved hands stop, wrist to wrist: SBU's recorded handshakes and hand-overs
  // bring the wrists to 16-17 cm at the closest; a little less keeps hands visibly met.
  float hand_gap_m = 0.135f;
  // Beyond the arm's reach B bows towards A's hand, turning its upper body about the hips
  // by up to this much (30 degrees).
  float max_lean_rad = 0.5236f;
  bool hands = true, feet = true;
};

Motion solve_contacts(const Motion& a, const Motion& b, const ContactOptions& options = {});

}  // namespace reactgan
