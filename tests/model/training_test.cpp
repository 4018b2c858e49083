#include "model/train/generator.h"  // LibTorch before Catch: its CHECK would replace Catch's
#include "model/train/trainer.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/metrics.h"
#include "core/normalisation.h"
#include "datasets/synthetic.h"
#include "model/train/evaluation.h"
#include "model/train/nearest_neighbour.h"
#include "model/train/reaction_model.h"
#include "tests/model/synthetic_data.h"
#include "tests/temp_dir.h"

using namespace reactgan;
using reactgan::testing::synthetic;

namespace {

TrainRequest tiny_request(const std::string& dir, int epochs) {
  TrainRequest request;
  request.config = preset_config("tiny");
  request.config.batch_size = 4;
  request.model_dir = dir;
  request.epochs = epochs;
  return request;
}
}  // namespace

TEST_CASE("a tiny model overfits one synthetic sequence", "[model][training]") {
  TempDir dir;
  const std::vector<Interaction> one = synthetic(1, {8}, {"s01s02"});
  TrainRequest request = tiny_request(dir.path().string(), 300);
  request.config.adversarial = request.config.multiclass = false;
  request.config.learning_rate = 0.003f;
  const TrainResult result = train_reaction_gan(request, one, {});
  const double first = result.history.front().l1, last = result.history.back().l1;
  INFO("L1 first " << first << " last " << last);
  CHECK(last < first / 10.0);
  // No validation sequences: the model is chosen by the training L1, and the report says so
  // rather than calling that number a validation AFD.
  CHECK_FALSE(result.has_validation);
  CHECK_FALSE(result.history.back().has_validation);
  double best_l1 = 1e30;
  for (const EpochReport& report : result.history) best_l1 = std::min(best_l1, report.l1);
  CHECK(result.best_validation_afd == Approx(best_l1));
}

TEST_CASE("the model folder round-trips: the loaded generator reproduces training's validation AFD",
          "[model][training]") {
  TempDir dir;
  const auto train = synthetic(1, {3, 5}, {"s01s02", "s02s03"});
  const auto validation = synthetic(1, {3, 5}, {"s03s04"});
  const TrainResult result =
      train_reaction_gan(tiny_request(dir.path().string(), 3), train, validation);
  REQUIRE(result.epochs_done == 3);
  CHECK(std::filesystem::exists(dir.path() / "checkpoint.pt"));
  CHECK(std::filesystem::exists(dir.path() / "config.json"));
  const ReactionModel model = ReactionModel::load(dir.path().string());
  CHECK(model.config().class_ids == std::vector<int>{3, 5});
  CHECK(model.config().reference_bones.size() == 14);
  std::vector<const Motion*> a;
  for (const Interaction& interaction : validation) a.push_back(&interaction.a);
  const std::vector<Motion> b = model.react_normalised(a);
  double afd = 0;
  for (size_t i = 0; i < b.size(); ++i) afd += average_frame_distance(b[i], validation[i].b);
  CHECK(afd / b.size() == Approx(result.best_validation_afd).epsilon(1e-4));
  // Reacting in world space undoes the normalisation of A.
  SynthOptions options;
  const Interaction world = synthesise_interaction(options, "s03s04", 3, 0);
  const Reaction reaction = model.react(world.a);
  CHECK(reaction.b.frames == world.a.frames);
  CHECK(reaction.attention.size() == size_t(world.a.frames) * world.a.frames);
  const NormalisingTransform transform = normalising_transform(world.a);
  CHECK((transform.apply(reaction.b.at(0, 0)) - reaction.b_normalised.at(0, 0)).norm() < 1e-5f);
}

TEST_CASE(
    "resume gives the same next epochs as an uninterrupted run, and the same seed the same run",
    "[model][training]") {
  const auto train = synthetic(1, {4, 6}, {"s01s02", "s02s03"});
  TempDir whole, parts, again;
  const TrainResult uninterrupted =
      train_reaction_gan(tiny_request(whole.path().string(), 4), train, {});
  TrainRequest first = tiny_request(parts.path().string(), 2);
  first.checkpoint_every = 1;
  train_reaction_gan(first, train, {});
  TrainRequest rest = tiny_request(parts.path().string(), 4);
  rest.resume = true;
  const TrainResult resumed = train_reaction_gan(rest, train, {});
  REQUIRE(resumed.history.size() == 2);
  REQUIRE(resumed.history[0].epoch == 3);
  for (int i = 0; i < 2; ++i) {
    CHECK(resumed.history[i].generator_loss ==
          Approx(uninterrupted.history[2 + i].generator_loss).epsilon(1e-6));
    CHECK(resumed.history[i].discriminator_loss ==
          Approx(uninterrupted.history[2 + i].discriminator_loss).epsilon(1e-6));
    CHECK(resumed.history[i].l1 == Approx(uninterrupted.history[2 + i].l1).epsilon(1e-6));
  }
  const TrainResult repeat = train_reaction_gan(tiny_request(again.path().string(), 4), train, {});
  for (int i = 0; i < 4; ++i)
    CHECK(repeat.history[i].generator_loss == uninterrupted.history[i].generator_loss);
}

TEST_CASE("Ctrl-C stops training with a checkpoint that resumes", "[model][training]") {
  const auto train = synthetic(1, {4}, {"s01s02"});
  TempDir dir;
  std::atomic<bool> stop{false};
  TrainRequest request = tiny_request(dir.path().string(), 50);
  request.checkpoint_every = 100;
  request.stop = &stop;
  request.on_epoch = [&](const EpochReport& report) {
    if (report.epoch == 1) stop = true;  // as if Ctrl-C arrived during epoch 2
  };
  const TrainResult result = train_reaction_gan(request, train, {});
  CHECK(result.interrupted);
  CHECK(result.epochs_done == 2);
  TrainRequest rest = tiny_request(dir.path().string(), 3);
  rest.resume = true;
  CHECK(train_reaction_gan(rest, train, {}).history.front().epoch == 3);
}

namespace {
// One of the generators a checkpoint holds ("generator": the trained weights, "average":
// the saved ones), as flat weights.
std::vector<torch::Tensor> checkpoint_weights(const std::string& dir, const std::string& which) {
  torch::serialize::InputArchive archive, module;
  archive.load_from(dir + "/checkpoint.pt");
  archive.read(which, module);
  ReactionGenerator generator(ReactionModel::load(dir).config());
  generator->load(module);
  return generator->parameters();
}
}  // namespace

TEST_CASE("averaging from an epoch saves the plain mean of the weights since then across a resume",
          "[model][training]") {
  const auto train = synthetic(1, {4}, {"s01s02"});  // one clip: one step per epoch
  auto run = [&](const TempDir& dir, int epochs, int average_from, bool resume) {
    TrainRequest request = tiny_request(dir.path().string(), epochs);
    request.config.ema_decay = 0.9f;  // the moving average until the mean starts
    request.config.average_from_epoch = average_from;
    request.resume = resume;
    train_reaction_gan(request, train, {});
  };
  TempDir two, three, averaged, resumed;
  run(two, 2, 0, false);
  run(three, 3, 0, false);
  run(averaged, 3, 2, false);
  run(resumed, 2, 2, false);
  run(resumed, 3, 2, true);
  const std::vector<torch::Tensor> w2 = checkpoint_weights(two.path().string(), "generator"),
                                   w3 = checkpoint_weights(three.path().string(), "generator");
  for (const TempDir* dir : {&averaged, &resumed}) {
    const std::vector<torch::Tensor> mean = checkpoint_weights(dir->path().string(), "average"),
                                     trained =
                                         checkpoint_weights(dir->path().string(), "generator");
    double off_mean = 0, off_trained = 0, moved = 0;
    for (size_t i = 0; i < w3.size(); ++i) {
      off_mean = std::max(off_mean, (mean[i] - (w2[i] + w3[i]) / 2).abs().max().item<double>());
      off_trained = std::max(off_trained, (trained[i] - w3[i]).abs().max().item<double>());
      moved = std::max(moved, (w3[i] - w2[i]).abs().max().item<double>());
    }
    CHECK(moved > 1e-4);        // the two steps' weights differ
    CHECK(off_mean < 1e-6);     // the mean of epochs 2 and 3's steps, no EMA left in it
    CHECK(off_trained < 1e-6);  // and training itself is as without the mean
  }
}

TEST_CASE("a perfect prediction scores AFD 0 - the baseline on its own training data too",
          "[model][eval]") {
  const auto data = synthetic(1, {3, 4}, {"s01s02", "s02s03", "s03s04"});
  std::vector<const Interaction*> items;
  std::vector<Motion> perfect;
  for (const Interaction& interaction : data)
    items.push_back(&interaction), perfect.push_back(interaction.b);
  ClassifierOptions classifier;
  classifier.units = 8;
  classifier.layers = 1;
  classifier.epochs = 2;
  const EvaluationReport report = score_reactions(items, perfect, items, {3, 4}, classifier);
  CHECK(report.mean.afd == 0.0);
  CHECK(report.mean.mpjpe_cm == 0.0);
  CHECK(report.mean.afd_nn == Approx(0.0).margin(1e-12));  // each frame finds itself
  CHECK(report.per_class.size() == 2);
  CHECK(report.mean.accuracy == report.mean.accuracy_prototype);  // same inputs, same answers
  const NearestNeighbourBaseline baseline(items);
  CHECK(average_frame_distance(baseline.react(data[1].a), data[1].b) == 0.0);
  CHECK_THAT(report.to_json(), Catch::Contains("\"kicking\"") &&
                                   Catch::Contains("\"accuracy_prototype\"") &&
                                   Catch::Contains("\"mean\"") && Catch::Contains("\"afd_nn\""));
  // On the classifier's features the recorded and the generated B are one distribution.
  CHECK(report.distribution.fid == Approx(0.0).margin(1e-6));
  CHECK(report.distribution.diversity > 0);
  CHECK(report.distribution.diversity == Approx(report.distribution.diversity_real));
  CHECK(report.distribution.multimodality == 0.0);  // one sample per A
  CHECK_THAT(report.to_json(), Catch::Contains("\"fid\"") && Catch::Contains("\"diversity\"") &&
                                   Catch::Contains("\"multimodality\""));
  // A B half a metre to the side is another distribution: FID above 0.
  std::vector<Motion> aside = perfect;
  for (Motion& b : aside)
    for (int f = 0; f < b.frames; ++f)
      for (int j = 0; j < b.joints; ++j) b.at(f, j).x() += 0.5f;
  const EvaluationReport moved = score_reactions(items, aside, items, {3, 4}, classifier);
  CHECK(moved.distribution.fid > 1e-4);
}

TEST_CASE(
    "eval measures the reaction: a perfect one moves as much as the recording, a still "
    "one not at all - attention along time aligns",
    "[model][eval]") {
  const auto data = synthetic(1, {3, 4}, {"s01s02", "s02s03", "s03s04"});
  std::vector<const Interaction*> items;
  std::vector<Motion> perfect, still;
  std::vector<std::vector<float>> diagonal;
  for (const Interaction& interaction : data) {
    items.push_back(&interaction), perfect.push_back(interaction.b);
    Motion frozen = interaction.b;
    for (int f = 0; f < frozen.frames; ++f)
      for (int j = 0; j < frozen.joints; ++j) frozen.at(f, j) = interaction.b.at(0, j);
    still.push_back(frozen);
    const int frames = interaction.b.frames;
    diagonal.emplace_back(static_cast<size_t>(frames) * frames, 0.0f);
    for (int t = 0; t < frames; ++t) diagonal.back()[static_cast<size_t>(t) * frames + t] = 1.0f;
  }
  ClassifierOptions classifier;
  classifier.units = 8, classifier.layers = 1, classifier.epochs = 1;
  const EvaluationReport exact =
      score_reactions(items, perfect, items, {3, 4}, classifier, {}, {}, diagonal);
  CHECK(exact.mean.recorded_reaction.movement_cm > 5.0);  // a synthetic B reacts visibly
  CHECK(exact.mean.generated_reaction.movement_cm == exact.mean.recorded_reaction.movement_cm);
  CHECK(exact.mean.generated_reaction.peak_speed == exact.mean.recorded_reaction.peak_speed);
  CHECK(exact.mean.onset_error_frames == 0.0);
  CHECK(exact.mean.attention_alignment == Approx(1.0));
  const EvaluationReport frozen = score_reactions(items, still, items, {3, 4}, classifier);
  CHECK(frozen.mean.generated_reaction.movement_cm == 0.0);
  CHECK(frozen.mean.generated_reaction.peak_speed == Approx(0.0).margin(1e-5));
  CHECK(frozen.mean.attention_alignment == -1.0);  // no attention given
  const nlohmann::json j = nlohmann::json::parse(exact.to_json());
  CHECK(j["mean"]["reaction"]["movement_ratio"].get<double>() == Approx(1.0));
  CHECK(j["kicking"]["reaction"]["attention_alignment"].get<double>() == Approx(1.0));
  CHECK(
      nlohmann::json::parse(frozen.to_json())["mean"]["reaction"]["attention_alignment"].is_null());
  CHECK_THAT(exact.reaction_table(), Catch::Contains("movement cm") && Catch::Contains("1.00"));
  // For an A standing still: a B that stands still then scores 0, one that moves as it does
  // with A (a network on the clock) the whole of its movement; not measured, null.
  const EvaluationReport waits =
      score_reactions(items, perfect, items, {3, 4}, classifier, {}, {}, {}, still);
  CHECK(waits.mean.still_a_movement_cm == 0.0);
  const EvaluationReport on_the_clock =
      score_reactions(items, perfect, items, {3, 4}, classifier, {}, {}, {}, perfect);
  CHECK(on_the_clock.mean.still_a_movement_cm ==
        Approx(on_the_clock.mean.generated_reaction.movement_cm));
  const nlohmann::json clock = nlohmann::json::parse(on_the_clock.to_json());
  CHECK(clock["kicking"]["reaction"]["still_a_movement_ratio"].get<double>() == Approx(1.0));
  CHECK(clock["mean"]["reaction"]["still_a_movement_cm"].get<double>() > 5.0);
  CHECK(j["mean"]["reaction"]["still_a_movement_ratio"].is_null());
  CHECK_THAT(on_the_clock.reaction_table(),
             Catch::Contains("for a still A") && Catch::Contains("(1.00)"));
  CHECK_THROWS(score_reactions(items, perfect, items, {3, 4}, classifier, {}, {}, {}, {still[0]}));
}

TEST_CASE("the prototype classifier is trained once per data and options, then read back",
          "[model][eval]") {
  TempDir dir;
  const auto data = synthetic(1, {3, 4}, {"s01s02", "s02s03"});
  std::vector<const Interaction*> items;
  std::vector<const Motion*> a, b;
  for (const Interaction& interaction : data)
    items.push_back(&interaction), a.push_back(&interaction.a), b.push_back(&interaction.b);
  ClassifierOptions options;
  options.units = 8, options.layers = 1, options.epochs = 2;
  options.cache_dir = dir.file("classifiers");
  bool cached = true;
  const InteractionClassifier first =
      InteractionClassifier::train_or_load(items, {3, 4}, options, &cached);
  CHECK_FALSE(cached);
  const InteractionClassifier second =
      InteractionClassifier::train_or_load(items, {3, 4}, options, &cached);
  CHECK(cached);
  CHECK(first.features(a, b) == second.features(a, b));
  // Other options or other data are another classifier.
  ClassifierOptions longer = options;
  longer.epochs = 3;
  CHECK(classifier_cache_key(items, {3, 4}, longer) !=
        classifier_cache_key(items, {3, 4}, options));
  CHECK(classifier_cache_key({items[0]}, {3, 4}, options) !=
        classifier_cache_key(items, {3, 4}, options));
  // A cut-short cache file is trained again and replaced.
  for (const auto& entry : std::filesystem::directory_iterator(options.cache_dir))
    std::filesystem::resize_file(entry.path(), 10);
  const InteractionClassifier third =
      InteractionClassifier::train_or_load(items, {3, 4}, options, &cached);
  CHECK_FALSE(cached);
  // The same seed trains the same classifier (to float rounding: thread sums may reorder).
  const auto again = third.features(a, b), before = first.features(a, b);
  double worst = 0;
  for (size_t i = 0; i < before.size(); ++i)
    for (size_t k = 0; k < before[i].size(); ++k)
      worst = std::max(worst, double(std::abs(again[i][k] - before[i][k])));
  CHECK(worst < 1e-3);
  InteractionClassifier::train_or_load(items, {3, 4}, options, &cached);
  CHECK(cached);
}

TEST_CASE("the prototype classifier learns to tell synthetic classes apart", "[model][eval]") {
  const auto train = synthetic(2, {3, 5}, {"s01s02", "s02s03", "s03s04", "s04s06"});
  const auto test = synthetic(1, {3, 5}, {"s05s02", "s06s04"});
  std::vector<const Interaction*> items;
  for (const Interaction& interaction : train) items.push_back(&interaction);
  ClassifierOptions options;
  options.units = 16;
  options.layers = 1;
  options.epochs = 25;
  options.learning_rate = 0.01f;
  const InteractionClassifier classifier = InteractionClassifier::train(items, {3, 5}, options);
  std::vector<const Motion*> a, b;
  for (const Interaction& interaction : test)
    a.push_back(&interaction.a), b.push_back(&interaction.b);
  const std::vector<int> predicted = classifier.predict(a, b);
  int correct = 0;
  for (size_t i = 0; i < test.size(); ++i) correct += predicted[i] == test[i].label;
  CHECK(correct >= 3);  // of 4
}

TEST_CASE("sliding windows of 40 frames every 5", "[model][training]") {
  Interaction long_one;
  long_one.a = Motion(52, 15, 15.0f);
  long_one.b = Motion(52, 15, 15.0f);
  Interaction short_one = long_one;
  short_one.a = Motion(20, 15, 15.0f);
  short_one.b = Motion(20, 15, 15.0f);
  const auto windows = sliding_windows({long_one, short_one}, 40, 5);
  REQUIRE(windows.size() == 4);  // starts 0, 5, 10 and the short one whole
  CHECK(windows[2].a.frames == 40);
  CHECK(windows[3].a.frames == 20);
}

TEST_CASE("augmentation: mirrored, time-warped and scaled copies of both people",
          "[model][training]") {
  const std::vector<Interaction> data = synthetic(2, {8}, {"s01s02"});
  ModelConfig config = preset_config("tiny");
  config.mirror = true;
  config.time_warps = {0.8f, 1.0f, 1.25f};  // 1: no copy
  config.body_scales = {1.1f};
  const std::vector<Interaction> out = with_augmented(data, config);
  // 2 clips, mirrored: 4; warped twice: 4 + 8 = 12; all scaled once: 24.
  REQUIRE(out.size() == 24);
  const Interaction& original = out[0];
  const Interaction& faster = out[4 + 4];  // the first clip, 1.25x faster
  const Interaction& slower = out[4];      // the first clip, 0.8x (slower)
  CHECK(faster.a.fps == original.a.fps);
  CHECK(faster.a.frames == Approx(original.a.frames / 1.25).margin(1));
  CHECK(slower.b.frames == Approx(original.b.frames / 0.8).margin(1));
  CHECK(faster.a.frames == faster.b.frames);
  // Frame 4 of the 1.25x copy is the original's frame 5, for both people.
  CHECK((faster.a.at(4, 0) - original.a.at(5, 0)).norm() < 1e-5f);
  CHECK((faster.b.at(4, 3) - original.b.at(5, 3)).norm() < 1e-5f);
  // The scaled copy of the first clip: every coordinate 1.1x, the frames unchanged.
  const Interaction& bigger = out[12];
  REQUIRE(bigger.a.frames == original.a.frames);
  CHECK((bigger.b.at(3, 7) - 1.1f * original.b.at(3, 7)).norm() < 1e-5f);
  CHECK(bigger.label == original.label);
}

TEST_CASE("augmentation: --both-ways adds each handshake seen from B, renormalised on B",
          "[model][training]") {
  const std::vector<Interaction> data = synthetic(1, {5, 8}, {"s01s02"});  // a shake, a punch
  REQUIRE(data.size() == 2);
  ModelConfig config = preset_config("tiny");
  config.both_ways = true;
  const std::vector<Interaction> out = with_augmented(data, config);
  REQUIRE(out.size() == 3);  // the punch has an actor: no copy
  const Interaction& shake = data[0].label == 5 ? data[0] : data[1];
  const Interaction& turned = out[2];
  CHECK(turned.label == 5);
  CHECK(turned.subject_a == shake.subject_b);
  // The new A stands at the origin facing +Z, as every normalised clip's A does...
  CHECK(pelvis(turned.a, 0).norm() < 1e-4f);
  CHECK(facing_direction(turned.a, 0).z() == Approx(1.0f).margin(1e-4));
  // ...and the two people are the same two, moved rigidly: every A-B distance is kept.
  for (int f : {0, shake.a.frames / 2, shake.a.frames - 1})
    for (int j : {0, 5, 8, 11})
      CHECK((turned.a.at(f, j) - turned.b.at(f, 8)).norm() ==
            Approx((shake.b.at(f, j) - shake.a.at(f, 8)).norm()).margin(1e-4));
}

TEST_CASE("augmentation: both people stand still for the idle pad before the clip and after",
          "[model][training]") {
  const std::vector<Interaction> data = synthetic(2, {8}, {"s01s02"});
  ModelConfig config = preset_config("tiny");
  config.idle_pads = {0.0f, 1.0f};  // 0: no copy
  const std::vector<Interaction> out = with_augmented(data, config);
  REQUIRE(out.size() == 4);
  const Interaction& original = out[1];
  const Interaction& padded = out[3];  // the second clip with a second of standing still
  const int pad = static_cast<int>(std::lround(original.a.fps));
  for (const auto& [before, after] :
       {std::pair{&original.a, &padded.a}, {&original.b, &padded.b}}) {
    REQUIRE(after->frames == before->frames + 2 * pad);
    CHECK(after->fps == before->fps);
    float lead = 0, clip = 0, tail = 0;
    for (int f = 0; f < after->frames; ++f)
      for (int j = 0; j < after->joints; ++j) {
        const int source = std::clamp(f - pad, 0, before->frames - 1);
        float& part = f < pad ? lead : f < pad + before->frames ? clip : tail;
        part = std::max(part, (after->at(f, j) - before->at(source, j)).norm());
      }
    CHECK(lead == 0.0f);  // held at the first frame
    CHECK(clip == 0.0f);  // then the clip as it was
    CHECK(tail == 0.0f);  // then held at the last
  }
  CHECK(padded.label == original.label);
}

TEST_CASE("augmentation: a share of the clips as still pairs where neither person moves",
          "[model][training]") {
  const std::vector<Interaction> data = synthetic(8, {8}, {"s01s02"});
  ModelConfig config = preset_config("tiny");
  config.still_pairs = 0.25f;
  const std::vector<Interaction> out = with_augmented(data, config);
  REQUIRE(out.size() == 10);  // a quarter of 8 clips: 2 still pairs, after the originals
  for (size_t copy = 8; copy < out.size(); ++copy) {
    const Interaction& still = out[copy];
    // Spread out, not the first two: clips 3 and 7 (the running share passes 1 and 2).
    const Interaction& original = out[copy == 8 ? 3 : 7];
    CHECK(still.label == original.label);
    for (const auto& [before, after] :
         {std::pair{&original.a, &still.a}, {&original.b, &still.b}}) {
      REQUIRE(after->frames == before->frames);
      float from_first = 0;  // the copy's furthest joint from the original's first frame
      for (int f = 0; f < after->frames; ++f)
        for (int j = 0; j < after->joints; ++j)
          from_first = std::max(from_first, (after->at(f, j) - before->at(0, j)).norm());
      CHECK(from_first == 0.0f);
    }
    float original_moves = 0;  // so that the check above could fail
    for (int j = 0; j < original.b.joints; ++j)
      original_moves = std::max(
          original_moves, (original.b.at(original.b.frames - 1, j) - original.b.at(0, j)).norm());
    CHECK(original_moves > 0.01f);
  }
  config.still_pairs = 0;
  CHECK(with_augmented(data, config).size() == 8);
}

TEST_CASE("augmentation: B turned about its own first pelvis, A as it was", "[model][training]") {
  const std::vector<Interaction> data = synthetic(2, {8}, {"s01s02"});
  ModelConfig config = preset_config("tiny");
  config.b_turns = {-20.0f, 0.0f, 20.0f};  // 0: no copy
  const std::vector<Interaction> out = with_augmented(data, config);
  REQUIRE(out.size() == 6);
  const Interaction& original = out[0];
  const Interaction& turned = out[4];  // the first clip, B turned by +20 degrees
  CHECK(turned.a.positions == original.a.positions);
  const Eigen::Vector3f centre = pelvis(original.b, 0);
  CHECK((pelvis(turned.b, 0) - centre).norm() < 1e-5f);
  for (int f : {0, original.b.frames - 1})
    for (int j : {0, 5, 14}) {
      const Eigen::Vector3f before = original.b.at(f, j) - centre,
                            after = turned.b.at(f, j) - centre;
      CHECK(after.y() == Approx(before.y()).margin(1e-5));  // about the vertical
      CHECK(after.norm() == Approx(before.norm()).margin(1e-5));
      const float degrees =
          (std::atan2(after.x(), after.z()) - std::atan2(before.x(), before.z())) * 180.0f /
          float(M_PI);
      if (Eigen::Vector2f(before.x(), before.z()).norm() > 0.05f)
        CHECK(std::remainder(degrees, 360.0f) == Approx(20.0f).margin(0.01));
    }
  // B keeps its body: every bone as long as before.
  CHECK((turned.b.at(3, 5) - turned.b.at(3, 4)).norm() ==
        Approx((original.b.at(3, 5) - original.b.at(3, 4)).norm()).margin(1e-5));
}
