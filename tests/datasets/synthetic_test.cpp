#include "datasets/synthetic.h"

#include <catch2/catch.hpp>
#include <set>

#include "core/normalisation.h"
#include "core/skeleton.h"
#include "datasets/folds.h"
#include "datasets/sbu_format.h"

using namespace reactgan;

namespace {
Interaction normalised(Interaction interaction) {
  normalise(interaction);
  return interaction;
}
float min_distance(const Motion& m1, int j1, const Motion& m2, int j2) {
  float best = 1e9f;
  for (int f = 0; f < m1.frames; ++f) best = std::min(best, (m1.at(f, j1) - m2.at(f, j2)).norm());
  return best;
}
// Several sequences per class, so the checks hold for the generator, not one draw.
std::vector<Interaction> class_sample(int label) {
  SynthOptions options;
  options.seed = 7;
  options.classes = {label};
  options.sequences_per_class = 1;
  options.sets = {"s01s02", "s03s04", "s05s02", "s06s04", "s02s03", "s07s01"};
  std::vector<Interaction> out;
  for (const Interaction& interaction : synthesise_dataset(options))
    out.push_back(normalised(interaction));
  return out;
}
}  // namespace

TEST_CASE("the same seed gives the same dataset, another seed another", "[datasets][synthetic]") {
  SynthOptions options;
  options.sequences_per_class = 1;
  options.sets = {"s01s02", "s04s06"};
  const auto first = synthesise_dataset(options);
  const auto again = synthesise_dataset(options);
  REQUIRE(first.size() == 12);
  for (size_t i = 0; i < first.size(); ++i) CHECK(first[i].a.positions == again[i].a.positions);
  options.seed = 2;
  const auto other = synthesise_dataset(options);
  CHECK(other[0].a.positions != first[0].a.positions);
  // Adding sequences does not change the existing ones.
  options.seed = 1;
  options.sequences_per_class = 2;
  const auto more = synthesise_dataset(options);
  CHECK(more[0].b.positions == first[0].b.positions);
}

TEST_CASE("synthetic sequences cover the paper's six classes in all 21 sets",
          "[datasets][synthetic]") {
  SynthOptions options;
  options.sequences_per_class = 1;
  const auto data = synthesise_dataset(options);
  REQUIRE(data.size() == 21 * 6);
  std::set<int> labels;
  std::set<std::string> sets;
  for (const Interaction& interaction : data) {
    labels.insert(interaction.label);
    sets.insert(interaction.set_name);
    CHECK(interaction.a.frames >= options.min_frames);
    CHECK(interaction.a.frames <= options.max_frames);
    CHECK(interaction.b.frames == interaction.a.frames);
    CHECK(official_fold_of_set(interaction.set_name) > 0);
  }
  CHECK(labels == std::set<int>{3, 4, 5, 6, 7, 8});
  CHECK(sets.size() == 21);
}

TEST_CASE("synthetic bodies are human-sized, with Kinect-like bone-length noise",
          "[datasets][synthetic]") {
  SynthOptions options;
  const Interaction interaction = synthesise_interaction(options, "s01s02", 5, 0);
  std::vector<float> forearm;
  for (int f = 0; f < interaction.a.frames; ++f) {
    const Motion& a = interaction.a;
    forearm.push_back((a.at(f, sbu::kLeftHand) - a.at(f, sbu::kLeftElbow)).norm());
    const float height = a.at(f, sbu::kHead).y() -
                         std::min(a.at(f, sbu::kLeftFoot).y(), a.at(f, sbu::kRightFoot).y());
    CHECK(height > 1.2f);
    CHECK(height < 2.0f);
  }
  const auto [low, high] = std::minmax_element(forearm.begin(), forearm.end());
  CHECK(*high - *low > 0.005f);  // lengths vary from frame to frame
  CHECK(*low > 0.15f);
  CHECK(*high < 0.4f);
  // A stands on the image's left: larger X in SBU's metres.
  CHECK(pelvis(interaction.a, 0).x() > pelvis(interaction.b, 0).x());
}

TEST_CASE("B faces A and stands in front of it after normalisation", "[datasets][synthetic]") {
  SynthOptions options;
  options.sequences_per_class = 1;
  for (const Interaction& world : synthesise_dataset(options)) {
    const Interaction interaction = normalised(world);
    const Eigen::Vector3f b = pelvis(interaction.b, 0);
    CHECK(b.z() > 0.5f);
    CHECK(std::abs(b.x()) < 0.5f);
    CHECK(facing_direction(interaction.b, 0).z() < -0.8f);
  }
}

TEST_CASE("B steps back from kicks, pushes and punches once they land", "[datasets][synthetic]") {
  for (int label : {3, 4, 8}) {
    INFO("class " << sbu_format::class_name(label));
    for (const Interaction& interaction : class_sample(label)) {
      const float start = pelvis(interaction.b, 0).z();
      const float end = pelvis(interaction.b, interaction.b.frames - 1).z();
      CHECK(end - start > 0.08f);  // away from A, who is at the origin facing +Z
    }
  }
}

TEST_CASE("hands meet in handshakes and exchanges, bodies in hugs", "[datasets][synthetic]") {
  // Kinect "hands" are wrists and jitter by centimetres: close, not coincident.
  for (int label : {5, 7}) {
    float sum = 0.0f;
    const auto sample = class_sample(label);
    for (const Interaction& i : sample) {
      INFO("class " << label << " set " << i.set_name);
      const float closest = min_distance(i.a, sbu::kRightHand, i.b, sbu::kRightHand);
      CHECK((i.a.at(0, sbu::kRightHand) - i.b.at(0, sbu::kRightHand)).norm() > 0.6f);
      CHECK(closest < 0.4f);
      sum += closest;
    }
    CHECK(sum / sample.size() < 0.22f);
  }
  for (const Interaction& i : class_sample(6)) {
    CHECK(min_distance(i.a, sbu::kTorso, i.b, sbu::kTorso) < 0.55f);
    // B hugs back: its hands end up behind A's torso plane or close to A.
    CHECK(min_distance(i.b, sbu::kLeftHand, i.a, sbu::kNeck) < 0.45f);
  }
}
