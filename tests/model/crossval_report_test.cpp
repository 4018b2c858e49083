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

TEST_CASE("crossval's report says what B does per class, over the units that have it",
          "[crossval]") {
  auto unit = [](double movement_ratio, nlohmann::json alignment, nlohmann::json approach) {
    nlohmann::json eval = eval_with(0.06, 0.09, 0.4);
    nlohmann::json& kick = eval["kicking"];
    kick["reaction"] = {{"movement_ratio", movement_ratio},
                        {"speed_ratio", 0.5},
                        {"onset_error_frames", 2.0},
                        {"attention_alignment", alignment},
                        {"still_a_movement_ratio", movement_ratio * 2}};
    kick["generated"] = {{"closest_approach_cm", approach}};
    kick["recorded"] = {{"closest_approach_cm", 20.0}};
    return eval;
  };
  const std::vector<CrossvalUnit> units = {{1, unit(0.5, 0.2, 40.0)},
                                           {2, unit(0.7, nullptr, nullptr)}};
  const nlohmann::json report = crossval_report("loso", units);
  const nlohmann::json& kick = report.at("classes").at("kicking");
  CHECK(kick["movement_ratio"].get<double>() == Approx(0.6));
  CHECK(kick["attention_alignment"].get<double>() == Approx(0.2));  // only unit 1 has one
  CHECK(kick["closest_approach_cm"].get<double>() == Approx(40.0));
  CHECK(kick["onset_error_frames"].get<double>() == Approx(2.0));
  CHECK(kick["still_a_movement_ratio"].get<double>() == Approx(1.2));
  const std::string markdown = crossval_markdown(report);
  CHECK_THAT(markdown, Catch::Contains("what B does") &&
                           Catch::Contains("| kicking | 0.0600 | 0.0900 | 0.60 | 0.50 | 2.0 | "
                                           "40.0 / 20.0 | 0.20 | 1.20 |"));
  // Reports written before these measures have none.
  CHECK(crossval_report("folds", {{1, eval_with(0.06, 0.09, 0.4)}})["classes"]["kicking"].count(
            "movement_ratio") == 0);
}

TEST_CASE("a sampler's crossval: its sampling scores are no class, and the report averages them",
          "[crossval]") {
  // eval.json of a model trained with --noise holds "sampling" beside the classes; the
  // report once read it as a class and threw at the end of a 20-minute crossval.
  auto unit = [](double per_sample, double best) {
    nlohmann::json eval = eval_with(0.06, 0.09, 0.4);
    eval["sampling"] = {
        {"samples", 5},          {"seed", 1},  {"afd_per_sample", {0.07}}, {"afd_mean", per_sample},
        {"afd_best_of_k", best}, {"apd", 0.01}};
    return eval;
  };
  const nlohmann::json report =
      crossval_report("loso", {{1, unit(0.07, 0.05)}, {2, unit(0.09, 0.07)}});
  CHECK_FALSE(report["folds"][0]["classes"].contains("sampling"));
  CHECK(report["sampling"]["afd_mean"].get<double>() == Approx(0.08));
  CHECK(report["sampling"]["afd_best_of_k"].get<double>() == Approx(0.06));
  const std::string markdown = crossval_markdown(report);
  CHECK_THAT(markdown, Catch::Contains("AFD per sample 0.0800") &&
                           Catch::Contains("the best of the 5 0.0600") &&
                           !Catch::Contains("| sampling |"));
  // Without a sampler in every unit there is no such line.
  CHECK_FALSE(crossval_report("loso", {{1, unit(0.07, 0.05)}, {2, eval_with(0.06, 0.09, 0.4)}})
                  .contains("sampling"));
  // The samples' movement and speed, averaged where every unit measured them; a unit from
  // before they were measured leaves them out and keeps the rest.
  nlohmann::json moving = unit(0.07, 0.05), moving_more = unit(0.09, 0.07);
  moving["sampling"]["movement_ratio"] = 0.8, moving["sampling"]["speed_ratio"] = 0.5;
  moving_more["sampling"]["movement_ratio"] = 1.0, moving_more["sampling"]["speed_ratio"] = 0.7;
  const nlohmann::json measured = crossval_report("loso", {{1, moving}, {2, moving_more}});
  CHECK(measured["sampling"]["movement_ratio"].get<double>() == Approx(0.9));
  CHECK_THAT(crossval_markdown(measured),
             Catch::Contains("Its samples move 0.90 of the recording's, at 0.60 of its peak"));
  const nlohmann::json mixed = crossval_report("loso", {{1, moving}, {2, unit(0.09, 0.07)}});
  CHECK_FALSE(mixed["sampling"].contains("movement_ratio"));
  CHECK(mixed["sampling"]["afd_mean"].get<double>() == Approx(0.08));
  // What each sample does per class, averaged over the units, in a table of its own.
  moving["kicking"]["reaction"]["samples"] = {{"afd_per_sample", 0.08},
                                              {"movement_ratio", 0.9},
                                              {"speed_ratio", 0.6},
                                              {"onset_error_frames", 3.0}};
  moving_more["kicking"]["reaction"]["samples"] = {{"afd_per_sample", 0.10},
                                                   {"movement_ratio", 1.1},
                                                   {"speed_ratio", 0.8},
                                                   {"onset_error_frames", 2.0}};
  const nlohmann::json per_class = crossval_report("loso", {{1, moving}, {2, moving_more}});
  CHECK(per_class["classes"]["kicking"]["samples_movement_ratio"].get<double>() == Approx(1.0));
  CHECK_THAT(crossval_markdown(per_class),
             Catch::Contains("what each sample does") &&
                 Catch::Contains("| kicking | 0.0900 | 0.0900 | 1.00 | 0.70 | 2.5 |"));
  CHECK_THAT(crossval_markdown(measured), !Catch::Contains("what each sample does"));
}
