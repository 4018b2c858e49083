#pragma once
// Foot-contact clean-up: a foot that is on the ground should not slide. Contacts are found
// from foot speed and height; during each contact the foot is pinned where it stands
// (the median of the contact's positions) and the leg is re-solved by two-bone IK: the hip
// stays, the knee moves in its own bend plane so that thigh and shin keep their lengths.
#include <functional>
#include <vector>

#include "core/motion.h"

namespace reactgan {

struct FootContactOptions {
  float max_speed_m_s = 0.35f;  // Kinect jitter alone moves a standing foot ~0.1-0.2 m/s
  float max_height_m = 0.08f;   // above the clip's ground level (its lowest feet)
  int min_frames = 3;           // shorter runs are passing steps, not contacts
};

struct FootContacts {
  std::vector<char> left, right;  // per frame: 1 while the foot is planted
  int planted_frames() const;
};

// For SBU's 15-joint layout.
FootContacts detect_foot_contacts(const Motion& motion, const FootContactOptions& options = {});

struct LegLengths {
  float thigh = 0, shin = 0;
};
// Where a leg's hip is at a frame (side 0: left, 1: right), before any pelvis drop.
using HipPosition = std::function<Eigen::Vector3f(int frame, int side)>;

// The motion with the planted feet pinned (each contact at the median of its positions)
// and their legs re-solved for the given hips and bone lengths. Where a planted foot is
// out of the leg's reach, the whole frame is lowered just enough to reach it (at most
// max_drop_m), as game-engine foot IK lowers the pelvis; past that the foot stays at full
// reach towards its spot.
Motion pin_foot_contacts(const Motion& motion, const FootContacts& contacts, const HipPosition& hip,
                         const LegLengths legs[2], float max_drop_m = 0.05f);
// Hips and (median) bone lengths taken from the motion itself.
Motion pin_foot_contacts(const Motion& motion, const FootContacts& contacts);

}  // namespace reactgan
