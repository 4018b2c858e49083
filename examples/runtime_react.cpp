// A game engine's view of reactgan: react with the Eigen runtime alone (no LibTorch),
// offline for a whole clip and live, frame by frame, with a streaming model.
//
//   runtime_react MODEL/generator.safetensors A.csv > B.csv
//
// A.csv: one frame per line, 45 numbers (x,y,z of SBU's 15 joints, metres, +Y up).
// Prints B's frames in the same format.
#include <cstdio>
#include <exception>

#include "core/error.h"
#include "core/normalisation.h"
#include "datasets/motion_io.h"
#include "runtime/runtime_generator.h"
#include "runtime/streaming_reactor.h"

int main(int argc, char** argv) {
  using namespace reactgan;
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s MODEL/generator.safetensors A.csv > B.csv\n", argv[0]);
    return 2;
  }
  try {
    const runtime::RuntimeGenerator generator = runtime::RuntimeGenerator::load(argv[1]);
    const Motion a = read_motion_csv(argv[2], 15.0f);
    Motion b(a.frames, a.joints, a.fps);
    if (generator.shape().causal) {
      // Live: one frame in, one frame out (after the model's look-ahead).
      runtime::StreamingReactor reactor(generator);
      int f = 0;
      for (int t = 0; t < a.frames; ++t)
        if (auto frame = reactor.push(&a.positions[static_cast<size_t>(t) * 45]))
          std::copy(frame->begin(), frame->end(), &b.positions[static_cast<size_t>(f++) * 45]);
      for (const auto& frame : reactor.finish())
        std::copy(frame.begin(), frame.end(), &b.positions[static_cast<size_t>(f++) * 45]);
    } else {
      // Offline: the whole clip at once, in A's normalised frame and back.
      const NormalisingTransform transform = normalising_transform(a);
      Motion normalised_b(a.frames, a.joints, a.fps);
      normalised_b.positions =
          generator.forward(apply_transform(transform, a).positions.data(), a.frames);
      b = invert_transform(transform, normalised_b);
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
