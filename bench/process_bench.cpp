// Whole-process cost of reacting, as a user or the Blender add-on pays it: `reactgan react`
// started once per clip, and one batch call over SBU fold 1's test clips (the four fold-1
// sets, classes 03-08, copied into a folder). Needs the real SBU copy (skipped without).
#include <benchmark/benchmark.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "datasets/folds.h"

namespace {
namespace fs = std::filesystem;

std::string sbu_dir() {
  const char* env = std::getenv("REACTGAN_SBU_DIR");
  return env && *env ? env : REACTGAN_DEFAULT_SBU_DIR;
}

int run_quietly(const std::string& command) {
  const int status = std::system((command + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// SBU fold 1's test clips copied (the batch never follows links) into a fresh folder.
const fs::path& fold1_copy() {
  static const fs::path folder = [] {
    const fs::path out = fs::temp_directory_path() / "reactgan_bench_fold1";
    fs::remove_all(out);
    for (const std::string& set : reactgan::official_fold_sets(1))
      for (const char* action : {"03", "04", "05", "06", "07", "08"}) {
        const fs::path from = fs::path(sbu_dir()) / set / action;
        if (!fs::is_directory(from)) continue;
        // File by file: fs::copy would give the copies the read-only folders of the source.
        for (const auto& entry : fs::recursive_directory_iterator(from)) {
          if (!entry.is_regular_file()) continue;
          const fs::path to = out / set / action / entry.path().lexically_relative(from);
          fs::create_directories(to.parent_path());
          fs::copy_file(entry.path(), to);
        }
      }
    return out;
  }();
  return folder;
}

int clip_count(const fs::path& folder) {
  int clips = 0;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    clips += entry.path().filename() == "skeleton_pos.txt";
  return clips;
}

void BM_ReactProcess(benchmark::State& state) {
  const fs::path clip = fs::path(sbu_dir()) / "s01s02" / "05" / "001" / "skeleton_pos.txt";
  if (!fs::exists(clip)) return state.SkipWithError("no SBU copy (set REACTGAN_SBU_DIR)");
  const fs::path out = fs::temp_directory_path() / "reactgan_bench_one.txt";
  const std::string command =
      std::string(REACTGAN_BINARY) + " react --input " + clip.string() + " --out " + out.string();
  for (auto _ : state)
    if (run_quietly(command) != 0) return state.SkipWithError(("failed: " + command).c_str());
}
BENCHMARK(BM_ReactProcess)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_ReactBatchProcess(benchmark::State& state) {
  if (!fs::is_directory(sbu_dir()))
    return state.SkipWithError("no SBU copy (set REACTGAN_SBU_DIR)");
  const fs::path& input = fold1_copy();
  const fs::path out = fs::temp_directory_path() / "reactgan_bench_batch";
  const std::string command = std::string(REACTGAN_BINARY) + " react --input " + input.string() +
                              " --out " + out.string() + " --formats " +
                              (state.range(0) ? "txt,glb" : "txt");
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
    if (run_quietly(command) != 0) return state.SkipWithError(("failed: " + command).c_str());
  }
  state.counters["clips"] = clip_count(input);
  state.SetLabel(state.range(0) ? "txt,glb (IK)" : "txt");
}
BENCHMARK(BM_ReactBatchProcess)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Data-parallel scaling: `train --nproc N` for 3 epochs of SBU fold 1 (the sbu preset),
// the whole process (data loading and rendezvous included). Epoch time is the per-epoch
// figure the progress bar prints; this is what a user waits for.
void BM_TrainProcess(benchmark::State& state) {
  if (!fs::is_directory(sbu_dir()))
    return state.SkipWithError("no SBU copy (set REACTGAN_SBU_DIR)");
  const fs::path out = fs::temp_directory_path() / "reactgan_bench_train";
  const std::string command = std::string(REACTGAN_BINARY) + " train --data " + sbu_dir() +
                              " --fold 1 --epochs 3 --nproc " + std::to_string(state.range(0)) +
                              " --out " + out.string();
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
    if (run_quietly(command) != 0) return state.SkipWithError(("failed: " + command).c_str());
  }
}
BENCHMARK(BM_TrainProcess)
    ->ArgName("nproc")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

// What reactgan costs to start at all: --help, no model loaded.
void BM_HelpProcess(benchmark::State& state) {
  const std::string command = std::string(REACTGAN_BINARY) + " --help";
  for (auto _ : state) run_quietly(command);
}
BENCHMARK(BM_HelpProcess)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

}  // namespace
