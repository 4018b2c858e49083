// The two shipped reactions on real SBU clips, as a user gets them: models/sbu (the closest
// to the recorded person) and models/sbu-lively (the peak speed term: B moves further and
// faster, nearer a person). Both trained on every clip, each strike read with its actor as A
// (so here too), so these are not held-out scores (crossval gives those,
// docs/evaluation.md); they hold what each model is shipped for. On these clips (measured
// 2026-12-22) the lively B moves 0.66-0.78 as far as the person struck (mean 0.71) at
// 0.43-0.59 of their peak speed (0.52), the default's 0.54-0.67 (0.61) and 0.30-0.47 (0.38)
// (trained with --mirror since that day's second session: 0.51-0.67, 0.57);
// the lively streaming B 0.67-0.80 (0.74) at 0.59-0.75 (0.64), the streaming one 0.55-0.66
// at 0.35-0.47 (trained with --mirror since 2026-12-24's second session: 0.50-0.66, 0.31-0.47).
#include <catch2/catch.hpp>
#include <map>
#include <set>
#include <string>

#include "core/metrics.h"
#include "core/reaction_metrics.h"
#include "datasets/actor_roles.h"
#include "datasets/sbu_reader.h"
#include "model/runtime/reaction_pipeline.h"
#include "model/runtime/runtime_generator.h"
#include "tests/sbu_location.h"

using namespace reactgan;

namespace {

// Per class, summed over its clips: how far and how fast the generated and the recorded B
// move, and the AFD of the reaction and of B standing still.
struct ClassSums {
  int clips = 0;
  double movement = 0, movement_recorded = 0, speed = 0, speed_recorded = 0;
  double afd = 0, afd_still = 0;
};

std::map<int, ClassSums> react_to_every_clip(const std::string& model_name,
                                             const std::vector<Interaction>& clips) {
  const runtime::RuntimeGenerator model = runtime::RuntimeGenerator::load(
      std::string(REACTGAN_SOURCE_DIR) + "/models/" + model_name + "/generator.safetensors");
  std::map<int, ClassSums> by_class;
  for (const Interaction& clip : clips) {
    const Motion start = clip.b.slice(0, 1);
    const Motion b = runtime::react_in_world(model, clip.a, &start).b;
    const ReactionMeasures generated = measure_reaction(b), recorded = measure_reaction(clip.b);
    ClassSums& sums = by_class[clip.label];
    ++sums.clips;
    sums.movement += generated.movement_cm;
    sums.movement_recorded += recorded.movement_cm;
    sums.speed += generated.peak_speed;
    sums.speed_recorded += recorded.peak_speed;
    sums.afd += average_frame_distance(b, clip.b);
    sums.afd_still += average_frame_distance(clip.b.held_first_frame(), clip.b);
  }
  return by_class;
}

// The lively model against its default on every clip of their classes: per class it moves
// further and faster, within a person's amount, and both stay closer to the recording than
// B standing still.
void check_livelier(const std::string& close_name, const std::string& lively_name,
                    double mean_movement_at_least, double mean_speed_at_least) {
  const DatasetScan scan = scan_sbu_dataset(sbu_test_dir(), 15.0f);
  std::vector<Interaction> clips;
  for (Interaction clip : scan.interactions)
    if (std::set<int>{3, 4, 5, 7, 8}.count(clip.label)) {  // their classes
      put_actor_first(clip);  // as they were trained: B is the one struck
      clips.push_back(std::move(clip));
    }
  REQUIRE(clips.size() >= 150);
  const std::map<int, ClassSums> closest = react_to_every_clip(close_name, clips);
  const std::map<int, ClassSums> lively = react_to_every_clip(lively_name, clips);
  double lively_movement = 0, lively_speed = 0;
  for (const auto& [label, sums] : lively) {
    const ClassSums& other = closest.at(label);
    const double movement = sums.movement / sums.movement_recorded;
    const double speed = sums.speed / sums.speed_recorded;
    const double default_movement = other.movement / other.movement_recorded;
    const double default_speed = other.speed / other.speed_recorded;
    INFO("class " << label << ": " << lively_name << " movement " << movement << ", speed " << speed
                  << ", AFD " << sums.afd / sums.clips << "; " << close_name << " movement "
                  << default_movement << ", speed " << default_speed << ", AFD "
                  << other.afd / other.clips << "; still " << sums.afd_still / sums.clips);
    CHECK(movement >= 0.6);
    CHECK(movement <= 1.2);
    CHECK(speed >= 0.4);
    CHECK(movement > default_movement + 0.05);
    CHECK(speed > default_speed + 0.05);
    CHECK(sums.afd < sums.afd_still);
    CHECK(other.afd < other.afd_still);
    lively_movement += movement / static_cast<double>(lively.size());
    lively_speed += speed / static_cast<double>(lively.size());
  }
  INFO(lively_name << ": movement " << lively_movement << ", speed " << lively_speed);
  CHECK(lively_movement >= mean_movement_at_least);
  CHECK(lively_speed >= mean_speed_at_least);
}

}  // namespace

TEST_CASE("the lively shipped model moves further and faster than the default, nearer a person",
          "[sbu][shipped]") {
  check_livelier("sbu", "sbu-lively", 0.68, 0.48);  // the default's means: 0.61 and 0.38
}

TEST_CASE("the lively streaming model likewise against the streaming one", "[sbu][shipped]") {
  check_livelier("sbu-streaming", "sbu-streaming-lively", 0.70, 0.58);  // its default: 0.57, 0.40
}
