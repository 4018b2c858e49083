// IK and file export throughput on real SBU skeletons (the synthetic default without them).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "datasets/sbu_reader.h"
#include "datasets/synthetic.h"
#include "exporters/bvh.h"
#include "exporters/gltf_writer.h"
#include "pipeline/batch_convert.h"
#include "retarget/humanoid_fit.h"

using namespace reactgan;

namespace {

const std::vector<Interaction>& interactions() {
  static const std::vector<Interaction> data = [] {
    const char* env = std::getenv("REACTGAN_SBU_DIR");
    const std::string dir = env && *env ? env : REACTGAN_DEFAULT_SBU_DIR;
    if (std::filesystem::is_directory(dir)) return scan_sbu_dataset(dir, 15.0f).interactions;
    return synthesise_dataset(SynthOptions{});
  }();
  return data;
}

double total_frames() {
  double frames = 0;
  for (const Interaction& interaction : interactions())
    frames += interaction.a.frames + interaction.b.frames;
  return frames;
}

// IK of every character of the dataset onto the humanoid rig.
void BM_IkFit(benchmark::State& state) {
  for (auto _ : state)
    for (const Interaction& interaction : interactions()) {
      benchmark::DoNotOptimize(fit_humanoid(interaction.a));
      benchmark::DoNotOptimize(fit_humanoid(interaction.b));
    }
  state.counters["frames/s"] =
      benchmark::Counter(total_frames(), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_IkFit)->Unit(benchmark::kMillisecond);

struct Fitted {
  IkResult a, b;
};
const std::vector<Fitted>& fitted() {
  static const std::vector<Fitted> out = [] {
    std::vector<Fitted> fits;
    for (const Interaction& interaction : interactions())
      fits.push_back({fit_humanoid(interaction.a), fit_humanoid(interaction.b)});
    return fits;
  }();
  return out;
}

// Serialising already-fitted characters (the file writes go to a temp folder).
void BM_BvhExport(benchmark::State& state) {
  for (auto _ : state)
    for (const Fitted& fit : fitted()) {
      benchmark::DoNotOptimize(format_bvh(fit.a.rig, fit.a.animation));
      benchmark::DoNotOptimize(format_bvh(fit.b.rig, fit.b.animation));
    }
  state.counters["frames/s"] =
      benchmark::Counter(total_frames(), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BvhExport)->Unit(benchmark::kMillisecond);

void BM_GlbExport(benchmark::State& state) {
  const std::string path = (std::filesystem::temp_directory_path() / "reactgan-bench.glb").string();
  for (auto _ : state)
    for (const Fitted& fit : fitted())
      write_gltf(
          path,
          {{"A", fit.a.rig, fit.a.animation, kColorA}, {"B", fit.b.rig, fit.b.animation, kColorB}},
          true);
  std::filesystem::remove(path);
  state.counters["frames/s"] =
      benchmark::Counter(total_frames(), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_GlbExport)->Unit(benchmark::kMillisecond);

// IK with the optional Ceres refinement, on every 13th sequence (it is ~400x slower).
void BM_IkFitRefined(benchmark::State& state) {
  IkOptions refine;
  refine.refine = true;
  double frames = 0;
  for (size_t i = 0; i < interactions().size(); i += 13)
    frames += interactions()[i].a.frames + interactions()[i].b.frames;
  for (auto _ : state)
    for (size_t i = 0; i < interactions().size(); i += 13) {
      benchmark::DoNotOptimize(fit_humanoid(interactions()[i].a, refine));
      benchmark::DoNotOptimize(fit_humanoid(interactions()[i].b, refine));
    }
  state.counters["frames/s"] =
      benchmark::Counter(frames, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_IkFitRefined)->Unit(benchmark::kMillisecond);

// `reactgan convert` of the whole dataset folder to glb, bvh and exr: reading, IK and
// writing every file, on all cores (the time a user waits).
void BM_ConvertDataset(benchmark::State& state) {
  const char* env = std::getenv("REACTGAN_SBU_DIR");
  std::string data = env && *env ? env : REACTGAN_DEFAULT_SBU_DIR;
  const std::filesystem::path work =
      std::filesystem::temp_directory_path() / "reactgan-bench-convert";
  if (!std::filesystem::is_directory(data)) {  // the synthetic default, written once
    data = (work / "synthetic").string();
    if (!std::filesystem::exists(data))
      write_sbu_dataset(interactions(), data, "synthetic (benchmark)\n");
  }
  pipeline::ConvertRequest request;
  request.data_dir = data;
  request.out_dir = (work / "out").string();
  request.formats = {"glb", "bvh", "exr"};
  pipeline::ConvertReport report;
  for (auto _ : state) report = pipeline::convert_dataset(request);
  std::filesystem::remove_all(work);
  state.counters["sequences"] = report.converted;
  state.counters["files"] = report.files_written;
  state.counters["frames/s"] =
      benchmark::Counter(total_frames(), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ConvertDataset)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
