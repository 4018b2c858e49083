#pragma once
// How much, how fast and when B reacts, for the recorded and the generated B alike: what an
// animator judges first, and what AFD cannot tell (a B that moves half as far as the
// recording can still score a low AFD). Motions in metres, at their own frame rate.
#include <vector>

#include "core/motion.h"

namespace reactgan {

struct ReactionMeasures {
  double movement_cm = 0;  // mean over frames and joints of the distance from B's first frame
  double peak_speed = 0;   // m/s: the fastest frame's mean joint speed, after smoothing
  double onset_frame = 0;  // the first frame whose displacement reaches half its peak
};

// Displacement per frame: the mean over joints of each joint's distance from frame 0.
std::vector<double> displacement_per_frame(const Motion& b);

// movement, peak speed and onset of one motion. Speed is measured on positions smoothed
// by a centred 5-frame moving average (Kinect's per-frame jitter of ~1 cm would otherwise
// read as 0.15 m/s at 15 fps on a B standing still).
ReactionMeasures measure_reaction(const Motion& b);

// How far attention follows A in time: the Spearman rank correlation between the decoder's
// step t and the frame of A it weights most, over one clip's steps. attention[t * frames +
// s] (rows: B's frames; a row sums to 1). 1: B's steps attend to A's frames in order; 0: no
// order (also when every step attends to the same frame, or the clip has under 3 frames).
double attention_alignment(const std::vector<float>& attention, int frames);

}  // namespace reactgan
