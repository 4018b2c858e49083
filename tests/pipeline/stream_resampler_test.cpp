// The stream resampler gives resample_motion's frames for the whole motion, each as soon as
// the frames around its time have come: what a live reactor at a game's rate relies on.
#include "model/runtime/stream_resampler.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "core/motion.h"

using namespace reactgan;

namespace {

// A motion of one joint whose every value differs (a curve, not a line, so that a wrong
// blend shows).
Motion wavy_motion(int frames, float fps) {
  Motion motion(frames, 1, fps);
  for (int f = 0; f < frames; ++f)
    motion.at(f, 0) =
        Eigen::Vector3f(std::sin(0.7f * f), std::sin(0.05f * f * f), std::cos(1.3f * f));
  return motion;
}

}  // namespace

TEST_CASE("a stream resampled frame by frame is resample_motion's, each frame on time",
          "[pipeline][live]") {
  struct Rates {
    float from, to;
  };
  for (const Rates rates : {Rates{60, 15}, Rates{15, 60}, Rates{24, 15}, Rates{15, 24},
                            Rates{29.97f, 15}, Rates{120, 15}, Rates{7.5f, 15}})
    for (const int frames : {1, 2, 17, 61}) {
      INFO(rates.from << " to " << rates.to << " fps, " << frames << " frames");
      const Motion in = wavy_motion(frames, rates.from);
      runtime::StreamResampler stream(rates.from, rates.to, 3);
      const int total = stream.frames_out(frames);
      const Motion whole = resample_motion(in, rates.to);
      REQUIRE(total == whole.frames);
      std::vector<std::vector<float>> out;
      for (int f = 0; f < frames; ++f) {
        stream.push(in.positions.data() + 3 * f);
        while (auto frame = stream.pop()) {
          // A frame out comes once the frame in after its time has (or on one exactly).
          const double time = out.size() / static_cast<double>(rates.to);
          CHECK(f / static_cast<double>(rates.from) >= time - 1e-9);
          CHECK((f - 1) / static_cast<double>(rates.from) < time + 1e-9);
          out.push_back(*frame);
        }
      }
      for (auto& frame : stream.finish(total)) out.push_back(frame);
      REQUIRE(out.size() == static_cast<size_t>(total));
      float worst = 0;
      for (int f = 0; f < total; ++f)
        for (int i = 0; i < 3; ++i)
          worst = std::max(worst, std::abs(out[f][i] - whole.positions[3 * f + i]));
      CHECK(worst <= 1e-5f);
      // Past the end, the last frame in is held, as resample_motion holds it.
      runtime::StreamResampler again(rates.from, rates.to, 3);
      for (int f = 0; f < frames; ++f) again.push(in.positions.data() + 3 * f);
      const std::vector<std::vector<float>> longer = again.finish(total + 3);
      REQUIRE(longer.size() == static_cast<size_t>(total + 3));
      CHECK(longer.back()[1] == Approx(in.at(frames - 1, 0).y()));
    }
}

TEST_CASE("a stream resampler starts over on reset", "[pipeline][live]") {
  const Motion in = wavy_motion(20, 60);
  runtime::StreamResampler stream(60, 15, 3);
  for (int f = 0; f < 9; ++f) stream.push(in.positions.data() + 3 * f);
  while (stream.pop()) {
  }
  stream.reset();
  CHECK(stream.finish(2).empty());  // nothing in since
  stream.push(in.positions.data() + 3 * 5);
  const auto first = stream.pop();
  REQUIRE(first);
  CHECK((*first)[0] == in.at(5, 0).x());
}

TEST_CASE("a stream resampler pops into the caller's buffer and takes frames given to it",
          "[pipeline][live]") {
  const Motion in = wavy_motion(30, 24);
  runtime::StreamResampler copied(24, 15, 3), taken(24, 15, 3);
  float frame[3] = {-7, -7, -7};
  int popped = 0;
  for (int f = 0; f < in.frames; ++f) {
    copied.push(in.positions.data() + 3 * f);
    taken.push(std::vector<float>(in.positions.begin() + 3 * f, in.positions.begin() + 3 * f + 3));
    while (const auto expected = copied.pop()) {
      REQUIRE(taken.pop_into(frame));
      CHECK(std::vector<float>(frame, frame + 3) == *expected);
      ++popped;
    }
    // Nothing more is ready: pop_into says so and leaves the buffer as it was.
    const std::vector<float> before(frame, frame + 3);
    CHECK_FALSE(taken.pop_into(frame));
    CHECK(std::vector<float>(frame, frame + 3) == before);
  }
  CHECK(popped + static_cast<int>(taken.finish(taken.frames_out(in.frames)).size()) ==
        taken.frames_out(in.frames));
}
