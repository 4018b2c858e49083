#pragma once
// A motion taken from one frame rate to another as it streams, frame by frame: the frames
// out are exactly resample_motion's (core/motion.h) for the whole motion, each as soon as
// the frames in around its time have come. LiveReactor uses two: A from the caller's rate
// to the model's, and B back, so that a game ticking at 60 fps gets what `react` gives for
// a 60 fps clip.
#include <deque>
#include <optional>
#include <vector>

namespace reactgan::runtime {

class StreamResampler {
 public:
  // Frames of `values` floats, from from_fps to to_fps.
  StreamResampler(float from_fps, float to_fps, int values);

  // The next frame in: copied, or taken (`values` floats).
  void push(const float* frame);
  void push(std::vector<float>&& frame);
  // The next frame out, once the frames in that it blends have come: into `out` (`values`
  // floats; false, and `out` untouched, while it has not), or as a new vector.
  bool pop_into(float* out);
  std::optional<std::vector<float>> pop();
  // Once the input has ended: the frames out still to come, `total` frames out in all (the
  // last frame in held past its end, as resample_motion does).
  std::vector<std::vector<float>> finish(int total);
  // How many frames out resample_motion gives for `frames` in: as many as cover them.
  int frames_out(int frames_in) const;
  void reset();

 private:
  // Frame out's time in frames in, the last frame in it blends, and the frame itself when
  // the frames in end at last_in.
  double source_of(int out) const;
  int last_needed(int out) const;
  bool ready() const;  // the next frame out's frames in have all come
  void frame_out(int out, int last_in, float* frame) const;
  std::vector<float> frame_out(int out, int last_in) const;
  void forget_done();
  const std::vector<float>& kept(int in) const { return kept_[in - first_kept_]; }

  float from_fps_, to_fps_;
  int values_;
  std::deque<std::vector<float>> kept_;  // the frames in from first_kept_ on
  int first_kept_ = 0;
  int pushed_ = 0;  // frames in so far
  int given_ = 0;   // frames out so far
};

}  // namespace reactgan::runtime
