// Live use as a host pays it, on the models reactgan ships (paired with bench/live_bench.py and
// bench/blender_live_bench.py in bench/live_bench.sh): one frame through the LiveReactor (the
// streaming step with B kept on its start pose and body, what the C API, the Python module
// and Blender's Live step), one frame's IK onto reactgan's humanoid, and a whole 40-frame
// clip through react_in_world with the default model.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "core/body_size.h"
#include "datasets/synthetic.h"
#include "model/runtime/live_reactor.h"
#include "model/runtime/reaction_pipeline.h"
#include "model/runtime/runtime_generator.h"
#include "pipeline/character_files.h"

namespace {

using namespace reactgan;

const runtime::RuntimeGenerator& shipped(const std::string& name) {
  static std::map<std::string, runtime::RuntimeGenerator> models;
  auto found = models.find(name);
  if (found == models.end())
    found = models
                .emplace(name, runtime::RuntimeGenerator::load(std::string(REACTGAN_SOURCE_DIR) +
                                                               "/models/" + name +
                                                               "/generator.safetensors"))
                .first;
  return found->second;
}

// A synthetic handshake resampled to 40 frames: A's motion and B's start pose.
const Interaction& clip() {
  static const Interaction interaction = [] {
    Interaction shake = synthesise_interaction(SynthOptions{}, "s01s02", 5, 0);
    shake.a = resample_motion(shake.a, shake.a.fps * 40.0f / shake.a.frames, 40);
    shake.a.fps = 15.0f;
    return shake;
  }();
  return interaction;
}

void BM_LiveFrame(benchmark::State& state) {
  const Interaction& shake = clip();
  runtime::LiveReactor reactor(shipped("sbu-streaming"), shake.b.positions.data());
  int frame = 0;
  for (auto _ : state) {
    if (frame == shake.a.frames) reactor.reset(), frame = 0;
    benchmark::DoNotOptimize(reactor.step(&shake.a.positions[static_cast<size_t>(frame++) * 45]));
  }
}
BENCHMARK(BM_LiveFrame)->Unit(benchmark::kMicrosecond);

// One tick of a game at 60 fps: A resampled to the model's 15 fps as it comes and B back,
// the model stepping on every fourth tick.
void BM_LiveFrameAt60(benchmark::State& state) {
  const Motion a = resample_motion(clip().a, 60.0f);
  runtime::LiveReactor reactor(shipped("sbu-streaming"), clip().b.positions.data(), false, 60.0f);
  int frame = 0;
  for (auto _ : state) {
    if (frame == a.frames) reactor.reset(), frame = 0;
    benchmark::DoNotOptimize(reactor.step(&a.positions[static_cast<size_t>(frame++) * 45]));
  }
}
BENCHMARK(BM_LiveFrameAt60)->Unit(benchmark::kMicrosecond);

// One frame of B with its start pose (two frames: what Live fits per frame change).
void BM_LiveFitFrame(benchmark::State& state) {
  const Interaction& shake = clip();
  Motion two = shake.b.slice(0, 2);
  pipeline::ExportOptions options;
  options.generated_b = true;
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::fit_character(two, options, "B"));
}
BENCHMARK(BM_LiveFitFrame)->Unit(benchmark::kMicrosecond);

void BM_ReactShipped(benchmark::State& state) {
  const Interaction& shake = clip();
  const Motion start = shake.b.slice(0, 1);
  for (auto _ : state)
    benchmark::DoNotOptimize(runtime::react_in_world(shipped("sbu"), shake.a, &start));
}
BENCHMARK(BM_ReactShipped)->Unit(benchmark::kMillisecond);

}  // namespace
