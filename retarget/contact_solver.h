#pragma once
// Contacts between two characters on joint positions, before the IK fit: where A's and B's
// hands come close (a handshake, an object handed over), B's arm is re-solved so that the
// hands meet, blended in and out over a few frames; and B's feet never sink below the floor
// (the lowest foot of A over the clip and of B's first frame), the whole frame lifted as
// far as its lower foot has sunk. For SBU's 15-joint layout.
#include "core/motion.h"

namespace reactgan {

struct ContactOptions {
  // Hands closer than this are in contact. Kinect's "hand" joints are wrists: a recorded
  // SBU handshake brings them to 17 cm at the closest, never to 10.
  float hand_reach_m = 0.25f;
  float hand_gap_m = 0.12f;  // where solved hands stop: wrist to wrist in a handshake
  int blend_frames = 2;      // frames to blend into and out of a contact
  bool hands = true, feet = true;
};

Motion solve_contacts(const Motion& a, const Motion& b, const ContactOptions& options = {});

}  // namespace reactgan
