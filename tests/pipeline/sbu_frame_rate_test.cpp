// The same real SBU clips at 15, 30, 60 and 120 fps react alike: a user's A comes at its own
// frame rate (mocap at 120 fps, a keyed animation at 24), is resampled to the model's and B
// comes back at A's rate. Each rate's class-mean AFD against the recording (resampled the
// same way) stays within 5% of the 15 fps one, with the fold-1 and the shipped default and
// lively models.
#include <catch2/catch.hpp>
#include <map>
#include <set>

#include "core/metrics.h"
#include "datasets/folds.h"
#include "datasets/sbu_reader.h"
#include "model/runtime/reaction_pipeline.h"
#include "model/runtime/runtime_generator.h"
#include "tests/sbu_location.h"

using namespace reactgan;

namespace {

// Linear interpolation to `factor` times the frame rate: frame k of the result is original
// frame k / factor.
Motion upsampled(const Motion& m, int factor) {
  Motion out((m.frames - 1) * factor + 1, m.joints, m.fps * factor);
  for (int f = 0; f < out.frames; ++f) {
    const int below = f / factor, above = std::min(below + 1, m.frames - 1);
    const float t = static_cast<float>(f % factor) / factor;
    for (int j = 0; j < m.joints; ++j)
      out.at(f, j) = (1.0f - t) * m.at(below, j) + t * m.at(above, j);
  }
  return out;
}

// The class mean of each clip's AFD between the reaction and the recorded B, at `factor`
// times SBU's 15 fps.
double class_mean_afd(const runtime::RuntimeGenerator& model, const std::vector<Interaction>& clips,
                      int factor) {
  std::map<int, std::pair<double, int>> by_class;
  for (const Interaction& clip : clips) {
    const Motion a = upsampled(clip.a, factor), b = upsampled(clip.b, factor);
    const Motion start = b.slice(0, 1);
    const runtime::WorldReaction reaction = runtime::react_in_world(model, a, &start);
    REQUIRE(reaction.b.frames == b.frames);
    REQUIRE(reaction.b.fps == b.fps);
    by_class[clip.label].first += average_frame_distance(reaction.b, b);
    ++by_class[clip.label].second;
  }
  double sum = 0;
  for (const auto& [label, total] : by_class) sum += total.first / total.second;
  return sum / static_cast<double>(by_class.size());
}

}  // namespace

TEST_CASE("real SBU clips at 30, 60 and 120 fps react as at 15 fps (AFD within 5%)", "[sbu][fps]") {
  const DatasetScan scan = scan_sbu_dataset(sbu_test_dir(), 15.0f);
  const Split split = split_by_official_fold(scan.interactions, 1);
  std::vector<Interaction> held_out;
  for (int i : split.test)
    if (std::set<int>{3, 4, 5, 7, 8}.count(scan.interactions[i].label))  // the model's classes
      held_out.push_back(scan.interactions[i]);
  REQUIRE(held_out.size() >= 30);
  // The fold-1 model, and the shipped default and lively models with the motion gate (which trained
  // on these clips too: what matters here is that every rate gives the same B).
  for (const char* name : {"sbu-fold1", "sbu", "sbu-lively"}) {
    const runtime::RuntimeGenerator model = runtime::RuntimeGenerator::load(
        std::string(REACTGAN_SOURCE_DIR) + "/models/" + name + "/generator.safetensors");
    const double at_15 = class_mean_afd(model, held_out, 1);
    for (int factor : {2, 4, 8}) {
      const double afd = class_mean_afd(model, held_out, factor);
      INFO("models/" << name << ", " << 15 * factor << " fps: AFD " << afd << " against " << at_15
                     << " at 15 fps");
      CHECK(std::abs(afd - at_15) <= 0.05 * at_15);
    }
  }
}
