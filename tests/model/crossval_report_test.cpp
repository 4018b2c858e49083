// crossval's report: units kept in order, mean and sample std over units by hand.
#include "model/train/crossval_report.h"

#include <catch2/catch.hpp>

using namespace reactgan;

namespace {
nlohmann::json eval_with(double afd, double still, double nn) {
  nlohmann::json scores = {{"sequences", 4},
                           {"afd", afd},
                           {"afd_nn", nn},
                           {"afd_still", still},
                           {"mpjpe_cm", 10 * afd},
                           {"accuracy", 0.5},
                           {"accuracy_prototype", 0.75}};
  return {{"kicking", scores}, {"mean", scores}};
}
}  // namespace

TEST_CASE("crossval's report: per unit as eval wrote it, mean and sample std over units",
          "[crossval]") {
  const std::vector<CrossvalUnit> units = {{1, eval_with(0.06, 0.09, 0.4)},
                                           {2, eval_with(0.08, 0.07, 0.5)},
                                           {3, eval_with(0.07, 0.08, 0.6)}};
  const nlohmann::json report = crossval_report("folds", units);
  REQUIRE(report.at("folds").size() == 3);
  CHECK(report["folds"][1]["fold"] == 2);
  CHECK(report["folds"][1]["mean"]["afd"].get<double>() == Approx(0.08));
  CHECK(report["folds"][2]["classes"]["kicking"]["afd_nn"].get<double>() == Approx(0.6));
  CHECK(report["mean"]["afd"].get<double>() == Approx(0.07));
  CHECK(report["std"]["afd"].get<double>() == Approx(0.01));  // sqrt(((-.01)^2+.01^2+0)/2)
  CHECK(report["mean"]["afd_nn"].get<double>() == Approx(0.5));
  CHECK(report["std"]["afd_nn"].get<double>() == Approx(0.1));
  CHECK(report["std"]["accuracy"].get<double>() == Approx(0.0));
  const std::string markdown = crossval_markdown(report);
  CHECK_THAT(markdown, Catch::Contains("| 2 | 4 | 0.0800 | 0.0700 | 0.5000 |") &&
                           Catch::Contains("0.0700 +- 0.0100") && Catch::Contains("| kicking |"));
  // One unit: no spread to speak of.
  CHECK(crossval_report("loso", {units[0]})["std"]["afd"].get<double>() == 0.0);
}
