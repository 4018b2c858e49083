#pragma once
// B's reaction frame by frame, as `react` gives it for a whole clip: the streaming model's
// frames (streaming_reactor.h), each started at B's start pose and kept on B's body as
// react_in_world keeps a clip's (core/body_size.h's from_start). What a game, the C API,
// the Python module and the Blender add-on's Live mode step. A arrives at the model's frame
// rate, or at the caller's (a game's 60 fps): then A is resampled to the model's as it
// comes and B back, exactly as react_in_world resamples a whole clip.
#include <deque>
#include <optional>
#include <vector>

#include "core/body_size.h"
#include "core/motion.h"
#include "model/runtime/settle.h"
#include "model/runtime/stream_resampler.h"
#include "model/runtime/streaming_reactor.h"

namespace reactgan::runtime {

class LiveReactor {
 public:
  // start_world: B's start pose (joints x 3 floats, world space), or null for where the
  // model places B. A start in a rest pose (arms out) starts B from a natural standing pose
  // and eases out of it, as react does (core/rest_pose_start.h), unless start_as_posed.
  // a_fps: the rate A's frames come at and B's go out at (0: the model's). Throws
  // InputError when the model cannot stream or a_fps is no plausible frame rate.
  LiveReactor(const RuntimeGenerator& generator, const float* start_world,
              bool start_as_posed = false, float a_fps = 0);

  // A's next frame (joints x 3, world space). B's frame once one is ready (from the
  // look-ahead-th frame on at the model's rate; about 200 ms behind A at another), in world
  // space. B waits out A's opening idle as react does
  // (reaction_pipeline.h's kIdleDistance): it stands at its start (without one, at the
  // model's default start placed by A's first frame), those frames coming the idle lead's
  // frames (reaction_pipeline.h) behind A, and the model reacts from that lead before A
  // moved.
  std::optional<std::vector<float>> step(const float* a_world);
  // Once A has stood after moving (settle.h), B's frames up to then come at once, then B
  // eases to rest and waits, the idle lead behind A again, and reacts afresh from where it
  // stands when A moves, as react does.
  // B's remaining frames once A has ended (frames_pending of them).
  std::vector<std::vector<float>> finish();
  // A new clip from the same start pose.
  void reset();
  int frames_pushed() const { return frames_pushed_; }
  int frames_pending() const { return frames_pushed_ - frames_kept_; }
  float fps() const { return a_fps_; }  // A's and B's rate here
  const RuntimeGenerator& generator() const { return generator_; }

 private:
  // A's next frame at the model's rate: waiting, or through the model.
  void model_step(const float* a_world);
  void keep(std::vector<float>& pose);
  // Through the streaming model: B's frame for A's frame, when one is ready, into ready_.
  void through(const float* a_world);
  // While A stands: the waiting frame now known, or the model started once A moves.
  void while_waiting(const float* a_world);
  // A frame of B from the model, ready to go out.
  void made(std::vector<float> pose);
  // A has stood after moving: B's frames up to now, then the wait from where B settles.
  void settle();
  // The model's default start placed by A's first frame, as react_in_world places it.
  std::vector<float> default_start_in_world() const;
  // Gives the model B's waiting pose as its start when B waited without one.
  void start_model_where_b_waited();
  std::optional<std::vector<float>> next_ready();

  const RuntimeGenerator& generator_;
  float a_fps_;  // the caller's rate (the model's when not given)
  // A to the model's rate and B back, when the caller's differs (as react_in_world's).
  std::optional<StreamResampler> a_to_model_, b_to_caller_;
  std::vector<float> a_model_frame_;  // a_to_model_'s frame out, reused: a tick allocates none
  StreamingReactor reactor_;
  int idle_lead_;                      // idle_lead_frames at the model's rate
  std::vector<float> start_world_;     // empty: none given
  std::optional<StartKeeper> keeper_;  // a start-conditioned model
  Motion rest_pose_;                   // the start as given, when a rest pose to ease out of
  int frames_kept_ = 0;
  int frames_pushed_ = 0;
  // A's opening idle: still waiting for A to move, A's first frame, where B waits (its
  // start, or the model's default by A's first frame), the frames B has waited, and the
  // last idle_lead_ + 1 frames of A not yet given to the model.
  bool waiting_ = false;
  std::vector<float> first_a_;
  std::optional<WaitingB> wait_;  // where B waits; set at A's first frame, or as B settles
  int waited_frames_ = 0;
  std::deque<std::vector<float>> unseen_a_;
  // A's stillness while the model reacts (settle.h), and B's last two frames from it
  // (before the body is kept), to settle from.
  StandingWatch standing_;
  std::vector<float> last_b_, before_b_;
  std::deque<std::vector<float>> ready_;  // B's frames made at the model's rate, not yet out
};

}  // namespace reactgan::runtime
