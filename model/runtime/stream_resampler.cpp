#include "model/runtime/stream_resampler.h"

#include <algorithm>
#include <cmath>

namespace reactgan::runtime {

StreamResampler::StreamResampler(float from_fps, float to_fps, int values)
    : from_fps_(from_fps), to_fps_(to_fps), values_(values) {}

void StreamResampler::reset() {
  kept_.clear();
  first_kept_ = pushed_ = given_ = 0;
}

double StreamResampler::source_of(int out) const {
  // As resample_motion: frame out's time, in frames in.
  return static_cast<double>(out) / to_fps_ * from_fps_;
}

int StreamResampler::last_needed(int out) const {
  const double source = source_of(out);
  const int before = static_cast<int>(source);
  return source > before ? before + 1 : before;  // on a frame in, that frame alone
}

void StreamResampler::frame_out(int out, int last_in, float* frame) const {
  const double source = source_of(out);
  const int before = std::min(static_cast<int>(source), last_in);
  const int after = std::min(before + 1, last_in);
  const float weight = static_cast<float>(std::min(source - before, 1.0));
  const std::vector<float>& from = kept(before);
  const std::vector<float>& to = kept(after);
  for (int i = 0; i < values_; ++i) frame[i] = (1 - weight) * from[i] + weight * to[i];
}

std::vector<float> StreamResampler::frame_out(int out, int last_in) const {
  std::vector<float> frame(values_);
  frame_out(out, last_in, frame.data());
  return frame;
}

void StreamResampler::push(const float* frame) {
  kept_.emplace_back(frame, frame + values_);
  ++pushed_;
}

void StreamResampler::push(std::vector<float>&& frame) {
  kept_.push_back(std::move(frame));
  ++pushed_;
}

bool StreamResampler::ready() const { return last_needed(given_) < pushed_; }

bool StreamResampler::pop_into(float* out) {
  if (!ready()) return false;
  frame_out(given_++, pushed_ - 1, out);
  forget_done();
  return true;
}

std::optional<std::vector<float>> StreamResampler::pop() {
  if (!ready()) return std::nullopt;  // before allocating: a caller may poll every tick
  std::vector<float> frame(values_);
  pop_into(frame.data());
  return frame;
}

void StreamResampler::forget_done() {
  // The frames in before the next frame out's are done with (the last stays, for finish).
  const int next_before = std::min(static_cast<int>(source_of(given_)), pushed_ - 1);
  while (first_kept_ < next_before) {
    kept_.pop_front();
    ++first_kept_;
  }
}

std::vector<std::vector<float>> StreamResampler::finish(int total) {
  std::vector<std::vector<float>> frames;
  if (pushed_ == 0) return frames;
  while (given_ < total) frames.push_back(frame_out(given_++, pushed_ - 1));
  return frames;
}

int StreamResampler::frames_out(int frames_in) const {
  if (frames_in <= 0) return 0;
  // As resample_motion(motion, fps): as many frames out as cover the frames in.
  const double duration = (frames_in - 1) / static_cast<double>(from_fps_);
  return 1 + static_cast<int>(std::floor(duration * to_fps_ + 1e-6));
}

}  // namespace reactgan::runtime
