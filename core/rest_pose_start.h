#pragma once
// A reactor that arrives in its rest pose (a T- or A-pose, arms out and straight, as
// characters come from Mixamo, Rigify or a modeller) is not how a person stands before a
// handshake: a reaction started from it keeps the arms out. Such a start is recognised and
// replaced by a natural standing pose of the character's own proportions (arms hanging as
// in the data's typical start), and the reaction eases out of the rest pose over its first
// frames, so the character still starts exactly as the animator left it.
#include <vector>

#include "core/motion.h"

namespace reactgan {

// Whether frame 0 of a 15-joint pose is a rest pose: both upper arms raised more than 40
// degrees from hanging down and out to the side (within 50 degrees of it), both arms nearly
// straight (elbows bent under 30 degrees; Rigify's Human meta-rig bends them 21).
bool looks_like_rest_pose(const Motion& pose);

// The pose with each arm re-aimed as in `typical` (a 15-joint pose, joints x 3 floats, in
// any frame: directions are taken relative to each body's own hips, spine and facing),
// every bone keeping its length; the torso, head and legs are untouched.
Motion natural_standing_pose(const Motion& pose, const std::vector<float>& typical);

// A start in a rest pose made natural: when `start` looks like a rest pose, it becomes
// natural_standing_pose(start, typical) and the pose as given is returned, for the reaction
// to ease out of; otherwise `start` stays and the motion returned is empty.
Motion replace_rest_pose(Motion& start, const std::vector<float>& typical);

// B's first `frames` frames eased out of the rest pose: frame 0 is `rest`'s arms, each
// arm's bones turning to the reaction's over the frames (directions blended, lengths kept).
void ease_out_of_rest_pose(Motion& b, const Motion& rest, int frames);
// The same for one frame of B (15 joints x 3 floats), frame `frame` of the reaction.
void ease_frame_out_of_rest_pose(float* pose, const Motion& rest, int frame, int frames);

// How long the ease lasts: 0.6 s at the motion's rate.
inline int rest_pose_ease_frames(float fps) { return frames_in(0.6f, fps); }

}  // namespace reactgan
