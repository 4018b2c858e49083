// Training speed, and react latency of LibTorch eager and of the Eigen runtime on the same
// model, beside the model's FLOPs and the machine's measured GEMM rate. Real data (SBU fold 1) when
// REACTGAN_SBU_DIR or
// ../shared/data/sbu has it, the synthetic default otherwise.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <filesystem>
#include <map>

#include "core/normalisation.h"
#include "datasets/folds.h"
#include "datasets/sbu_reader.h"
#include "datasets/synthetic.h"
#include "model/runtime/runtime_generator.h"
#include "model/runtime/small_gemm.h"
#include "model/runtime/streaming_reactor.h"
#include "model/train/batch.h"
#include "model/train/flops.h"
#include "model/train/generator.h"
#include "model/train/generator_io.h"
#include "model/train/losses.h"
#include "model/train/trainer.h"

using namespace reactgan;

namespace {

struct FoldData {
  std::vector<Interaction> train, test;
  std::string source;
};

const FoldData& fold1() {
  static const FoldData data = [] {
    const char* env = std::getenv("REACTGAN_SBU_DIR");
    const std::string dir = env && *env ? env : REACTGAN_DEFAULT_SBU_DIR;
    std::vector<Interaction> all;
    FoldData out;
    if (std::filesystem::is_directory(dir)) {
      all = scan_sbu_dataset(dir, 15.0f).interactions;
      out.source = "sbu";
    } else {
      all = synthesise_dataset(SynthOptions{});
      out.source = "synthetic";
    }
    std::vector<Interaction> kept;
    for (Interaction& interaction : all)
      if (interaction.label >= 3) {  // the paper's classes
        normalise(interaction);
        kept.push_back(std::move(interaction));
      }
    const Split split = split_by_official_fold(kept, 1);
    for (int i : split.train) out.train.push_back(kept[i]);
    for (int i : split.test) out.test.push_back(kept[i]);
    return out;
  }();
  return data;
}

// The machine's dense GEMM rate through LibTorch's BLAS (the ceiling for LSTM gates).
void BM_Gemm(benchmark::State& state) {
  const int64_t n = state.range(0);
  const int threads_before = torch::get_num_threads();
  torch::set_num_threads(static_cast<int>(state.range(1)));
  const torch::Tensor a = torch::randn({n, n}), b = torch::randn({n, n});
  for (auto _ : state) benchmark::DoNotOptimize(torch::mm(a, b));
  torch::set_num_threads(threads_before);
  state.counters["GFLOP/s"] = benchmark::Counter(
      2.0 * n * n * n, benchmark::Counter::kIsIterationInvariantRate, benchmark::Counter::kIs1000);
}
BENCHMARK(BM_Gemm)
    ->ArgsProduct({{256, 512}, {1, 2}})
    ->ArgNames({"n", "threads"})
    ->Unit(benchmark::kMillisecond);

// One frame's product in the fused decoder (B's LSTM gates at the sbu preset: [x ; h] is
// 445 wide, 4 x 200 gates) on weights packed once, as the training step runs it per
// thread: 32 rows on one thread, 16 on each of two.
void BM_SmallGemm(benchmark::State& state) {
  const int64_t rows = state.range(0), inner = 445, columns = 800;
  const torch::Tensor a = torch::randn({rows, inner}), weights = torch::randn({columns, inner});
  const fused::PackedMatrix packed(weights.data_ptr<float>(), inner, columns, 1, inner);
  std::vector<float> c(static_cast<size_t>(rows * columns));
  for (auto _ : state) {
    fused::small_gemm(a.data_ptr<float>(), inner, rows, packed, c.data(), columns,
                      fused::Start::zero);
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["GFLOP/s"] = benchmark::Counter(2.0 * rows * inner * columns,
                                                 benchmark::Counter::kIsIterationInvariantRate,
                                                 benchmark::Counter::kIs1000);
  state.SetLabel(fused::small_gemm_vectorised() ? "AVX-512" : "portable (Eigen)");
}
BENCHMARK(BM_SmallGemm)->ArgName("rows")->Arg(16)->Arg(32)->Unit(benchmark::kMicrosecond);

ModelConfig bench_config(const std::string& preset) {
  ModelConfig config = preset_config(preset);
  config.class_ids = {3, 4, 5, 7, 8};
  return config;
}

// The same weights for LibTorch and the runtime.
const std::string& bench_weights(const std::string& preset) {
  static std::map<std::string, std::string> paths;
  std::string& path = paths[preset];
  if (path.empty()) {
    torch::manual_seed(1);
    ReactionGenerator generator(bench_config(preset));
    path = (std::filesystem::temp_directory_path() / ("reactgan-bench-" + preset + ".safetensors"))
               .string();
    save_generator_safetensors(generator, path);
  }
  return path;
}

void add_rate_counters(benchmark::State& state, const ModelConfig& config, int64_t frames,
                       int64_t batch) {
  const double flops = generator_forward_flops(config, static_cast<int>(frames));
  state.counters["interactions/s"] =
      benchmark::Counter(double(batch), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["GFLOP/s"] = benchmark::Counter(
      flops * batch, benchmark::Counter::kIsIterationInvariantRate, benchmark::Counter::kIs1000);
  state.counters["MFLOP/interaction"] = flops / 1e6;
}

// LibTorch eager forward of the sbu-preset generator: args (frames, batch, threads).
void BM_ReactLibTorch(benchmark::State& state) {
  const int64_t frames = state.range(0), batch = state.range(1);
  const int threads_before = torch::get_num_threads();
  torch::set_num_threads(static_cast<int>(state.range(2)));
  const ModelConfig config = bench_config("sbu");
  ReactionGenerator generator = load_generator_safetensors(bench_weights("sbu"));
  torch::NoGradGuard no_grad;
  const torch::Tensor a = torch::randn({batch, frames, 45}) * 0.3;
  const torch::Tensor mask = torch::ones({batch, frames});
  const torch::Tensor lengths = torch::full({batch}, frames, torch::kLong);
  for (auto _ : state) benchmark::DoNotOptimize(generator->forward(a, mask, lengths).poses);
  add_rate_counters(state, config, frames, batch);
  torch::set_num_threads(threads_before);
}
BENCHMARK(BM_ReactLibTorch)
    ->ArgsProduct({{20, 40, 80}, {1, 32}, {1, 2}})
    ->ArgNames({"T", "batch", "threads"})
    ->Unit(benchmark::kMillisecond);

// The Eigen runtime (single-threaded): args (frames, batch).
void BM_ReactRuntime(benchmark::State& state) {
  const int64_t frames = state.range(0), batch = state.range(1);
  const runtime::RuntimeGenerator generator = runtime::RuntimeGenerator::load(bench_weights("sbu"));
  torch::manual_seed(2);
  const torch::Tensor a = (torch::randn({batch, frames, 45}) * 0.3).contiguous();
  std::vector<const float*> inputs;
  for (int64_t k = 0; k < batch; ++k) inputs.push_back(a[k].data_ptr<float>());
  for (auto _ : state)
    benchmark::DoNotOptimize(generator.forward(inputs, static_cast<int>(frames)));
  add_rate_counters(state, bench_config("sbu"), frames, batch);
}
BENCHMARK(BM_ReactRuntime)
    ->ArgsProduct({{20, 40, 80}, {1, 32}})
    ->ArgNames({"T", "batch"})
    ->Unit(benchmark::kMillisecond);

// Live use: the latency of one frame through the streaming reactor (sbu_streaming preset),
// over 40-frame clips.
void BM_StreamingFrame(benchmark::State& state) {
  const runtime::RuntimeGenerator generator =
      runtime::RuntimeGenerator::load(bench_weights("sbu_streaming"));
  const Interaction clip = synthesise_interaction(SynthOptions{}, "s01s02", 8, 0);
  runtime::StreamingReactor reactor(generator);
  int frame = 0;
  for (auto _ : state) {
    if (frame == 40 || frame == clip.a.frames) reactor.reset(), frame = 0;
    benchmark::DoNotOptimize(reactor.push(&clip.a.positions[static_cast<size_t>(frame++) * 45]));
  }
}
BENCHMARK(BM_StreamingFrame)->Unit(benchmark::kMicrosecond);

// Fold 1's first clips, each resampled in time to exactly T frames (SBU's run 10-46), and
// pointers to them as a batch.
struct Clips {
  std::vector<Interaction> clips;
  std::vector<const Interaction*> items;
};
Clips clips_of_length(int frames, int count) {
  Clips out;
  for (const Interaction& interaction : fold1().train) {
    if (static_cast<int>(out.clips.size()) == count) break;
    Interaction clip = interaction;
    const float fps = clip.a.fps * static_cast<float>(frames) / static_cast<float>(clip.a.frames);
    clip.a = resample_motion(clip.a, fps, frames), clip.b = resample_motion(clip.b, fps, frames);
    out.clips.push_back(std::move(clip));
  }
  for (const Interaction& clip : out.clips) out.items.push_back(&clip);
  return out;
}

// One generator training step as ../shared/peers/pytorch_generator.py times it: the paper's
// generator at the sbu preset (the paper's mode: no start condition), batch 32 of T frames,
// forward, L1, backward, RMSprop step. Run the peer beside it to compare (same session).
void train_step_benchmark(benchmark::State& state, bool fused_attention) {
  const int frames = static_cast<int>(state.range(0)),
            batch_size = static_cast<int>(state.range(1));
  const int threads_before = torch::get_num_threads();
  torch::set_num_threads(static_cast<int>(state.range(2)));
  ModelConfig config = preset_config("sbu");
  config.condition = "none", config.decode = "absolute";
  config.class_ids = {3, 4, 5, 7, 8};
  const Clips clips = clips_of_length(frames, batch_size);
  torch::manual_seed(1);
  ReactionGenerator generator(config);
  generator->fused = generator->attention->fused = fused_attention;
  torch::optim::RMSprop optimizer(generator->parameters(),
                                  torch::optim::RMSpropOptions(config.learning_rate));
  const Batch batch = make_batch(clips.items, config);
  for (auto _ : state) {
    const torch::Tensor fake =
        generator->forward(batch.a, batch.mask, batch.lengths, batch.start).poses;
    const torch::Tensor loss = l1_loss(fake, batch.b, batch.mask);
    optimizer.zero_grad();
    loss.backward();
    optimizer.step();
  }
  const double flops = generator_training_flops(config, frames) * batch_size;
  state.counters["generator GFLOP/s"] = benchmark::Counter(
      flops, benchmark::Counter::kIsIterationInvariantRate, benchmark::Counter::kIs1000);
  torch::set_num_threads(threads_before);
}
void BM_TrainStep(benchmark::State& state) { train_step_benchmark(state, true); }
// The same step with the attention as plain LibTorch expressions (before the fused ops).
void BM_TrainStepUnfused(benchmark::State& state) { train_step_benchmark(state, false); }
BENCHMARK(BM_TrainStep)
    ->ArgNames({"T", "batch", "threads"})
    ->Args({40, 32, 1})
    ->Args({40, 32, 2})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);
BENCHMARK(BM_TrainStepUnfused)
    ->ArgNames({"T", "batch", "threads"})
    ->Args({40, 32, 1})
    ->Args({40, 32, 2})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

// One step of train as it runs by default (B's start state, residual steps, the paper's
// five losses): the discriminators on real and generated B, then the generator through
// them, its moving average, both RMSprop steps; batch 32 of T frames.
void BM_GanStep(benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0)),
            batch_size = static_cast<int>(state.range(1));
  const int threads_before = torch::get_num_threads();
  torch::set_num_threads(static_cast<int>(state.range(2)));
  ModelConfig config = preset_config("sbu");
  config.class_ids = {3, 4, 5, 7, 8};
  const Clips clips = clips_of_length(frames, batch_size);
  TrainingSteps steps(config, clips.clips);
  for (auto _ : state) steps.run(clips.items);
  torch::set_num_threads(threads_before);
}
BENCHMARK(BM_GanStep)
    ->ArgNames({"T", "batch", "threads"})
    ->Args({40, 32, 1})
    ->Args({40, 32, 2})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

// One training epoch (sbu preset, default losses, batch 32) on fold 1's training sets,
// including the validation pass and the checkpoint write of that epoch.
void BM_TrainEpoch(benchmark::State& state) {
  const FoldData& data = fold1();
  const int threads_before = torch::get_num_threads();
  torch::set_num_threads(static_cast<int>(state.range(0)));
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "reactgan-bench-train";
  int epochs = 0;
  double frames = 0;
  for (const Interaction& interaction : data.train) frames += interaction.a.frames;
  ModelConfig config = preset_config("sbu");
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    TrainRequest request;
    request.config = config;
    request.model_dir = dir.string();
    request.epochs = 1;
    train_reaction_gan(request, data.train, {});
    ++epochs;
  }
  std::filesystem::remove_all(dir);
  const double mean_frames = frames / data.train.size();
  const double flops =
      generator_training_flops(config, static_cast<int>(mean_frames)) * data.train.size();
  state.counters["sequences/s"] =
      benchmark::Counter(double(data.train.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["generator GFLOP/s"] = benchmark::Counter(
      flops, benchmark::Counter::kIsIterationInvariantRate, benchmark::Counter::kIs1000);
  state.counters["generator GFLOP/epoch"] = flops / 1e9;
  state.SetLabel(data.source + " fold 1, " + std::to_string(data.train.size()) + " sequences");
  torch::set_num_threads(threads_before);
}
BENCHMARK(BM_TrainEpoch)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
