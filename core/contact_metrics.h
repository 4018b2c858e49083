#pragma once
// What an animator sees in a reaction, beyond AFD: does B keep its body, do its feet stay
// on the floor without skating, do A and B pass through each other, and do the hands meet.
// Motions in metres, +Y up, the built-in 15-joint skeleton.
#include <vector>

#include "core/motion.h"

namespace reactgan {

// Which closest approach a class is judged by.
enum class Approach {
  None,
  HandToHand,  // shaking hands, exchanging an object
  HandToBody,  // pushing, punching: A's hands to B's trunk
  FootToBody,  // kicking: A's feet to B's trunk
};
// SBU's class ids: 05, 07 hands; 04, 08 hand to body; 03 foot to body; others none.
Approach approach_for_class(int class_id);

struct ContactMeasures {
  double bone_std_cm = 0;           // per bone, the std of its length over frames; mean over bones
  double bone_error_cm = 0;         // |length - own length| over frames and bones
  double foot_skating = 0;          // share of frame steps where a foot skates (see below)
  double foot_height_cm = 0;        // the lower foot above the floor, mean over frames
  double foot_sink = 0;             // share of frames with a foot more than 3 cm below the floor
  double interpenetration = 0;      // share of frames where A's and B's bodies overlap
  double closest_approach_cm = -1;  // over the clip; -1 for Approach::None
};

// The floor under a clip: the lowest foot of A and of B over all their frames. Evaluation
// passes the recorded B (so the recording never sinks, and recorded and generated B are
// judged on the same floor); at run time, where only B's start is known, its first frame.
float floor_height(const Motion& a, const Motion& b);

// b against its own skeleton (own_bones, from body_size's bone_lengths_at), on floor.
// A foot skates in a step when it is within 5 cm of the floor in both frames and moves
// faster than 0.5 m/s horizontally. Bodies are capsules: 5 cm limbs, 12 cm trunk.
ContactMeasures measure_contacts(const Motion& a, const Motion& b, float floor,
                                 const std::vector<float>& own_bones, Approach approach);

// The distance between segments [p0, p1] and [q0, q1].
float segment_distance(const Eigen::Vector3f& p0, const Eigen::Vector3f& p1,
                       const Eigen::Vector3f& q0, const Eigen::Vector3f& q1);

}  // namespace reactgan
