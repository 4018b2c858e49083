// The sampler (ModelConfig::noise_dims): z per seed, its path through both runtimes, the
// diversity hinge, training that makes samples differ, and the sampling scores of eval.
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>

#include "core/metrics.h"
#include "core/normalisation.h"
#include "datasets/synthetic.h"
#include "model/runtime/reaction_noise.h"
#include "model/runtime/runtime_generator.h"
#include "model/runtime/streaming_reactor.h"
#include "model/train/batch.h"
#include "model/train/evaluation.h"
#include "model/train/generator_io.h"
#include "model/train/losses.h"
#include "model/train/reaction_model.h"
#include "model/train/trainer.h"
#include "tests/model/runtime_compare.h"
#include "tests/model/synthetic_data.h"
#include "tests/temp_dir.h"

// After the LibTorch headers: c10's logging defines a CHECK macro of its own.
#include <catch2/catch.hpp>

using namespace reactgan;
using reactgan::testing::max_difference;
using reactgan::testing::synthetic;

namespace {

ModelConfig sampler_config(bool causal) {
  ModelConfig config = preset_config("tiny");
  config.noise_dims = 6;
  config.condition = "start";
  config.decode = "residual";
  config.decoder_sees_a = true;  // z's rows come after A's in the decoder's input
  config.causal = causal;
  config.lookahead = causal ? 2 : 0;
  config.class_ids = {3, 8};
  return config;
}

Motion shifted(const Motion& motion, float dx) {
  Motion out = motion;
  for (int f = 0; f < out.frames; ++f)
    for (int j = 0; j < out.joints; ++j) out.at(f, j).x() += dx;
  return out;
}
}  // namespace

TEST_CASE("sample k of a seed is one z everywhere, drawn from N(0, 1)", "[model][sampler]") {
  CHECK(runtime::reaction_noise(16, 7, 3) == runtime::reaction_noise(16, 7, 3));
  CHECK(runtime::reaction_noise(16, 7, 3) != runtime::reaction_noise(16, 7, 4));
  CHECK(runtime::reaction_noise(16, 7, 3) != runtime::reaction_noise(16, 8, 3));
  CHECK(runtime::reaction_noise(5, 1, 1).size() == 5);  // odd sizes too
  // Over many draws: mean 0, variance 1 (standard errors 0.007 and 0.01 for 20000 values).
  std::vector<float> values;
  for (int k = 1; k <= 1250; ++k) {
    const std::vector<float> z = runtime::reaction_noise(16, 1, k);
    values.insert(values.end(), z.begin(), z.end());
  }
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  double variance = 0;
  for (float v : values) variance += (v - mean) * (v - mean) / values.size();
  CHECK(std::abs(mean) < 0.03);
  CHECK(std::abs(variance - 1.0) < 0.04);
}

TEST_CASE("the Eigen runtime reacts with z as LibTorch does, offline and streaming",
          "[model][sampler][runtime]") {
  TempDir dir;
  for (bool causal : {false, true}) {
    INFO((causal ? "causal" : "offline"));
    torch::manual_seed(11);
    ReactionGenerator generator(sampler_config(causal));
    generator->eval();
    const std::string path = dir.file(causal ? "causal.safetensors" : "offline.safetensors");
    save_generator_safetensors(generator, path);
    const runtime::RuntimeGenerator runtime = runtime::RuntimeGenerator::load(path);
    REQUIRE(runtime.shape().noise_dims == 6);
    torch::NoGradGuard no_grad;

    const int frames = 25;
    const torch::Tensor a = (torch::randn({1, frames, 45}) * 0.4).contiguous();
    const torch::Tensor start = (torch::randn({1, 45}) * 0.4).contiguous();
    const torch::Tensor mask = torch::ones({1, frames});
    const torch::Tensor lengths = torch::full({1}, frames, torch::kLong);
    const std::vector<float> z = runtime::reaction_noise(6, 3, 1);
    const torch::Tensor noise = torch::tensor(z).view({1, 6});
    const torch::Tensor with_z = generator->forward(a, mask, lengths, start, noise).poses;
    const torch::Tensor typical = generator->forward(a, mask, lengths, start).poses;
    const std::vector<float> runtime_z =
        runtime.forward(a.data_ptr<float>(), frames, nullptr, start.data_ptr<float>(), z.data());
    const std::vector<float> runtime_typical =
        runtime.forward(a.data_ptr<float>(), frames, nullptr, start.data_ptr<float>());
    CHECK(max_difference(with_z[0], runtime_z) <= 1e-5f);
    CHECK(max_difference(typical[0], runtime_typical) <= 1e-5f);  // no z is z = 0
    CHECK(max_difference(with_z[0], runtime_typical) > 1e-3f);    // z changes B

    if (!causal) continue;
    // Streaming with set_noise gives the offline sample, frame for frame.
    Motion a_world(frames, 15, 15.0f);
    std::copy(a.data_ptr<float>(), a.data_ptr<float>() + frames * 45, a_world.positions.begin());
    const NormalisingTransform transform = normalising_transform(a_world);
    const Motion a_normalised = apply_transform(transform, a_world);
    Motion start_world(1, 15, 15.0f);
    std::copy(start.data_ptr<float>(), start.data_ptr<float>() + 45, start_world.positions.begin());
    const Motion start_normalised = apply_transform(transform, start_world);
    const std::vector<float> offline =
        runtime.forward(a_normalised.positions.data(), frames, nullptr,
                        start_normalised.positions.data(), z.data());
    runtime::StreamingReactor reactor(runtime);
    reactor.set_start(start_world.positions.data());
    reactor.set_noise(z.data());
    std::vector<std::vector<float>> streamed;
    for (int f = 0; f < frames; ++f)
      if (auto frame = reactor.push(a_world.positions.data() + f * 45)) streamed.push_back(*frame);
    for (auto& frame : reactor.finish()) streamed.push_back(frame);
    REQUIRE(streamed.size() == static_cast<size_t>(frames));
    CHECK(reactor.frames_pushed() == frames);
    CHECK(testing::streamed_vs_offline(streamed, offline, transform) <= 1e-4f);
  }
}

TEST_CASE("the diversity hinge: sqrt(target) - sqrt(AFD between the samples), at least 0",
          "[model][sampler][losses]") {
  // Sequence 0: one joint 0.3 m apart on 3 real frames (AFD 0.09 / 15 = 0.006 m^2); its
  // padded frames differ by metres and must not count. Sequence 1: 0.6 m (AFD 0.024).
  torch::Tensor first = torch::zeros({2, 5, 45}), second = torch::zeros({2, 5, 45});
  second.index_put_({0, torch::indexing::Slice(0, 3), 0}, 0.3);
  second.index_put_({0, torch::indexing::Slice(3, 5)}, 9.0);
  second.index_put_({1, torch::indexing::Slice(), 0}, 0.6);
  torch::Tensor mask = torch::ones({2, 5});
  mask.index_put_({0, torch::indexing::Slice(3, 5)}, 0.0);
  const torch::Tensor distance = reaction_distance(first, second, mask);
  CHECK(distance[0].item<float>() == Approx(0.006).epsilon(1e-5));
  CHECK(distance[1].item<float>() == Approx(0.024).epsilon(1e-5));
  // Target 0.015: sequence 0 falls short by sqrt(0.015) - sqrt(0.006); sequence 1 is past it.
  const double expected = (std::sqrt(0.015) - std::sqrt(0.006)) / 2;
  CHECK(diversity_loss(first, second, mask, 0.015f).item<float>() ==
        Approx(expected).epsilon(1e-4));
  CHECK(diversity_loss(first, second, mask, 0.005f).item<float>() == 0.0f);
}

namespace {
// A tiny start-conditioned residual sampler with four noise values.
TrainRequest tiny_sampler_request(int batch_size) {
  TrainRequest request;
  request.config = preset_config("tiny");
  request.config.batch_size = batch_size;
  request.config.noise_dims = 4;
  request.config.condition = "start";
  request.config.decode = "residual";
  return request;
}
}  // namespace

TEST_CASE("training a sampler makes two samples of one A differ - without the hinge they do not",
          "[model][sampler][training]") {
  TempDir dir;
  const auto train = synthetic(2, {3, 8}, {"s01s02", "s02s03"});
  std::vector<const Motion*> a;
  std::vector<const float*> starts;
  for (const Interaction& interaction : train)
    a.push_back(&interaction.a), starts.push_back(interaction.b.positions.data());
  auto spread_after_training = [&](float weight, const std::string& name) {
    TrainRequest request = tiny_sampler_request(4);
    request.config.diversity_weight = weight;
    request.config.diversity_target = 0.01f;
    request.model_dir = dir.file(name);
    request.epochs = 25;
    train_reaction_gan(request, train, {});
    const ReactionModel model = ReactionModel::load(request.model_dir);
    const std::vector<Motion> one =
        model.react_normalised(a, starts, runtime::reaction_noise(4, 1, 1));
    const std::vector<Motion> two =
        model.react_normalised(a, starts, runtime::reaction_noise(4, 1, 2));
    // The same z gives the same reaction.
    CHECK(model.react_normalised(a, starts, runtime::reaction_noise(4, 1, 1))[0].positions ==
          one[0].positions);
    double spread = 0;
    for (size_t i = 0; i < one.size(); ++i)
      spread += average_frame_distance(one[i], two[i]) / one.size();
    return spread;
  };
  const double with_hinge = spread_after_training(30.0f, "hinge");
  const double without = spread_after_training(0.0f, "none");
  INFO("AFD between two samples: with the hinge " << with_hinge << ", without " << without);
  CHECK(with_hinge > 0.5 * 0.01);  // most of the way to the target
  CHECK(with_hinge > 3 * without);
}

TEST_CASE("the variety loss lets each sample react as one person does, not as their mean",
          "[model][sampler][training]") {
  // One A, two recorded B's from the same start: one slides 0.4 m to its left over the
  // clip, the other 0.4 m to its right. Their mean stands still.
  const Interaction base = synthetic(1, {3}, {"s01s02"})[0];
  std::vector<Interaction> train;
  for (float side : {1.0f, -1.0f})
    for (int copy = 0; copy < 4; ++copy) {
      Interaction sliding = base;
      sliding.b = base.b.held_first_frame();
      for (int f = 0; f < sliding.b.frames; ++f)
        for (int j = 0; j < sliding.b.joints; ++j)
          sliding.b.at(f, j).x() += side * 0.4f * f / (sliding.b.frames - 1);
      train.push_back(sliding);
    }
  // Over eight samples, how far the nearest one ends from each recorded B's end (m), the
  // two summed: samples that all stand at one point, anywhere, are 0.8 m off in all.
  auto miss_after_training = [&](bool variety, int samples, const std::string& name) {
    TempDir dir;
    TrainRequest request = tiny_sampler_request(8);
    request.config.class_ids = {3};
    request.config.diversity_weight = 0;  // the variety loss alone parts the samples
    request.config.adversarial = request.config.multiclass = false;
    // Squared error, whose optimum for one A is the mean of its B's (L1's is anywhere
    // between two equal halves, so it would part samples by chance).
    request.config.l1_loss = false;
    request.config.l2_loss = true;
    request.config.variety_loss = variety;
    request.config.variety_samples = samples;
    request.model_dir = dir.file(name);
    request.epochs = 60;
    train_reaction_gan(request, train, {});
    const ReactionModel model = ReactionModel::load(request.model_dir);
    const int last = base.b.frames - 1;
    double nearest_left = 1e9, nearest_right = 1e9;
    for (uint64_t seed = 1; seed <= 8; ++seed) {
      const Motion b = model.react_normalised({&base.a}, {base.b.positions.data()},
                                              runtime::reaction_noise(4, 1, seed))[0];
      const double slide = pelvis(b, last).x() - pelvis(b, 0).x();
      nearest_left = std::min(nearest_left, std::abs(slide - 0.4));
      nearest_right = std::min(nearest_right, std::abs(slide + 0.4));
    }
    return nearest_left + nearest_right;
  };
  const double with_variety = miss_after_training(true, 2, "variety");
  // Four samples per clip, the closest taking the recording's terms: still one near each end.
  const double with_four = miss_after_training(true, 4, "variety4");
  const double without = miss_after_training(false, 2, "each");
  INFO("nearest samples' miss of the two recorded ends (m): variety "
       << with_variety << ", four samples " << with_four << ", each " << without);
  CHECK(with_variety < 0.25);  // a sample near each recorded end (0.08 when written)
  CHECK(with_four < 0.25);
  CHECK(without > 0.5);  // the samples near the mean, which stands still (0.64)
}

TEST_CASE("eval's sampling scores: per-sample AFD, best of K and APD by hand",
          "[model][sampler][eval]") {
  const auto data = synthetic(1, {3, 4}, {"s01s02", "s02s03"});
  std::vector<const Interaction*> items;
  std::vector<Motion> typical, near, far;
  for (const Interaction& interaction : data) {
    items.push_back(&interaction);
    typical.push_back(interaction.b);
    near.push_back(shifted(interaction.b, 0.1f));  // AFD 0.01 m^2
    far.push_back(shifted(interaction.b, -0.3f));  // AFD 0.09; 0.4 m from near: APD 0.16
  }
  ClassifierOptions classifier;
  classifier.units = 8;
  classifier.layers = 1;
  classifier.epochs = 2;
  const EvaluationReport report =
      score_reactions(items, typical, items, {3, 4}, classifier, {}, {near, far});
  CHECK(report.mean.afd == 0.0);  // the table scores the typical reaction
  REQUIRE(report.sampling.samples == 2);
  REQUIRE(report.sampling.afd_per_sample.size() == 2);
  CHECK(report.sampling.afd_per_sample[0] == Approx(0.01).epsilon(1e-4));
  CHECK(report.sampling.afd_per_sample[1] == Approx(0.09).epsilon(1e-4));
  CHECK(report.sampling.afd_mean == Approx(0.05).epsilon(1e-4));
  CHECK(report.sampling.afd_best_of_k == Approx(0.01).epsilon(1e-4));
  CHECK(report.sampling.apd == Approx(0.16).epsilon(1e-4));
  // Shifted whole, each sample moves from its first frame as the recording does.
  CHECK(report.sampling.movement_ratio == Approx(1.0).epsilon(1e-4));
  CHECK(report.sampling.speed_ratio == Approx(1.0).epsilon(1e-3));
  // Beside a sample that stands still, the samples move half as much.
  std::vector<Motion> standing;
  for (const Interaction& interaction : data) standing.push_back(interaction.b.held_first_frame());
  const EvaluationReport half =
      score_reactions(items, typical, items, {3, 4}, classifier, {}, {near, standing});
  CHECK(half.sampling.movement_ratio == Approx(0.5).epsilon(1e-4));
  CHECK(half.sampling.speed_ratio == Approx(0.5).epsilon(1e-3));
  // Per class too: each sample against the recording, averaged over the samples. The
  // shifted samples' AFD (0.01, 0.09) and movement are the recording's; a sample standing
  // still has onset 0, so its error is the recording's onset.
  for (const auto& [name, s] : report.per_class) {
    INFO(name);
    CHECK(s.samples_afd == Approx(0.05).epsilon(1e-4));
    CHECK(s.samples_reaction.movement_cm == Approx(s.recorded_reaction.movement_cm).epsilon(1e-4));
    CHECK(s.samples_onset_error_frames == Approx(0.0).margin(1e-9));
  }
  for (const auto& [name, s] : half.per_class) {
    INFO(name);
    CHECK(s.samples_reaction.movement_cm ==
          Approx(0.5 * s.recorded_reaction.movement_cm).epsilon(1e-4));
    CHECK(s.recorded_reaction.onset_frame > 0);
    CHECK(s.samples_onset_error_frames == Approx(0.5 * s.recorded_reaction.onset_frame));
  }
  CHECK(half.mean.samples_afd > 0);
  CHECK_THAT(half.reaction_table(),
             Catch::Contains("2 samples per A") && Catch::Contains("AFD per sample"));
  const nlohmann::json per_class = nlohmann::json::parse(half.to_json());
  CHECK(per_class["kicking"]["reaction"]["samples"]["movement_ratio"].get<double>() ==
        Approx(0.5).epsilon(1e-4));
  CHECK(report.distribution.samples_per_input == 2);
  CHECK(report.distribution.multimodality > 0);  // two different samples per A
  CHECK_THAT(report.to_json(), Catch::Contains("\"afd_best_of_k\"") && Catch::Contains("\"apd\"") &&
                                   Catch::Contains("\"afd_per_sample\"") &&
                                   Catch::Contains("\"movement_ratio\""));
  // Without samples there is no sampling section.
  const EvaluationReport single = score_reactions(items, typical, items, {3, 4}, classifier);
  CHECK(single.sampling.samples == 0);
  CHECK_THAT(single.to_json(), !Catch::Contains("\"sampling\"") && !Catch::Contains("\"samples\""));
  CHECK(single.mean.samples_afd == -1);
  CHECK_THAT(single.reaction_table(), !Catch::Contains("AFD per sample"));
}
