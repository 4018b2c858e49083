// A game engine's view of reactgan: react with the Eigen runtime alone (no LibTorch),
// offline for a whole clip and live, frame by frame, with a streaming model.
//
//   runtime_react MODEL/generator.safetensors A [B_START] > B.csv
//
// A: a .csv of one frame per line, 45 numbers (x,y,z of SBU's 15 joints, metres, +Y up), a
// 15-joint .json or an SBU skeleton_pos.txt (which carries B too: its first frame is then B's
// start). B_START (optional, any of those): B's start pose is its B's first frame, or its only
// character's, for start-conditioned models: B starts there and keeps that pose's bone
// lengths. Prints B's frames like A.csv.
#include <cstdio>
#include <exception>

#include "core/error.h"
#include "datasets/motion_io.h"
#include "model/runtime/live_reactor.h"
#include "model/runtime/reaction_pipeline.h"
#include "model/runtime/runtime_generator.h"

int main(int argc, char** argv) {
  using namespace reactgan;
  if (argc != 3 && argc != 4) {
    std::fprintf(
        stderr,
        "usage: %s MODEL/generator.safetensors A.csv|skeleton_pos.txt|A.json [B_START] > B.csv\n",
        argv[0]);
    return 2;
  }
  try {
    const runtime::RuntimeGenerator generator = runtime::RuntimeGenerator::load(argv[1]);
    const Interaction input = read_interaction_input(argv[2], 15.0f);
    const Motion& a = input.a;
    const Interaction start = argc == 4 ? read_interaction_input(argv[3], 15.0f) : input;
    const Motion& start_character = start.b.empty() && argc == 4 ? start.a : start.b;
    const Motion start_world = start_character.empty() ? Motion() : start_character.slice(0, 1);
    Motion b(a.frames, a.joints, a.fps);
    if (generator.shape().causal) {
      // Live: one frame in, one frame out (after the model's look-ahead).
      runtime::LiveReactor reactor(generator,
                                   start_world.empty() ? nullptr : start_world.positions.data());
      int f = 0;
      for (int t = 0; t < a.frames; ++t)
        if (auto frame = reactor.step(&a.positions[static_cast<size_t>(t) * 45]))
          std::copy(frame->begin(), frame->end(), &b.positions[static_cast<size_t>(f++) * 45]);
      // B starts as it stands and keeps its body (what `reactgan react` does too).
      for (const auto& frame : reactor.finish())
        std::copy(frame.begin(), frame.end(), &b.positions[static_cast<size_t>(f++) * 45]);
    } else {
      // Offline: the whole clip, by the pipeline `reactgan react` runs (A's frame, the
      // model's frame rate, windows for long clips, B eased into its start pose).
      b = runtime::react_in_world(generator, a, start_world.empty() ? nullptr : &start_world).b;
    }
    for (int f = 0; f < b.frames; ++f)
      for (int i = 0; i < 45; ++i)
        std::printf("%.6f%c", b.positions[static_cast<size_t>(f) * 45 + i], i == 44 ? '\n' : ',');
  } catch (const std::exception& error) {
    std::fprintf(stderr, "runtime_react: %s\n", error.what());
    return 1;
  }
  return 0;
}
