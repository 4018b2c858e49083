// Drives the reactgan binary as a user would.
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/body_size.h"
#include "core/metrics.h"
#include "core/normalisation.h"
#include "core/skeleton.h"
#include "datasets/actor_roles.h"
#include "datasets/motion_io.h"
#include "datasets/sbu_reader.h"
#include "datasets/sbu_writer.h"
#include "datasets/synthetic.h"
#include "exporters/bvh.h"
#include "exporters/exr.h"
#include "model/runtime/safetensors.h"
#include "model/train/training_log.h"
#include "tests/temp_dir.h"

namespace {
struct Result {
  int status;
  std::string output;  // stdout and stderr
};

Result run_program(const std::string& program, const std::string& arguments) {
  const std::string command = program + " " + arguments + " 2>&1";
  Result result{-1, ""};
  std::FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe);
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

Result run(const std::string& arguments) { return run_program(REACTGAN_BINARY, arguments); }

// The config.json of a tiny model trained one epoch on one shaking-hands clip per set with
// options into out; the training must succeed.
nlohmann::json tiny_trained_config(const std::string& options, const std::string& out) {
  const Result trained = run("train --preset tiny --epochs 1 --per-class 1 --classes shake " +
                             options + " --out " + out);
  INFO(trained.output);
  REQUIRE(trained.status == 0);
  return nlohmann::json::parse(std::ifstream(out + "/config.json"));
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace

TEST_CASE("every subcommand has --help", "[cli]") {
  const Result top = run("--help");
  CHECK(top.status == 0);
  for (const char* command : {"info", "synth", "demo", "train", "react", "eval", "crossval",
                              "export", "convert", "rig"}) {
    CHECK_THAT(top.output, Catch::Contains(command));
    const Result help = run(std::string(command) + " --help");
    INFO(help.output);
    CHECK(help.status == 0);
    CHECK_THAT(help.output, Catch::Contains("Usage") || Catch::Contains("usage"));
  }
  CHECK(run("").status != 0);  // a subcommand is required
}

TEST_CASE("reactgan links no LibTorch and hands the training commands to reactgan-train", "[cli]") {
  const Result libraries = run_program("ldd", REACTGAN_BINARY);
  REQUIRE(libraries.status == 0);
  CHECK(libraries.output.find("libtorch") == std::string::npos);
  CHECK(libraries.output.find("libc10") == std::string::npos);
  // Handed on with every argument: train's own options, its own errors and exit status.
  const Result help = run("train --help");
  CHECK(help.status == 0);
  CHECK_THAT(help.output, Catch::Contains("--epochs") && Catch::Contains("--preset"));
  const Result wrong = run("eval --model m --no-such-option");
  CHECK(wrong.status != 0);
  CHECK_THAT(wrong.output, Catch::Contains("--no-such-option"));
  // A reactgan copied without reactgan-train says what is missing.
  TempDir dir;
  const std::filesystem::path alone = dir.path() / "reactgan";
  std::filesystem::copy_file(REACTGAN_BINARY, alone);
  std::filesystem::permissions(alone, std::filesystem::perms::owner_all);
  const Result missing = run_program(alone.string(), "train --epochs 1");
  CHECK(missing.status == 1);
  CHECK_THAT(missing.output, Catch::Contains("reactgan-train") && Catch::Contains("beside"));
  CHECK(run_program(alone.string(), "info --help").status == 0);  // the rest still works
}

TEST_CASE("synth writes a dataset that info reads back", "[cli]") {
  TempDir dir;
  const std::string out = dir.file("synthetic");
  Result synth = run("synth --out " + out + " --per-class 1 --classes kick,hug --seed 3");
  INFO(synth.output);
  REQUIRE(synth.status == 0);
  CHECK_THAT(synth.output, Catch::Contains("wrote 42 sequences"));
  const Result info = run("info --data " + out);
  INFO(info.output);
  CHECK(info.status == 0);
  CHECK_THAT(info.output, Catch::Contains("03 kicking") && Catch::Contains("06 hugging"));
  CHECK_THAT(info.output, Catch::Contains("bad files: none"));
  // Refuses to write into a folder that is not empty, and leaves it alone.
  synth = run("synth --out " + out + " --per-class 1");
  CHECK(synth.status != 0);
  CHECK_THAT(synth.output, Catch::Contains("not empty"));
  CHECK(run("info --data " + out).output == info.output);
}

TEST_CASE("info names a missing folder and reports bad files", "[cli]") {
  TempDir dir;
  const Result missing = run("info --data " + dir.file("nowhere"));
  CHECK(missing.status == 1);
  CHECK_THAT(missing.output, Catch::Contains("nowhere") && Catch::Contains("no such folder"));
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes punch").status == 0);
  {
    std::FILE* f = std::fopen(dir.file("d/s01s02/08/001/skeleton_pos.txt").c_str(), "w");
    std::fputs("1,x\n", f);
    std::fclose(f);
  }
  const Result info = run("info --data " + dir.file("d"));
  CHECK(info.status == 0);
  CHECK_THAT(info.output,
             Catch::Contains("bad files: 1") && Catch::Contains("skeleton_pos.txt:1:"));
}

TEST_CASE("demo synthesises, trains, reacts and evaluates", "[cli]") {
  TempDir dir;
  const Result demo = run("demo --out " + dir.file("demo") +
                          " --preset tiny --epochs 2 --classifier-epochs 1 --classifier-units 8");
  INFO(demo.output);
  REQUIRE(demo.status == 0);
  CHECK_THAT(demo.output, Catch::Contains("126 sequences read, 0 bad files"));
  CHECK_THAT(demo.output, Catch::Contains("B in front of A at frame 0: 126 of 126"));
  CHECK_THAT(demo.output, Catch::Contains("6 written to"));
  CHECK_THAT(demo.output, Catch::Contains("AFD(NN)") && Catch::Contains("mean"));
  CHECK(std::filesystem::exists(dir.path() / "demo" / "model" / "generator.safetensors"));
}

TEST_CASE("train, react and eval from the command line", "[cli]") {
  TempDir dir;
  const std::string model = dir.file("model");
  Result train =
      run("train --preset tiny --epochs 2 --per-class 1 --classes kick,punch --out " + model);
  INFO(train.output);
  REQUIRE(train.status == 0);
  CHECK_THAT(train.output, Catch::Contains("epoch 2/2") && Catch::Contains("best validation AFD"));
  // LibTorch's GEMMs on OpenBLAS, not on the ATLAS that Ceres links (4x slower).
  CHECK_THAT(train.output, Catch::Contains("BLAS libopenblas"));
  // A row the checkpoint never saw (an epoch run after it, then killed) must not survive.
  std::ofstream(model + "/training_log.csv", std::ios::app) << "7,1,1,1,1,1,1,1,1\n";
  train =
      run("train --preset tiny --epochs 3 --per-class 1 --classes kick,punch --threads 1 --resume "
          "--out " +
          model);
  CHECK(train.status == 0);
  CHECK_THAT(train.output, Catch::Contains("compute: 1 thread,"));
  CHECK_THAT(train.output, Catch::Contains("epoch 3/3"));
  CHECK(train.output.find("epoch 1/3") == std::string::npos);  // resumed, not restarted
  // The training log: one row per epoch of the whole run, resumed epochs included.
  const std::vector<reactgan::LoggedEpoch> log = reactgan::read_training_log(model);
  REQUIRE(log.size() == 3);
  for (int e = 0; e < 3; ++e) CHECK(log[e].epoch == e + 1);
  CHECK(log[2].validation_afd > 0);
  CHECK(log[2].validation_afd < log[0].validation_afd * 10);
  // Each term beyond the paper's, as it weighs in G: with the paper's weighted terms they
  // add up to G (the default's losses; no sampler, so no diversity term).
  std::ifstream config_file(model + "/config.json");
  const nlohmann::json config = nlohmann::json::parse(config_file);
  for (const reactgan::LoggedEpoch& epoch : log) {
    std::vector<std::string> names;
    auto weighed = [&](const char* flag, const char* weight, double term) {
      return config[flag].get<bool>() ? config[weight].get<double>() * term : 0.0;
    };
    double sum = weighed("l1_loss", "gamma", epoch.l1) + weighed("bone_loss", "alpha", epoch.bone) +
                 weighed("continuity_loss", "beta", epoch.continuity);
    for (const auto& [name, value] : epoch.terms) {
      names.push_back(name);
      sum += value;
      CHECK(std::isfinite(value));
    }
    CHECK(names == std::vector<std::string>{"adversarial", "class_aware", "timing", "articulation",
                                            "reach"});
    CHECK(sum == Approx(epoch.generator_loss).epsilon(1e-4));
  }

  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes punch").status == 0);
  const std::string input = dir.file("d/s01s02/08/001/skeleton_pos.txt");
  const Result react = run("react --model " + model + " --input " + input + " --out " +
                           dir.file("b.json") + " --attention " + dir.file("attention"));
  INFO(react.output);
  REQUIRE(react.status == 0);
  CHECK(std::filesystem::file_size(dir.file("attention.png")) > 1000);
  CHECK(std::filesystem::exists(dir.file("attention.csv")));
  CHECK(std::filesystem::exists(dir.file("b.json")));
  REQUIRE(
      run("react --model " + model + " --input " + input + " --out " + dir.file("b.txt")).status ==
      0);

  const Result bad = run("react --model " + model + " --input " + dir.file("nothing.csv") +
                         " --out " + dir.file("x.json"));
  CHECK(bad.status == 1);
  CHECK_THAT(bad.output, Catch::Contains("nothing.csv") && Catch::Contains("no such file"));
  const Result no_model = run("react --model " + dir.file("none") + " --input " + input +
                              " --out " + dir.file("x.json"));
  CHECK_THAT(no_model.output, Catch::Contains("train a model"));

  const Result eval = run("eval --model " + model +
                          " --per-class 1 --classifier-epochs 1 --classifier-units 8 --report " +
                          dir.file("r.json"));
  INFO(eval.output);
  REQUIRE(eval.status == 0);
  CHECK_THAT(eval.output,
             Catch::Contains("kicking") && Catch::Contains("punching") && Catch::Contains("mean"));
  CHECK(std::filesystem::exists(dir.file("r.json")));
}

TEST_CASE(
    "train --decoder-frame b with the reach loss, the class head, a shift-tolerant L1, the "
    "hand reach's contact and radius and the peak speed term trains a model that reacts",
    "[cli]") {
  TempDir dir;
  const std::string model = dir.file("model");
  const Result train = run(
      "train --preset tiny --epochs 1 --per-class 1 --classes shake --decoder-frame b "
      "--losses adv,dm,skl,con,l1,articulation,reach,class,peak --reach-weight 5 --peak-weight 2 "
      "--class-weight 0.3 --l1-shift 2 --hand-contact 0.1 --hand-radius 0.45 --out " +
      model);
  INFO(train.output);
  REQUIRE(train.status == 0);
  const nlohmann::json config = nlohmann::json::parse(std::ifstream(model + "/config.json"));
  CHECK(config["decoder_frame"] == "b");
  CHECK(config["reach_loss"] == true);
  CHECK(config["reach_weight"] == 5.0);
  CHECK(config["class_loss"] == true);
  CHECK(config["class_weight"] == Approx(0.3));
  CHECK(config["l1_shift"] == 2);
  CHECK(config["peak_speed_loss"] == true);
  CHECK(config["peak_speed_weight"] == Approx(2.0));
  CHECK(config["hand_reach"] == true);
  CHECK(config["hand_reach_start_contact"] == Approx(0.1));
  CHECK(config["hand_reach_start_radius"] == Approx(0.45));
  // The default gates B's motion by A's, seeing A two frames ahead, and B's way over the
  // floor by A's torso's.
  CHECK(config["motion_gate"] == true);
  CHECK(config["motion_gate_lead"] == 2);
  CHECK(config["path_gate"] == true);
  CHECK(config["return_gate"] == false);
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes shake").status == 0);
  const Result react =
      run("react --model " + model + " --input " + dir.file("d/s01s02/05/001/skeleton_pos.txt") +
          " --out " + dir.file("b.txt"));
  INFO(react.output);
  CHECK(react.status == 0);
  CHECK(std::filesystem::file_size(dir.file("b.txt")) > 1000);

  // The paper's mode keeps the paper's frame; an unknown frame is refused by name.
  REQUIRE(run("train --preset tiny --epochs 1 --per-class 1 --classes shake --paper "
              "--decoder-frame b --losses adv,dm,skl,con,l1,class,peak --l1-shift 2 --out " +
              dir.file("paper"))
              .status == 0);
  const nlohmann::json paper = nlohmann::json::parse(std::ifstream(dir.file("paper/config.json")));
  CHECK(paper["decoder_frame"] == "a");
  CHECK(paper["motion_gate"] == false);
  CHECK(paper["path_gate"] == false);
  CHECK(paper["class_loss"] == false);
  CHECK(paper["l1_shift"] == 0);
  CHECK(paper["peak_speed_loss"] == false);
  // A contact or radius for a model without the hand reach is refused by name.
  const Result no_reach =
      run("train --preset tiny --epochs 1 --no-hand-reach --hand-contact 0.05 "
          "--out " +
          dir.file("y"));
  CHECK(no_reach.status != 0);
  CHECK_THAT(no_reach.output, Catch::Contains("--hand-contact"));
  const Result no_reach_radius = run(
      "train --preset tiny --epochs 1 --no-hand-reach --hand-radius 0.45 --out " + dir.file("y"));
  CHECK(no_reach_radius.status != 0);
  CHECK_THAT(no_reach_radius.output, Catch::Contains("--hand-radius"));
  const Result bad = run("train --preset tiny --epochs 1 --decoder-frame c --out " + dir.file("x"));
  CHECK(bad.status != 0);
  CHECK_THAT(bad.output, Catch::Contains("--decoder-frame"));
}

TEST_CASE("train --nproc 2 gives the weights of one process on the same global batch",
          "[cli][parallel]") {
  TempDir dir;
  // Windows of equal length: every loss is then a mean over equally many frames, so the
  // mean of the two workers' gradients (weighted by their share) is the batch's gradient.
  // The default reach term is a mean over the clips whose hands meet: the whole batch's.
  // The timing term (a mean over clips too) divides by each clip's spread of movement,
  // which carries rounding on: the exact comparison leaves it out, a looser one has it.
  const std::string settings =
      "train --preset tiny --per-class 1 --classes kick,punch --windows --window 10 "
      "--batch-size 8 --checkpoint-every 1 --losses adv,dm,skl,con,l1,articulation,reach --out ";
  const std::string with_timing =
      "train --preset tiny --per-class 1 --classes kick,punch --windows --window 10 "
      "--batch-size 8 --out ";
  // The largest difference between two models' weights, and their largest weight.
  auto compare = [&](const std::string& first, const std::string& second) {
    const reactgan::SafetensorsFile a =
        reactgan::read_safetensors(first + "/generator.safetensors");
    const reactgan::SafetensorsFile b =
        reactgan::read_safetensors(second + "/generator.safetensors");
    REQUIRE(a.tensors.size() == b.tensors.size());
    double worst = 0, largest = 0;
    for (const auto& [name, tensor] : a.tensors) {
      const auto other = b.tensors.find(name);
      REQUIRE(other != b.tensors.end());
      REQUIRE(other->second.values.size() == tensor.values.size());
      for (size_t i = 0; i < tensor.values.size(); ++i) {
        worst = std::max<double>(worst, std::abs(tensor.values[i] - other->second.values[i]));
        largest = std::max<double>(largest, std::abs(tensor.values[i]));
      }
    }
    return std::pair{worst, largest};
  };
  const Result one = run(settings + dir.file("one") + " --epochs 2");
  INFO(one.output);
  REQUIRE(one.status == 0);
  const Result two = run(settings + dir.file("two") + " --epochs 2 --nproc 2");
  INFO(two.output);
  REQUIRE(two.status == 0);
  CHECK_THAT(two.output,
             Catch::Contains("data-parallel: 2 processes") && Catch::Contains("epoch 2/2"));
  const auto [worst, largest] = compare(dir.file("one"), dir.file("two"));
  CHECK(largest > 0.01);  // trained weights, not zeros
  // The same maths in another float order: 2e-6 apart with the paper's attention, 1.1e-5
  // with the prior on time (its sharper softmax passes rounding on a little more).
  CHECK(worst < 3e-5);
  // With the default's timing term: 7e-5 apart after one epoch (as many steps as two were
  // before the default --mirror doubled the clips; rounding grows about 40x an epoch here).
  REQUIRE(run(with_timing + dir.file("timed-one") + " --epochs 1").status == 0);
  REQUIRE(run(with_timing + dir.file("timed-two") + " --epochs 1 --nproc 2").status == 0);
  CHECK(compare(dir.file("timed-one"), dir.file("timed-two")).first < 3e-4);
  // The job resumes like one process: both workers read rank 0's checkpoint.
  const Result resumed = run(settings + dir.file("two") + " --nproc 2 --resume --epochs 3");
  INFO(resumed.output);
  CHECK(resumed.status == 0);
  CHECK_THAT(resumed.output, Catch::Contains("epoch 3/3"));
  // A worker of a multi-machine job with a master it cannot parse says so.
  const Result bad =
      run(settings + dir.file("bad") + " --epochs 1 --rank 1 --world-size 2 --master nowhere");
  CHECK(bad.status == 1);
  CHECK_THAT(bad.output, Catch::Contains("--master nowhere") && Catch::Contains("HOST:PORT"));
}

TEST_CASE("crossval trains and evaluates each fold, keeps the models and resumes",
          "[cli][crossval]") {
  TempDir dir;
  const std::string out = dir.file("cv");
  const std::string common =
      " --preset tiny --epochs 1 --per-class 1 --classes kick,punch "
      "--classifier-epochs 1 --classifier-units 8 --only 1 2 --out " +
      out;
  const Result first = run("crossval" + common);
  INFO(first.output);
  REQUIRE(first.status == 0);
  namespace fs = std::filesystem;
  for (const char* fold : {"fold-1", "fold-2"}) {
    CHECK(fs::exists(fs::path(out) / fold / "generator.safetensors"));
    CHECK(fs::exists(fs::path(out) / fold / "eval.json"));
  }
  std::ifstream json_file(out + "/report.json");
  const nlohmann::json report = nlohmann::json::parse(json_file);
  REQUIRE(report.at("folds").size() == 2);
  CHECK(report["folds"][0]["fold"] == 1);
  CHECK((report.contains("mean") && report.contains("std")));
  CHECK(fs::exists(out + "/report.md"));
  for (const char* chart : {"afd_per_fold.png", "afd_per_class.png", "training_curves.png"})
    CHECK(fs::file_size(fs::path(out) / chart) > 1000);
  // The report's fold-2 numbers are what eval says of the model it kept.
  const Result eval = run("eval --model " + out +
                          "/fold-2 --fold 2 --per-class 1 --classes "
                          "kick,punch --classifier-epochs 1 --classifier-units 8 --report " +
                          dir.file("fold2.json"));
  REQUIRE(eval.status == 0);
  std::ifstream eval_file(dir.file("fold2.json"));
  const nlohmann::json evaluated = nlohmann::json::parse(eval_file);
  CHECK(report["folds"][1]["mean"]["afd"].get<double>() ==
        Approx(evaluated["mean"]["afd"].get<double>()).epsilon(1e-9));
  CHECK(report["folds"][1]["mean"]["accuracy"].get<double>() ==
        Approx(evaluated["mean"]["accuracy"].get<double>()).epsilon(1e-9));
  // An interrupted run (fold 2 unfinished: its report gone) resumes: fold 1 is not retrained.
  const auto fold1_weights =
      fs::last_write_time(fs::path(out) / "fold-1" / "generator.safetensors");
  fs::remove(fs::path(out) / "fold-2" / "eval.json");
  const Result again = run("crossval" + common);
  INFO(again.output);
  REQUIRE(again.status == 0);
  CHECK_THAT(again.output, Catch::Contains("finished in an earlier run"));
  CHECK(fs::last_write_time(fs::path(out) / "fold-1" / "generator.safetensors") == fold1_weights);
  CHECK(fs::exists(fs::path(out) / "fold-2" / "eval.json"));
  const Result bad = run("crossval --split folds --only 6 --out " + out);
  CHECK(bad.status != 0);
  // A tampered eval.json is named, not an internal error: a million nested arrays, a score
  // that is a string, a truncated file.
  const std::string fold1 = out + "/fold-1/eval.json";
  const std::string good = file_bytes(fold1);
  std::string afd_as_text = good;
  afd_as_text.replace(afd_as_text.find("\"afd\": ") + 7, 1, "\"0.1\", \"was\": ");
  for (const std::string& hostile : {std::string(1000000, '[') + std::string(1000000, ']'),
                                     afd_as_text, good.substr(0, good.size() / 2)}) {
    std::ofstream(fold1, std::ios::trunc) << hostile;
    const Result tampered = run("crossval" + common);
    INFO(tampered.output.substr(0, 2000));
    CHECK(tampered.status == 1);
    CHECK_THAT(tampered.output, Catch::Contains("fold-1/eval.json") &&
                                    Catch::Contains("delete it to redo that unit"));
    CHECK(tampered.output.find("internal error") == std::string::npos);
  }
}

TEST_CASE("an installed or moved binary finds the model installed beside it", "[cli]") {
  namespace fs = std::filesystem;
  TempDir dir;
  // An install prefix whose "default" model is the paper's: what react picks shows where
  // it looked (the source tree's default would give another reaction).
  const fs::path prefix = dir.path() / "prefix";
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "share" / "reactgan" / "models");
  fs::copy_file(REACTGAN_BINARY, prefix / "bin" / "reactgan");
  fs::permissions(prefix / "bin" / "reactgan", fs::perms::owner_all);
  fs::copy(fs::path(REACTGAN_SOURCE_DIR) / "models" / "sbu-fold1-paper",
           prefix / "share" / "reactgan" / "models" / "sbu");
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes punch").status == 0);
  const std::string input = dir.file("d/s01s02/08/001/skeleton_pos.txt");
  const std::string installed = (prefix / "bin" / "reactgan").string();
  const Result found =
      run_program("cd " + dir.path().string() + " && " + installed,
                  "react --input " + input + " --out " + dir.file("installed.json"));
  INFO(found.output);
  REQUIRE(found.status == 0);
  REQUIRE(run("react --model " + std::string(REACTGAN_SOURCE_DIR) +
              "/models/sbu-fold1-paper --input " + input + " --out " + dir.file("paper.json"))
              .status == 0);
  std::ifstream a(dir.file("installed.json")), b(dir.file("paper.json"));
  CHECK(nlohmann::json::parse(a)["b"] == nlohmann::json::parse(b)["b"]);
}

TEST_CASE("react and eval take a shipped model by its name", "[cli]") {
  TempDir dir;
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes kick").status == 0);
  const std::string input = dir.file("d/s01s02/03/001/skeleton_pos.txt");
  // From another folder: the name is found beside the binary, not in the working folder.
  const Result named =
      run_program("cd " + dir.path().string() + " && " + REACTGAN_BINARY,
                  "react --model sbu-lively --input " + input + " --out " + dir.file("named.json"));
  INFO(named.output);
  REQUIRE(named.status == 0);
  REQUIRE(run("react --model " + std::string(REACTGAN_SOURCE_DIR) + "/models/sbu-lively --input " +
              input + " --out " + dir.file("folder.json"))
              .status == 0);
  REQUIRE(run("react --input " + input + " --out " + dir.file("default.json")).status == 0);
  auto b_of = [&](const std::string& name) {
    std::ifstream file(dir.file(name));
    return nlohmann::json::parse(file)["b"];
  };
  CHECK(b_of("named.json") == b_of("folder.json"));
  CHECK(b_of("named.json") != b_of("default.json"));  // another model answered
  // A name that is no shipped model says which there are.
  const Result unknown =
      run("react --model sbu-livley --input " + input + " --out " + dir.file("x.json"));
  CHECK(unknown.status == 1);
  CHECK_THAT(unknown.output, Catch::Contains("sbu-livley") && Catch::Contains("sbu-lively") &&
                                 Catch::Contains("sbu-sampler"));
  CHECK_FALSE(std::filesystem::exists(dir.file("x.json")));
  // An empty --model and a file where the folder should be say what a model is.
  const Result empty = run("react --model '' --input " + input + " --out " + dir.file("x.json"));
  CHECK(empty.status == 1);
  CHECK_THAT(empty.output, Catch::Contains("--model is empty"));
  const Result file =
      run("react --model " + input + " --input " + input + " --out " + dir.file("x.json"));
  CHECK(file.status == 1);
  CHECK_THAT(file.output, Catch::Contains("not a model folder"));
  CHECK_FALSE(std::filesystem::exists(dir.file("x.json")));
}

TEST_CASE("the shipped model reacts out of the box, and the runtime example needs no LibTorch",
          "[cli][runtime]") {
  TempDir dir;
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes shake").status == 0);
  const std::string input = dir.file("d/s01s02/05/001/skeleton_pos.txt");
  const Result react =
      run("react --input " + input + " --out " + dir.file("ab.json"));  // the default model
  INFO(react.output);
  REQUIRE(react.status == 0);
  std::ifstream json_file(dir.file("ab.json"));
  const nlohmann::json reaction = nlohmann::json::parse(json_file);
  auto write_csv = [](const std::string& path, const nlohmann::json& frames) {
    std::ofstream csv(path);
    for (const auto& frame : frames) {
      for (size_t i = 0; i < frame.size(); ++i) csv << (i ? "," : "") << frame[i].get<double>();
      csv << "\n";
    }
  };
  write_csv(dir.file("a.csv"), reaction["a"]);
  // The input's recorded B: its first frame is B's start state, as react used it.
  const reactgan::Interaction recorded = reactgan::read_sbu_file(input, 15.0f);
  nlohmann::json start = nlohmann::json::array();
  start.push_back(
      std::vector<float>(recorded.b.positions.begin(), recorded.b.positions.begin() + 45));
  write_csv(dir.file("start.csv"), start);
  // The LibTorch-free example on the same A and start gives the same B.
  const std::string model = std::string(REACTGAN_SOURCE_DIR) + "/models/sbu/generator.safetensors";
  const Result example = run_program(REACTGAN_RUNTIME_EXAMPLE,
                                     model + " " + dir.file("a.csv") + " " + dir.file("start.csv"));
  REQUIRE(example.status == 0);
  std::istringstream rows(example.output);
  std::string row;
  double worst = 0;
  size_t frame = 0;
  while (std::getline(rows, row)) {
    std::istringstream values(row);
    std::string value;
    for (size_t i = 0; std::getline(values, value, ','); ++i)
      worst = std::max(worst, std::abs(std::stod(value) - reaction["b"][frame][i].get<double>()));
    ++frame;
  }
  CHECK(frame == reaction["b"].size());
  CHECK(worst < 1e-4);  // the example prints 6 decimals; inputs went through text
  const Result libraries = run_program("ldd", REACTGAN_RUNTIME_EXAMPLE);
  CHECK(libraries.status == 0);
  CHECK(libraries.output.find("libtorch") == std::string::npos);
  CHECK(libraries.output.find("libc10") == std::string::npos);
}

TEST_CASE("export and react write one BVH per character that reads back", "[cli][bvh]") {
  TempDir dir;
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes push").status == 0);
  const std::string input = dir.file("d/s01s02/04/001/skeleton_pos.txt");
  const Result exported = run("export --input " + input + " --out " + dir.file("push.bvh"));
  INFO(exported.output);
  REQUIRE(exported.status == 0);
  CHECK_THAT(exported.output, Catch::Contains("push_A.bvh") && Catch::Contains("push_B.bvh") &&
                                  Catch::Contains("IK error"));
  const reactgan::BvhFile a = reactgan::read_bvh(dir.file("push_A.bvh"));
  CHECK(a.rig.joint_count() == 16);
  CHECK(a.rig.joint_names[0] == "pelvis");
  CHECK(a.animation.frames == reactgan::read_sbu_file(input, 15.0f).a.frames);
  REQUIRE(run("react --input " + input + " --out " + dir.file("r.bvh")).status == 0);
  CHECK(std::filesystem::exists(dir.file("r_A.bvh")));
  CHECK(std::filesystem::exists(dir.file("r_B.bvh")));
  // A BVH (here our own) is an input A.
  const Result from_bvh =
      run("react --input " + dir.file("push_A.bvh") + " --out " + dir.file("from_bvh.glb"));
  INFO(from_bvh.output);
  CHECK(from_bvh.status == 0);
  const Result wrong = run("export --input " + input + " --out " + dir.file("x.fbx"));
  CHECK(wrong.status == 1);
  CHECK_THAT(wrong.output, Catch::Contains("x.fbx"));
}

TEST_CASE("convert turns a whole dataset into files, skipping and listing the bad ones",
          "[cli][convert]") {
  TempDir dir;
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes kick,punch").status == 0);
  const int sequences =
      static_cast<int>(reactgan::scan_sbu_dataset(dir.file("d"), 15).interactions.size());
  REQUIRE(sequences == 42);
  {
    std::FILE* f = std::fopen(dir.file("d/s01s02/08/001/skeleton_pos.txt").c_str(), "w");
    std::fputs("1,x\n", f);
    std::fclose(f);
  }
  const Result converted = run("convert --data " + dir.file("d") + " --out " + dir.file("out") +
                               " --formats glb,bvh,exr --jobs 2");
  INFO(converted.output);
  CHECK(converted.status == 1);  // something failed: scripts must be able to tell
  CHECK_THAT(converted.output, Catch::Contains("converted 41 of 42 sequences") &&
                                   Catch::Contains("1 failed") &&
                                   Catch::Contains("s01s02/08/001/skeleton_pos.txt:1:"));
  // Every good sequence has its glb, two BVH and two EXR, mirroring the input's folders.
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir.file("out")))
    files += entry.is_regular_file();
  CHECK(files == 41 * 5);
  CHECK_FALSE(std::filesystem::exists(dir.file("out/s01s02/08/001.glb")));
  const std::string kick = dir.file("out/s01s02/03/001");
  const reactgan::Interaction source =
      reactgan::read_sbu_file(dir.file("d/s01s02/03/001/skeleton_pos.txt"), 15.0f);
  CHECK(reactgan::read_bvh(kick + "_B.bvh").animation.frames == source.b.frames);
  // The EXR holds the rig's 16 joints (pelvis first) per frame; at frame 0 the rig's
  // joints sit on the input's to within the IK error.
  const reactgan::ExrImage texture = reactgan::read_exr(kick + "_A.exr");
  CHECK(texture.width == 16);
  CHECK(texture.height == source.a.frames);
  const reactgan::Motion joints = reactgan::motion_from_joint_texture(texture, kick + "_A.exr");
  CHECK((joints.at(0, 3) - source.a.at(0, reactgan::sbu::kHead)).norm() < 0.05f);  // rig 3: head
  // A folder of BVH files converts too.
  std::filesystem::create_directories(dir.path() / "mocap");
  std::filesystem::copy_file(kick + "_A.bvh", dir.path() / "mocap" / "take1.bvh");
  const Result from_bvh = run("convert --data " + dir.file("mocap") + " --out " +
                              dir.file("mocap_out") + " --formats glb");
  INFO(from_bvh.output);
  CHECK(from_bvh.status == 0);
  CHECK(std::filesystem::exists(dir.file("mocap_out/take1.glb")));
  CHECK(run("convert --data " + dir.file("d") + " --out " + dir.file("x") + " --formats fbx")
            .output.find("unknown format 'fbx'") != std::string::npos);
}

TEST_CASE(
    "batch react: every motion under folders and files, mirrored under --out, bad ones listed",
    "[cli][batch]") {
  namespace fs = std::filesystem;
  TempDir dir;
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes kick,punch").status == 0);
  {
    std::FILE* f = std::fopen(dir.file("d/s01s02/08/001/skeleton_pos.txt").c_str(), "w");
    std::fputs("1,x\n", f);
    std::fclose(f);
  }
  const Result batch =
      run("react --input " + dir.file("d") + " --out " + dir.file("out") + " --formats txt,GLB");
  INFO(batch.output);
  CHECK(batch.status == 1);  // one input failed: scripts must be able to tell
  CHECK_THAT(batch.output, Catch::Contains("reacted to 41 of 42 sequences: 82 files") &&
                               Catch::Contains("1 failed") &&
                               Catch::Contains("s01s02/08/001/skeleton_pos.txt:1:"));
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir.file("out")))
    files += entry.is_regular_file();
  CHECK(files == 41 * 2);
  CHECK_FALSE(fs::exists(dir.file("out/s01s02/08/001.txt")));
  // Each output is what react writes for that input alone.
  const std::string kick = "s01s02/03/001";
  REQUIRE(run("react --input " + dir.file("d/" + kick + "/skeleton_pos.txt") + " --out " +
              dir.file("single.txt"))
              .status == 0);
  auto contents = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(contents(dir.file("out/" + kick + ".txt")) == contents(dir.file("single.txt")));
  CHECK(fs::exists(dir.file("out/" + kick + ".glb")));
  // Several files and a folder without the SBU layout at its top; two inputs that would
  // write the same files are both refused, naming each other.
  fs::create_directories(dir.path() / "loose");
  fs::copy_file(dir.file("single.txt"), dir.path() / "loose" / "walk.txt");
  REQUIRE(
      run("export --input " + dir.file("single.txt") + " --out " + dir.file("walk.bvh")).status ==
      0);
  const Result several =
      run("react --input " + dir.file("walk_A.bvh") + " " + dir.file("d/s02s01/03") + " " +
          dir.file("d/s01s02/03/001/skeleton_pos.txt") + " --out " + dir.file("out2") +
          " --formats json --jobs 2");
  INFO(several.output);
  CHECK(several.status == 1);
  CHECK(fs::exists(dir.file("out2/walk_A.json")));
  CHECK_THAT(several.output, Catch::Contains("would write the same files as another input"));
  CHECK_FALSE(fs::exists(dir.file("out2/001.json")));  // s02s01/03/001 and s01s02/03/001
  // --out names a file where a folder is needed; an unknown format; nothing is written.
  const Result file_out = run("react --input " + dir.file("d") + " --out " + dir.file("x.glb"));
  CHECK(file_out.status == 1);
  CHECK_THAT(file_out.output, Catch::Contains("--formats"));
  const Result unknown =
      run("react --input " + dir.file("d") + " --out " + dir.file("y") + " --formats fbx");
  CHECK(unknown.status == 1);
  CHECK_THAT(unknown.output, Catch::Contains("unknown format 'fbx'"));
  CHECK_FALSE(fs::exists(dir.file("x.glb")));
  CHECK_FALSE(fs::exists(dir.file("y")));
}

TEST_CASE("export writes EXR joint textures - react adds the recorded B in green on request",
          "[cli][exr]") {
  TempDir dir;
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes hug").status == 0);
  const std::string input = dir.file("d/s01s02/06/001/skeleton_pos.txt");
  const Result exported = run("export --input " + input + " --out " + dir.file("hug.exr") +
                              " --smooth savgol --foot-contacts");
  INFO(exported.output);
  REQUIRE(exported.status == 0);
  CHECK(reactgan::read_exr(dir.file("hug_A.exr")).width == 16);
  CHECK(reactgan::read_exr(dir.file("hug_B.exr")).height ==
        reactgan::read_sbu_file(input, 15.0f).b.frames);
  const Result truth = run("react --input " + input + " --out " + dir.file("r.glb") +
                           " --truth --attention " + dir.file("att"));
  INFO(truth.output);
  REQUIRE(truth.status == 0);
  CHECK_THAT(truth.output, Catch::Contains("ground_truth"));
  CHECK(reactgan::read_exr(dir.file("att.exr")).channels.count("Y") == 1);
  const Result bad =
      run("export --input " + input + " --out " + dir.file("x.glb") + " --smooth gaussian");
  CHECK(bad.status != 0);
  CHECK_THAT(bad.output, Catch::Contains("none, savgol or one-euro"));
}

TEST_CASE("export, react and convert retarget onto a user's rig with --rig and --map",
          "[cli][rig]") {
  TempDir dir;
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes push").status == 0);
  const std::string input = dir.file("d/s01s02/04/001/skeleton_pos.txt");
  // A rig file of someone else's: here a BVH of reactgan's humanoid scaled to centimetres
  // and renamed the Mixamo way.
  REQUIRE(run("export --input " + input + " --out " + dir.file("rig.bvh")).status == 0);
  {
    std::ifstream in(dir.file("rig_A.bvh"));
    std::stringstream text;
    text << in.rdbuf();
    std::string bvh = text.str();
    for (const auto& [ours, theirs] :
         std::vector<std::pair<std::string, std::string>>{{"left_shoulder", "LeftArm"},
                                                          {"left_elbow", "LeftForeArm"},
                                                          {"left_knee", "LeftLeg"},
                                                          {"left_hip", "LeftUpLeg"}})
      for (size_t at = bvh.find(ours); at != std::string::npos; at = bvh.find(ours))
        bvh.replace(at, ours.size(), "mixamorig:" + theirs);
    std::ofstream(dir.file("mixamo.bvh")) << bvh;
  }
  const Result on_rig = run("export --input " + input + " --out " + dir.file("on_rig.glb") +
                            " --rig " + dir.file("mixamo.bvh"));
  INFO(on_rig.output);
  REQUIRE(on_rig.status == 0);
  CHECK_THAT(on_rig.output, Catch::Contains("IK error"));
  const Result bvh = run("react --input " + input + " --out " + dir.file("r.bvh") + " --rig " +
                         dir.file("mixamo.bvh"));
  INFO(bvh.output);
  REQUIRE(bvh.status == 0);
  const reactgan::BvhFile b = reactgan::read_bvh(dir.file("r_B.bvh"));
  CHECK(b.rig.find("mixamorig:LeftForeArm") >= 0);
  CHECK(b.animation.frames == reactgan::read_sbu_file(input, 15.0f).a.frames);
  // A map naming a joint the rig lacks is refused, naming both.
  std::ofstream(dir.file("map.json")) << R"({"left_elbow": "forearm.L"})";
  const Result bad_map = run("export --input " + input + " --out " + dir.file("x.glb") + " --rig " +
                             dir.file("mixamo.bvh") + " --map " + dir.file("map.json"));
  CHECK(bad_map.status == 1);
  CHECK_THAT(bad_map.output, Catch::Contains("forearm.L") && Catch::Contains("mixamo.bvh"));
  CHECK_FALSE(std::filesystem::exists(dir.file("x.glb")));
  const Result converted = run("convert --data " + dir.file("d") + " --out " + dir.file("out") +
                               " --formats bvh --rig " + dir.file("mixamo.bvh"));
  INFO(converted.output);
  CHECK(converted.status == 0);
  CHECK(reactgan::read_bvh(dir.file("out/s01s02/04/001_A.bvh")).rig.find("mixamorig:LeftLeg") >= 0);
}

TEST_CASE("react takes any skeleton's named joints at any frame rate (what Blender sends)",
          "[cli][named]") {
  TempDir dir;
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes punch").status == 0);
  const reactgan::Interaction punch =
      reactgan::read_sbu_file(dir.file("d/s01s02/08/001/skeleton_pos.txt"), 15.0f);
  // Mixamo names plus joints reactgan does not use, at 30 fps (each frame twice).
  const std::vector<std::string> names = {
      "mixamorig:Head",        "mixamorig:Neck",         "mixamorig:Spine1",
      "mixamorig:LeftArm",     "mixamorig:LeftForeArm",  "mixamorig:LeftHand",
      "mixamorig:RightArm",    "mixamorig:RightForeArm", "mixamorig:RightHand",
      "mixamorig:LeftUpLeg",   "mixamorig:LeftLeg",      "mixamorig:LeftFoot",
      "mixamorig:RightUpLeg",  "mixamorig:RightLeg",     "mixamorig:RightFoot",
      "mixamorig:LeftToeBase", "mixamorig:Hips"};
  nlohmann::json json;
  json["fps"] = 30;
  json["joint_names"] = names;
  json["frames"] = nlohmann::json::array();
  for (int f = 0; f < 2 * punch.a.frames - 1; ++f) {
    nlohmann::json frame = nlohmann::json::array();
    for (int j = 0; j < 15; ++j) {
      const Eigen::Vector3f p = punch.a.at(f / 2, j);
      frame.push_back({p.x(), p.y(), p.z()});
    }
    frame.push_back({0.0, 0.0, 0.0});
    frame.push_back({0.0, 1.0, 0.0});
    json["frames"].push_back(frame);
  }
  std::ofstream(dir.file("actor.json")) << json.dump();
  const Result reacted =
      run("react --input " + dir.file("actor.json") + " --out " + dir.file("b.json"));
  INFO(reacted.output);
  REQUIRE(reacted.status == 0);
  CHECK_THAT(reacted.output, Catch::Contains("resampled A from 30 to the model's 15 fps"));
  std::ifstream in(dir.file("b.json"));
  const nlohmann::json out = nlohmann::json::parse(in);
  CHECK(out["fps"].get<double>() == 30.0);
  CHECK(out["b"].size() == json["frames"].size());  // B at A's own rate and length
  json["joint_names"][3] = "arm_thing";
  std::ofstream(dir.file("bad.json")) << json.dump();
  const Result bad = run("react --input " + dir.file("bad.json") + " --out " + dir.file("x.json"));
  CHECK(bad.status == 1);
  CHECK_THAT(bad.output, Catch::Contains("cannot map") && Catch::Contains("left_shoulder") &&
                             Catch::Contains("bad.json"));
  // With the hierarchy and rest pose (what the add-on sends), names need not say anything:
  // the same joints as bones "b0".."b16", SBU's parents, the first frame as the rest pose.
  // A's wrists come back where they were: the structure found the same joints.
  nlohmann::json anonymous = json;
  for (int j = 0; j < 17; ++j) anonymous["joint_names"][j] = "b" + std::to_string(j);
  const std::vector<int> parents = {1, 2, 16, 2, 3, 4, 2, 6, 7, 16, 9, 10, 16, 12, 13, 11, -1};
  anonymous["parents"] = nlohmann::json::array();
  nlohmann::json names_first = nlohmann::json::array(), frames_first = nlohmann::json::array();
  const std::vector<int> order = {16, 2, 1, 0, 3, 4, 5, 6, 7, 8, 9, 10, 11, 15, 12, 13, 14};
  std::vector<int> position_of(17);
  for (int k = 0; k < 17; ++k) position_of[order[k]] = k;
  for (int k = 0; k < 17; ++k) {
    names_first.push_back("b" + std::to_string(k));
    const int parent = parents[order[k]];
    anonymous["parents"].push_back(parent < 0 ? -1 : position_of[parent]);
  }
  for (const nlohmann::json& frame : json["frames"]) {
    nlohmann::json reordered = nlohmann::json::array();
    for (int k = 0; k < 17; ++k) reordered.push_back(frame[order[k]]);
    frames_first.push_back(reordered);
  }
  // The pelvis at the hips' midpoint and the toe in front of the left foot, in every frame
  // (the extra joints sat at the origin above).
  auto at = [](const nlohmann::json& frame, int k) {
    return Eigen::Vector3f(frame[k][0].get<float>(), frame[k][1].get<float>(),
                           frame[k][2].get<float>());
  };
  for (nlohmann::json& frame : frames_first) {
    const Eigen::Vector3f left_hip = at(frame, position_of[9]),
                          right_hip = at(frame, position_of[12]);
    const Eigen::Vector3f pelvis = 0.5f * (left_hip + right_hip);
    const Eigen::Vector3f forward =
        (left_hip - right_hip).cross(Eigen::Vector3f::UnitY()).normalized();
    const Eigen::Vector3f toe = at(frame, position_of[11]) + 0.12f * forward;
    frame[0] = {pelvis.x(), pelvis.y(), pelvis.z()};
    frame[position_of[15]] = {toe.x(), toe.y(), toe.z()};
  }
  anonymous["joint_names"] = names_first;
  anonymous["frames"] = frames_first;
  std::ofstream(dir.file("anonymous.json")) << anonymous.dump();
  const Result found =
      run("react --input " + dir.file("anonymous.json") + " --out " + dir.file("c.json"));
  INFO(found.output);
  REQUIRE(found.status == 0);
  std::ifstream found_in(dir.file("c.json"));
  const nlohmann::json found_out = nlohmann::json::parse(found_in);
  // A parent index that is no whole number (found by fuzz_named_json: 1.7e43 converted to
  // int is undefined behaviour) is an error naming the file.
  nlohmann::json huge = anonymous;
  huge["parents"][3] = 1.7e43;
  std::ofstream(dir.file("huge_parent.json")) << huge.dump();
  const Result refused =
      run("react --input " + dir.file("huge_parent.json") + " --out " + dir.file("h.json"));
  CHECK(refused.status == 1);
  CHECK_THAT(refused.output,
             Catch::Contains("huge_parent.json") && Catch::Contains("'parents'[3]"));
  for (int j : {5, 8, 11, 14})  // the wrists and feet of A, as read
    for (int axis = 0; axis < 3; ++axis)
      CHECK(found_out["a"][4][3 * j + axis].get<double>() ==
            Approx(out["a"][4][3 * j + axis].get<double>()).margin(1e-4));
}

TEST_CASE("react starts B where the input's B stands, or where --start says, and keeps its body",
          "[cli][condition]") {
  using namespace reactgan;
  TempDir dir;
  const std::string model = dir.file("model");
  const Result train =
      run("train --preset tiny --epochs 2 --per-class 1 --classes shake,punch --out " + model);
  INFO(train.output);
  REQUIRE(train.status == 0);
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 2 --classes shake").status == 0);
  const std::string input = dir.file("d/s01s02/05/001/skeleton_pos.txt");
  const std::string other = dir.file("d/s03s04/05/002/skeleton_pos.txt");
  auto react = [&](const std::string& extra, const std::string& out) {
    const Result result =
        run("react --model " + model + " --input " + input + " --out " + out + " " + extra);
    INFO(result.output);
    REQUIRE(result.status == 0);
    return std::make_pair(result.output, read_sbu_file(out, 15.0f).b);
  };
  const Interaction recorded = read_sbu_file(input, 15.0f);
  const Motion other_b = read_sbu_file(other, 15.0f).b;
  auto distance_to = [](const Motion& b, const Motion& start) {
    return (pelvis(b, 0) - pelvis(start, 0)).norm();
  };

  const auto [own_log, own] = react("", dir.file("own.txt"));
  CHECK(own_log.find("no start state") == std::string::npos);
  const std::vector<float> bones = bone_lengths_at(recorded.b, 0);
  for (int f = 0; f < own.frames; ++f)
    for (size_t i = 0; i < bones.size(); ++i)
      CHECK(std::abs(bone_lengths_at(own, f)[i] - bones[i]) < 1e-3f);

  const auto [moved_log, moved] = react("--start " + other, dir.file("moved.txt"));
  CHECK(distance_to(moved, other_b) < distance_to(moved, recorded.b));
  CHECK(distance_to(own, recorded.b) < distance_to(own, other_b));

  const auto [free_log, unplaced] = react("--no-start", dir.file("free.txt"));
  CHECK_THAT(free_log, Catch::Contains("no start state"));
  (void)unplaced;

  const Result contacts = run("react --model " + model + " --input " + input +
                              " --contacts --out " + dir.file("c.glb"));
  INFO(contacts.output);
  CHECK(contacts.status == 0);
  const Result bad_start = run("react --model " + model + " --input " + input + " --start " +
                               dir.file("missing.txt") + " --out " + dir.file("x.txt"));
  CHECK(bad_start.status == 1);
  CHECK_THAT(bad_start.output, Catch::Contains("missing.txt"));
}

TEST_CASE("a start in a rest pose (arms out) starts from a natural standing pose and eases out",
          "[cli][condition]") {
  using namespace reactgan;
  TempDir dir;
  const std::string model = dir.file("model");
  REQUIRE(
      run("train --preset tiny --epochs 2 --per-class 1 --classes shake --out " + model).status ==
      0);
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes shake").status == 0);
  const std::string input = dir.file("d/s01s02/05/001/skeleton_pos.txt");
  const Interaction recorded = read_sbu_file(input, 15.0f);
  // The recorded B's first frame in a T-pose: each arm straight out to its side.
  Interaction t_pose;
  t_pose.a = recorded.b.slice(0, 1);
  Motion& pose = t_pose.a;
  const Eigen::Vector3f side =
      (pose.at(0, sbu::kLeftShoulder) - pose.at(0, sbu::kRightShoulder)).normalized();
  for (const auto& [shoulder, sign] :
       {std::pair<int, float>{sbu::kLeftShoulder, 1.0f}, {sbu::kRightShoulder, -1.0f}}) {
    const Eigen::Vector3f at = pose.at(0, shoulder);
    const float upper = (pose.at(0, shoulder + 1) - at).norm();
    const float lower = (pose.at(0, shoulder + 2) - pose.at(0, shoulder + 1)).norm();
    pose.at(0, shoulder + 1) = at + sign * upper * side;
    pose.at(0, shoulder + 2) = at + sign * (upper + lower) * side;
  }
  t_pose.b = t_pose.a;  // the start is the first frame of B (here B = A)
  write_sbu_file(dir.file("t_pose.txt"), t_pose);
  // The upper arm's angle from hanging down (the body's down: neck to hips), in degrees.
  auto arm_raised = [](const Motion& b, int f) {
    const Eigen::Vector3f down = 0.5f * (b.at(f, sbu::kLeftHip) + b.at(f, sbu::kRightHip)) -
                                 Eigen::Vector3f(b.at(f, sbu::kNeck));
    const Eigen::Vector3f arm = b.at(f, sbu::kLeftElbow) - b.at(f, sbu::kLeftShoulder);
    return std::acos(std::clamp(arm.normalized().dot(down.normalized()), -1.0f, 1.0f)) * 57.3f;
  };
  CHECK(arm_raised(pose, 0) > 80);
  auto react = [&](const std::string& extra, const std::string& out) {
    const Result result = run("react --model " + model + " --input " + input + " --start " +
                              dir.file("t_pose.txt") + " --out " + out + " " + extra);
    INFO(result.output);
    REQUIRE(result.status == 0);
    return std::make_pair(result.output, read_sbu_file(out, 15.0f).b);
  };
  const auto [log, eased] = react("", dir.file("eased.txt"));
  CHECK_THAT(log, Catch::Contains("rest pose"));
  // It starts exactly as posed, then its arms come down over 0.6 s (9 frames at 15 fps).
  CHECK((Eigen::Vector3f(eased.at(0, sbu::kLeftHand)) - pose.at(0, sbu::kLeftHand)).norm() < 0.01f);
  CHECK(arm_raised(eased, 0) > 80);
  CHECK(arm_raised(eased, 12) < 45);
  CHECK(arm_raised(eased, 5) < arm_raised(eased, 0));
  // Its body stays its own: every bone at the start pose's length, every frame.
  const std::vector<float> bones = bone_lengths_at(pose, 0);
  for (int f = 0; f < eased.frames; ++f)
    for (size_t i = 0; i < bones.size(); ++i)
      CHECK(std::abs(bone_lengths_at(eased, f)[i] - bones[i]) < 2e-3f);

  const auto [kept_log, kept] = react("--start-as-posed", dir.file("kept.txt"));
  CHECK(kept_log.find("rest pose") == std::string::npos);
  CHECK(arm_raised(kept, 12) > 60);
}

TEST_CASE("eval reports the still baseline and what animators see", "[cli][condition]") {
  TempDir dir;
  const std::string model = dir.file("model");
  REQUIRE(run("train --preset tiny --epochs 1 --per-class 1 --classes shake,kick --out " + model)
              .status == 0);
  const Result eval = run("eval --model " + model +
                          " --per-class 1 --classifier-epochs 1 --classifier-units 8 --report " +
                          dir.file("r.json"));
  INFO(eval.output);
  REQUIRE(eval.status == 0);
  CHECK_THAT(eval.output, Catch::Contains("AFD(still)") && Catch::Contains("bone err") &&
                              Catch::Contains("overlap") && Catch::Contains("closest"));
  std::ifstream in(dir.file("r.json"));
  const nlohmann::json report = nlohmann::json::parse(in);
  for (const char* key : {"afd", "afd_nn", "afd_still"}) CHECK(report["mean"][key].is_number());
  for (const char* who : {"recorded", "generated"})
    for (const char* key : {"bone_std_cm", "bone_error_cm", "foot_skating", "foot_height_cm",
                            "foot_sink", "interpenetration"})
      CHECK(report["shaking_hands"][who][key].is_number());
  CHECK(report["shaking_hands"]["generated"]["closest_approach_cm"].is_number());
  // Recorded B is its own skeleton at frame 0 and never below its own floor.
  CHECK(report["kicking"]["recorded"]["foot_sink"].get<double>() == 0.0);
  CHECK(report["kicking"]["generated"]["bone_error_cm"].get<double>() < 0.1);
  // And how far B moves for an A that stands still, beside how far it moves with A.
  CHECK_THAT(eval.output, Catch::Contains("for a still A"));
  CHECK(report["kicking"]["reaction"]["still_a_movement_cm"].get<double>() >= 0.0);
  CHECK(report["mean"]["reaction"]["still_a_movement_ratio"].is_number());
}

TEST_CASE("hostile inputs through the CLI: an error naming the file, exit 1, outputs untouched",
          "[cli][hostile]") {
  TempDir dir;
  const std::string bvh = dir.file("huge.bvh");
  std::ofstream(bvh) << "HIERARCHY\nROOT hips\n{\n OFFSET 0 0 0\n CHANNELS 1 Xrotation\n}\n"
                        "MOTION\nFrames: 1000000000000\nFrame Time: 0.1\n5\n";
  const std::string out = dir.file("kept.json");
  std::ofstream(out) << "precious";
  for (const std::string& command :
       {"react --input " + bvh + " --out " + out,
        "export --input " + bvh + " --out " + dir.file("e.glb"),
        "react --input " + bvh + " --out " + out + " --attention " + dir.file("map")}) {
    const Result result = run(command);
    INFO(command << "\n" << result.output);
    CHECK(result.status == 1);
    CHECK_THAT(result.output, Catch::Contains("huge.bvh:8"));
  }
  std::ifstream kept(out);
  std::string text((std::istreambuf_iterator<char>(kept)), std::istreambuf_iterator<char>());
  CHECK(text == "precious");
  CHECK(!std::filesystem::exists(dir.file("map.png")));
  CHECK(!std::filesystem::exists(dir.file("e.glb")));
  const Result fps = run("react --input " + bvh + " --fps 1e9 --out " + out);
  CHECK(fps.status != 0);
  CHECK_THAT(fps.output, Catch::Contains("--fps"));
  // A character with no left-right extent: the error names the file it came from.
  const std::string flat = dir.file("flat.csv");
  {
    std::ofstream csv(flat);
    for (int f = 0; f < 5; ++f)
      for (int j = 0; j < 15; ++j) csv << "0," << 1 + 0.1 * j << ",0" << (j < 14 ? "," : "\n");
  }
  const Result facing = run("react --input " + flat + " --out " + out);
  CHECK(facing.status == 1);
  CHECK_THAT(facing.output, Catch::Contains(flat + ": cannot tell which way the character faces"));
}

TEST_CASE(
    "convert never writes outside --out, never follows links, never lets two inputs "
    "write one file, and skips its own output folder",
    "[cli][hostile]") {
  namespace fs = std::filesystem;
  TempDir dir;
  // A folder of motion files: walk.bvh and walk.json share a stem; one is spelled .BVH.
  REQUIRE(run("synth --out " + dir.file("sbu") + " --per-class 1 --classes kick").status == 0);
  const std::string clip = dir.file("sbu/s01s02/03/001/skeleton_pos.txt");
  fs::create_directories(dir.path() / "files");
  REQUIRE(run("export --input " + clip + " --out " + dir.file("files/walk.bvh")).status == 0);
  fs::rename(dir.path() / "files/walk_A.bvh", dir.path() / "files/walk.bvh");
  fs::rename(dir.path() / "files/walk_B.bvh", dir.path() / "files/RUN.BVH");
  REQUIRE(run("react --input " + clip + " --out " + dir.file("files/walk.json")).status == 0);
  // Links out of the folder: a file and a folder elsewhere.
  fs::create_directories(dir.path() / "elsewhere/deep");
  fs::copy_file(dir.path() / "files/RUN.BVH", dir.path() / "elsewhere/deep/outside.bvh");
  fs::create_symlink(dir.path() / "elsewhere/deep/outside.bvh", dir.path() / "files/link.bvh");
  fs::create_directory_symlink(dir.path() / "elsewhere/deep", dir.path() / "files/linked_folder");
  // The output folder inside the input folder, converted twice.
  const std::string out = dir.file("files/out");
  for (int pass = 0; pass < 2; ++pass) {
    const Result convert =
        run("convert --data " + dir.file("files") + " --out " + out + " --formats glb --jobs 1");
    INFO(convert.output);
    CHECK(convert.status == 1);  // the failures make the exit status 1
    CHECK_THAT(convert.output, Catch::Contains("walk.bvh") && Catch::Contains("walk.json") &&
                                   Catch::Contains("same files"));
    CHECK_THAT(convert.output, Catch::Contains("link.bvh") && Catch::Contains("symbolic link"));
    CHECK(convert.output.find("outside.bvh") == std::string::npos);
  }
  CHECK(fs::exists(dir.path() / "files/out/RUN.glb"));  // .BVH is a BVH
  CHECK(!fs::exists(dir.path() / "files/out/walk.glb"));
  CHECK(!fs::exists(dir.path() / "files/out/out"));  // its own outputs were not converted
  CHECK(!fs::exists(dir.path() / "elsewhere/deep/outside.glb"));
  for (const auto& entry : fs::recursive_directory_iterator(dir.path() / "elsewhere"))
    CHECK((entry.path().filename() == "deep" || entry.path().filename() == "outside.bvh"));

  // SBU layout with a symlinked set folder: skipped, nothing next to the link's target.
  fs::create_directories(dir.path() / "sbu_elsewhere");
  fs::rename(dir.path() / "sbu/s01s02", dir.path() / "sbu_elsewhere/s01s02");
  fs::create_directory_symlink(dir.path() / "sbu_elsewhere/s01s02", dir.path() / "sbu/s01s02");
  const Result sbu = run("convert --data " + dir.file("sbu") + " --out " + dir.file("sbu_out") +
                         " --formats glb --jobs 1");
  INFO(sbu.output);
  CHECK_THAT(sbu.output, Catch::Contains("symbolic link"));
  CHECK(!fs::exists(dir.path() / "sbu_out/s01s02"));
  CHECK(!fs::exists(dir.path() / "sbu_elsewhere/s01s02/03/001.glb"));
}

namespace {
// Starts the binary with arguments (no shell), output discarded; returns its pid.
pid_t spawn(const std::vector<std::string>& arguments) {
  std::fflush(stdout);  // or the child would print the parent's buffered output again
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    std::vector<char*> argv{const_cast<char*>(REACTGAN_BINARY)};
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(REACTGAN_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

// Waits (on the file, not on a clock) until path exists and differs from `before`, or the
// process has ended; then kills it with SIGKILL. Returns false when it had already ended.
bool kill_after_checkpoint(pid_t pid, const std::string& path, const std::string& before) {
  while (true) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    if (std::filesystem::exists(path) && file_bytes(path) != before) break;
    usleep(2000);
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return true;
}
}  // namespace

TEST_CASE("training killed with SIGKILL at several points resumes to the uninterrupted weights",
          "[cli][training][hostile]") {
  TempDir dir;
  const std::vector<std::string> common = {
      "train",      "--preset", "tiny", "--per-class",        "1", "--classes",
      "kick,punch", "--epochs", "8",    "--checkpoint-every", "1"};
  auto with = [&](std::vector<std::string> extra, const std::string& out) {
    std::vector<std::string> arguments = common;
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    arguments.push_back("--out");
    arguments.push_back(out);
    return arguments;
  };
  const std::string reference = dir.file("reference"), killed = dir.file("killed");
  int status = 0;
  waitpid(spawn(with({}, reference)), &status, 0);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);

  // Killed right after its first checkpoint, then after each of two later ones.
  const std::string checkpoint = killed + "/checkpoint.pt";
  int kills = 0;
  kills += kill_after_checkpoint(spawn(with({}, killed)), checkpoint, "");
  for (int resumed = 0; resumed < 2; ++resumed)
    kills += kill_after_checkpoint(spawn(with({"--resume"}, killed)), checkpoint,
                                   file_bytes(checkpoint));
  CHECK(kills >= 2);
  waitpid(spawn(with({"--resume"}, killed)), &status, 0);
  REQUIRE(WEXITSTATUS(status) == 0);
  CHECK(file_bytes(killed + "/generator.safetensors") ==
        file_bytes(reference + "/generator.safetensors"));
  // The temporaries a kill leaves mid-write are cleared by the next write of the file.
  for (const auto& entry : std::filesystem::directory_iterator(killed))
    CHECK(entry.path().filename().string().find(".reactgan-tmp") == std::string::npos);
}

TEST_CASE("a long clip reacts in windows that join without a jump, B keeping its body",
          "[cli][condition]") {
  using namespace reactgan;
  TempDir dir;
  SynthOptions options;
  const Interaction clip = synthesise_interaction(options, "s01s02", 5, 0);
  // 600 frames (five of react's 128-frame windows): the clip played forwards and backwards.
  Interaction long_clip = clip;
  long_clip.a = Motion(600, 15, clip.a.fps);
  long_clip.b = Motion(600, 15, clip.b.fps);
  for (int f = 0; f < 600; ++f) {
    const int cycle = f % (2 * clip.a.frames - 2);
    const int source = cycle < clip.a.frames ? cycle : 2 * clip.a.frames - 2 - cycle;
    for (int j = 0; j < 15; ++j) {
      long_clip.a.at(f, j) = clip.a.at(source, j);
      long_clip.b.at(f, j) = clip.b.at(source, j);
    }
  }
  write_interaction_json(dir.file("long.json"), long_clip);
  const Result react =
      run("react --input " + dir.file("long.json") + " --out " + dir.file("b.json"));
  INFO(react.output);
  REQUIRE(react.status == 0);
  const Motion b = read_interaction_json(dir.file("b.json"), 15.0f).b;
  REQUIRE(b.frames == 600);
  const std::vector<float> own = bone_lengths_at(long_clip.b, 0);
  float inner = 0, boundary = 0;
  for (int f = 0; f + 1 < b.frames; ++f) {
    const float step = (pelvis(b, f + 1) - pelvis(b, f)).norm();
    ((f + 1) % 128 == 0 ? boundary : inner) = std::max((f + 1) % 128 == 0 ? boundary : inner, step);
    for (size_t i = 0; i < own.size(); ++i)
      CHECK(std::abs(bone_lengths_at(b, f)[i] - own[i]) < 1e-3f);
  }
  INFO("largest step inside a window " << inner << " m, across a boundary " << boundary << " m");
  CHECK(boundary <= 2 * inner + 0.01f);
}

TEST_CASE("react --samples K --seed S writes K different reactions, the same for the same seed",
          "[cli][sampler]") {
  using namespace reactgan;
  TempDir dir;
  const std::string model = dir.file("model"), plain = dir.file("plain");
  const Result train =
      run("train --preset tiny --epochs 2 --per-class 1 --classes shake,punch "
          "--noise 4 --out " +
          model);
  INFO(train.output);
  REQUIRE(train.status == 0);
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 2 --classes shake").status == 0);
  const std::string input = dir.file("d/s01s02/05/001/skeleton_pos.txt");
  auto react = [&](const std::string& extra, const std::string& out) {
    const Result result =
        run("react --model " + model + " --input " + input + " --out " + out + " " + extra);
    INFO(result.output);
    REQUIRE(result.status == 0);
  };
  auto b_of = [&](const std::string& path) { return read_sbu_file(path, 15.0f).b; };

  react("--samples 3 --seed 5", dir.file("s/r.txt"));
  react("--samples 3 --seed 5", dir.file("again/r.txt"));
  react("--samples 2 --seed 6", dir.file("other/r.txt"));
  react("", dir.file("typical.txt"));
  CHECK_FALSE(std::filesystem::exists(dir.file("s/r.txt")));  // only the numbered ones
  std::vector<Motion> samples;
  for (int k = 1; k <= 3; ++k) {
    const std::string name = "r_" + std::to_string(k) + ".txt";
    REQUIRE(std::filesystem::exists(dir.file("s/" + name)));
    samples.push_back(b_of(dir.file("s/" + name)));
    CHECK(samples.back().positions == b_of(dir.file("again/" + name)).positions);  // same seed
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("s/r_4.txt")));
  CHECK(average_frame_distance(samples[0], samples[1]) > 0);
  CHECK(average_frame_distance(samples[1], samples[2]) > 0);
  CHECK(average_frame_distance(samples[0], b_of(dir.file("other/r_1.txt"))) > 0);  // seed 6
  // The typical reaction (z = 0) is none of the samples.
  CHECK(average_frame_distance(samples[0], b_of(dir.file("typical.txt"))) > 0);

  // Other formats are numbered the same way, BVH keeping its _A/_B.
  react("--samples 2", dir.file("f/r.bvh"));
  for (const char* name : {"f/r_1_A.bvh", "f/r_1_B.bvh", "f/r_2_A.bvh", "f/r_2_B.bvh"})
    CHECK(std::filesystem::exists(dir.file(name)));

  // Batch react gives each input its K samples.
  const Result batch = run("react --model " + model + " --input " + dir.file("d") + " --out " +
                           dir.file("batch") + " --samples 2 --seed 5 --formats txt,glb");
  INFO(batch.output);
  REQUIRE(batch.status == 0);
  CHECK_THAT(batch.output, Catch::Contains("reacted to 42 of 42 sequences: 168 files"));
  for (const char* name :
       {"batch/s01s02/05/001_1.txt", "batch/s01s02/05/001_2.glb", "batch/s03s04/05/002_2.txt"})
    CHECK(std::filesystem::exists(dir.file(name)));
  // Batch sample k of an input is the single react's sample k.
  CHECK(b_of(dir.file("batch/s01s02/05/001_1.txt")).positions ==
        b_of(dir.file("again/r_1.txt")).positions);

  // eval scores the samples: best of K, APD, multimodality.
  const Result eval = run("eval --model " + model +
                          " --per-class 1 --classifier-epochs 1 --classifier-units 8 --samples 3 "
                          "--report " +
                          dir.file("r.json"));
  INFO(eval.output);
  REQUIRE(eval.status == 0);
  CHECK_THAT(eval.output, Catch::Contains("best of 3"));
  std::ifstream in(dir.file("r.json"));
  const nlohmann::json report = nlohmann::json::parse(in);
  CHECK(report["sampling"]["samples"] == 3);
  CHECK(report["sampling"]["afd_per_sample"].size() == 3);
  CHECK(report["sampling"]["apd"].get<double>() > 0);
  CHECK(report["sampling"]["afd_best_of_k"].get<double>() <=
        report["sampling"]["afd_mean"].get<double>());
  CHECK(report["mean"]["samples_per_input"] == 3);
  CHECK(report["mean"]["multimodality"].get<double>() > 0);

  // A model without a sampler refuses --samples before writing anything.
  REQUIRE(
      run("train --preset tiny --epochs 1 --per-class 1 --classes shake --out " + plain).status ==
      0);
  const Result refused = run("react --model " + plain + " --input " + input +
                             " --samples 2 --out " + dir.file("no/r.txt"));
  CHECK(refused.status == 1);
  CHECK_THAT(refused.output, Catch::Contains("no sampler") && Catch::Contains("--noise"));
  CHECK_FALSE(std::filesystem::exists(dir.file("no")));
}

TEST_CASE("a NaN or infinite number in any option is refused, naming the option",
          "[cli][hostile]") {
  TempDir dir;
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes shake").status == 0);
  const std::string input = dir.file("d/s01s02/05/001/skeleton_pos.txt");
  for (const std::string option :
       {"--contact-approach nan", "--contact-reach NaN", "--fps nan", "--max-turn -nan"}) {
    INFO(option);
    const Result result =
        run("react --input " + input + " --out " + dir.file("b.glb") + " --contacts " + option);
    CHECK(result.status == 1);  // as every user mistake: not CLI11's 105
    CHECK_THAT(result.output,
               Catch::Contains(option.substr(0, option.find(' '))) && Catch::Contains("finite"));
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("b.glb")));
  // The same in reactgan-train's commands.
  const Result train = run("train --out " + dir.file("m") + " --lr nan --epochs 1");
  CHECK(train.status != 0);
  CHECK_THAT(train.output, Catch::Contains("--lr") && Catch::Contains("finite"));
}

TEST_CASE("REACTGAN_CHECK_ARGS=1 checks a command line without doing its work", "[cli]") {
  TempDir dir;
  const Result checked = run_program("env REACTGAN_CHECK_ARGS=1 " + std::string(REACTGAN_BINARY),
                                     "synth --out " + dir.file("d") + " --per-class 1");
  CHECK(checked.status == 0);
  CHECK_FALSE(std::filesystem::exists(dir.file("d")));
  const Result wrong =
      run_program("env REACTGAN_CHECK_ARGS=1 " + std::string(REACTGAN_BINARY), "synth --no-such 1");
  CHECK(wrong.status != 0);
  const Result training = run_program("env REACTGAN_CHECK_ARGS=1 " + std::string(REACTGAN_BINARY),
                                      "train --out " + dir.file("m") + " --epochs 3");
  CHECK(training.status == 0);
  CHECK_FALSE(std::filesystem::exists(dir.file("m")));
  // The variety loss is a sampler's: without --noise it is refused, naming what to add.
  const Result variety = run_program("env REACTGAN_CHECK_ARGS=1 " + std::string(REACTGAN_BINARY),
                                     "train --out " + dir.file("m") + " --variety");
  CHECK(variety.status != 0);
  CHECK_THAT(variety.output, Catch::Contains("--variety") && Catch::Contains("--noise"));
  const Result still_pairs =
      run_program("env REACTGAN_CHECK_ARGS=1 " + std::string(REACTGAN_BINARY),
                  "train --out " + dir.file("m") + " --still-pairs 1.5");
  CHECK(still_pairs.status != 0);
  CHECK_THAT(still_pairs.output, Catch::Contains("--still-pairs"));
  // More samples per clip belong to the variety loss, and 9 is beyond what a step affords.
  for (const char* arguments :
       {" --noise 16 --variety-samples 4", " --noise 16 --variety --variety-samples 9"}) {
    const Result samples = run_program("env REACTGAN_CHECK_ARGS=1 " + std::string(REACTGAN_BINARY),
                                       "train --out " + dir.file("m") + arguments);
    INFO(arguments);
    CHECK(samples.status != 0);
    CHECK_THAT(samples.output, Catch::Contains("--variety-samples"));
  }
}

TEST_CASE("train --motion-gate is refused with the reason without a start or beyond the lookahead",
          "[cli]") {
  TempDir dir;
  const Result unconditioned = run("train --out " + dir.file("m") +
                                   " --epochs 1 --preset tiny --condition none --motion-gate 0");
  CHECK(unconditioned.status != 0);
  CHECK_THAT(unconditioned.output,
             Catch::Contains("--motion-gate") && Catch::Contains("--condition start"));
  const Result too_far =
      run("train --out " + dir.file("m") + " --epochs 1 --preset sbu_streaming --motion-gate 3");
  CHECK(too_far.status != 0);
  CHECK_THAT(too_far.output,
             Catch::Contains("--motion-gate 3") && Catch::Contains("2 frames ahead"));
  const Result both = run("train --out " + dir.file("m") +
                          " --epochs 1 --preset tiny --motion-gate 0 --no-motion-gate");
  CHECK(both.status != 0);
  CHECK_THAT(both.output, Catch::Contains("--no-motion-gate"));
  CHECK_FALSE(std::filesystem::exists(dir.file("m/generator.safetensors")));
}

TEST_CASE("train --timing-of pose and --timing-classes choose what the timing term shapes",
          "[cli]") {
  TempDir dir;
  // Shaking hands only, the term on kicks and punches: it trains, shaping no clip.
  const nlohmann::json config = tiny_trained_config(
      "--losses adv,dm,skl,con,l1,articulation,reach,timing --timing-weight 5 --timing-of pose "
      "--timing-classes kick,punch",
      dir.file("m"));
  CHECK(config["timing_loss"] == true);
  CHECK(config["timing_weight"] == 5.0);
  CHECK(config["timing_about_torso"] == true);
  CHECK(config["timing_classes"] == std::vector<int>{3, 8});  // SBU's ids of kick and punch
  // The default trains with the term, at weight 5 on B's pose about its torso; the paper's
  // mode without it.
  for (const bool paper : {false, true}) {
    INFO((paper ? "--paper" : "the default"));
    const nlohmann::json trained_config =
        tiny_trained_config(paper ? "--paper" : "", dir.file(paper ? "paper" : "default"));
    CHECK(trained_config["timing_loss"] == !paper);
    CHECK(trained_config["timing_weight"] == (paper ? 1.0 : 5.0));
    CHECK(trained_config["timing_about_torso"] == !paper);
  }
  // Without the term there is nothing to shape, and an unknown curve or class is refused by
  // name.
  for (const std::string& options :
       {std::string("--losses adv,dm,skl,con,l1 --timing-of pose"),
        std::string("--losses adv,dm,skl,con,l1 --timing-classes kick"),
        std::string("--losses adv,l1,timing --timing-of feet"),
        std::string("--losses adv,l1,timing --timing-classes kick,dance")}) {
    const Result refused =
        run("train --out " + dir.file("x") + " --epochs 1 --preset tiny " + options);
    INFO(options);
    CHECK(refused.status != 0);
    const std::string option =
        options.find("timing-of") != std::string::npos ? "--timing-of" : "--timing-classes";
    CHECK_THAT(refused.output, Catch::Contains(option));
    if (options.find(",timing") == std::string::npos)
      CHECK_THAT(refused.output, Catch::Contains("add timing to --losses"));
    if (options.find("dance") != std::string::npos)
      CHECK_THAT(refused.output, Catch::Contains("'dance'"));
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("x/generator.safetensors")));
}

TEST_CASE("train --peak-classes chooses the clips of the peak speed term", "[cli]") {
  TempDir dir;
  const nlohmann::json config = tiny_trained_config(
      "--losses adv,dm,skl,con,l1,peak --peak-weight 3 --peak-classes kick,push,punch",
      dir.file("m"));
  CHECK(config["peak_speed_loss"] == true);
  CHECK(config["peak_speed_weight"] == 3.0);
  CHECK(config["peak_classes"] == std::vector<int>{3, 4, 8});  // SBU's ids
  for (const std::string& options :
       {std::string("--losses adv,dm,skl,con,l1 --peak-classes kick"),
        std::string("--losses adv,l1,peak --peak-classes kick,dance")}) {
    const Result refused =
        run("train --out " + dir.file("x") + " --epochs 1 --preset tiny " + options);
    INFO(options);
    CHECK(refused.status != 0);
    CHECK_THAT(refused.output, Catch::Contains("--peak-classes"));
    CHECK_THAT(refused.output, Catch::Contains(options.find("dance") != std::string::npos
                                                   ? "'dance'"
                                                   : "add peak to --losses"));
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("x/generator.safetensors")));
}

TEST_CASE(
    "train --roles says who is A and mirrors by default with the hand reach's contact from 5 "
    "cm; eval scores a model on the roles it learnt",
    "[cli]") {
  TempDir dir;
  const nlohmann::json defaults = tiny_trained_config("", dir.file("m"));
  CHECK(defaults["roles"] == "actor-first");
  CHECK(defaults["both_ways"] == true);
  CHECK(defaults["mirror"] == true);
  CHECK(defaults["hand_reach_start_contact"] == Approx(0.05));
  const nlohmann::json paper_config = tiny_trained_config("--paper", dir.file("p"));
  CHECK(paper_config["roles"] == "recorded");
  CHECK(paper_config["mirror"] == false);
  const nlohmann::json recorded =
      tiny_trained_config("--roles recorded --both-ways --no-mirror", dir.file("r"));
  CHECK(recorded["roles"] == "recorded");
  CHECK(recorded["both_ways"] == true);
  CHECK(recorded["mirror"] == false);
  CHECK(tiny_trained_config("--paper --both-ways", dir.file("q"))["both_ways"] == false);
  const Result refused = run("train --out " + dir.file("x") + " --epochs 1 --roles actor");
  CHECK(refused.status != 0);
  CHECK_THAT(refused.output, Catch::Contains("--roles"));
  CHECK_FALSE(std::filesystem::exists(dir.file("x")));
  const std::string eval = "eval --per-class 1 --classes shake --classifier-epochs 1 --model ";
  const Result own = run(eval + dir.file("m"));
  REQUIRE(own.status == 0);
  CHECK_THAT(own.output, Catch::Contains("each strike's actor as A"));
  const Result told = run(eval + dir.file("m") + " --roles recorded");
  REQUIRE(told.status == 0);
  CHECK_THAT(told.output, !Catch::Contains("each strike's actor as A"));
  const Result paper = run(eval + dir.file("p"));
  REQUIRE(paper.status == 0);
  CHECK_THAT(paper.output, !Catch::Contains("each strike's actor as A"));
  // A resumed run reads the data as the run it continues did, not as today's default.
  for (const auto& [model, actor_first] : {std::pair{"r", false}, std::pair{"m", true}}) {
    const Result resumed =
        run("train --preset tiny --epochs 2 --per-class 1 --classes shake "
            "--resume --out " +
            dir.file(model));
    INFO(model << ": " << resumed.output);
    REQUIRE(resumed.status == 0);
    CHECK(Catch::Contains("each strike's actor as A").match(resumed.output) == actor_first);
  }
}

TEST_CASE("react --roles actor-first answers the striker of an SBU file alone or in a batch",
          "[cli]") {
  using namespace reactgan;
  TempDir dir;
  SynthOptions kicks;
  kicks.sequences_per_class = 1;
  kicks.classes = {3};
  const Interaction kick = synthesise_interaction(kicks, "s01s02", 3, 0);
  // The same kick with its second skeleton kicking, as 55 of SBU's 119 strikes are.
  Interaction turned = kick;
  swap_people(turned);
  const std::string input = dir.file("d/s02s01/03/001/skeleton_pos.txt");
  std::filesystem::create_directories(dir.file("d/s02s01/03/001"));
  write_sbu_file(input, turned);
  auto max_difference = [](const Motion& x, const Motion& y) {
    REQUIRE(x.positions.size() == y.positions.size());
    float most = 0;
    for (size_t i = 0; i < x.positions.size(); ++i)
      most = std::max(most, std::abs(x.positions[i] - y.positions[i]));
    return most;
  };
  const Result actor_first =
      run("react --roles actor-first --input " + input + " --out " + dir.file("af.txt"));
  INFO(actor_first.output);
  REQUIRE(actor_first.status == 0);
  CHECK_THAT(actor_first.output, Catch::Contains("second skeleton: it strikes"));
  CHECK(max_difference(read_sbu_file(dir.file("af.txt"), 15.0f).a, kick.a) < 1e-3f);
  const Result recorded = run("react --input " + input + " --out " + dir.file("r.txt"));
  REQUIRE(recorded.status == 0);
  CHECK_THAT(recorded.output, !Catch::Contains("second skeleton"));
  CHECK(max_difference(read_sbu_file(dir.file("r.txt"), 15.0f).a, turned.a) < 1e-3f);
  const Result batch = run("react --roles actor-first --input " + dir.file("d") + " --out " +
                           dir.file("batch") + " --formats txt");
  INFO(batch.output);
  REQUIRE(batch.status == 0);
  CHECK(max_difference(read_sbu_file(dir.file("batch/s02s01/03/001.txt"), 15.0f).a, kick.a) <
        1e-3f);
  CHECK(run("react --roles victim-first --input " + input + " --out " + dir.file("x.txt")).status !=
        0);
  CHECK_FALSE(std::filesystem::exists(dir.file("x.txt")));
}

TEST_CASE("train --hand-reach, --path-gate, --return-gate, --structure-lr, each needs the gate",
          "[cli]") {
  TempDir dir;
  const nlohmann::json config = tiny_trained_config(
      "--hand-reach --path-gate --return-gate --structure-lr 0.02", dir.file("m"));
  CHECK(config["hand_reach"] == true);
  CHECK(config["motion_gate"] == true);
  CHECK(config["structure_learning_rate"] == Approx(0.02));
  CHECK(config["path_gate"] == true);
  CHECK(config["return_gate"] == true);
  const nlohmann::json by_default = tiny_trained_config("", dir.file("default"));
  CHECK(by_default["path_gate"] == true);
  CHECK(by_default["hand_reach"] == true);
  CHECK(by_default["return_gate"] == false);  // opt-in
  const nlohmann::json ungated =
      tiny_trained_config("--no-path-gate --no-hand-reach", dir.file("ungated"));
  CHECK(ungated["path_gate"] == false);
  CHECK(ungated["hand_reach"] == false);
  CHECK(ungated["return_gate"] == false);
  CHECK(ungated["motion_gate"] == true);
  for (const std::string& gate : {std::string("path-gate"), std::string("hand-reach")}) {
    const Result both = run("train --out " + dir.file("x") + " --epochs 1 --preset tiny --" + gate +
                            " --no-" + gate);
    CHECK(both.status != 0);
    CHECK_THAT(both.output, Catch::Contains("--no-" + gate));
  }
  for (const std::string& options :
       {std::string("--paper"), std::string("--no-motion-gate"), std::string("--condition none")}) {
    for (const std::string& companion :
         {std::string("--hand-reach"), std::string("--path-gate"), std::string("--return-gate")}) {
      const Result refused = run("train --out " + dir.file("x") + " --epochs 1 --preset tiny " +
                                 companion + " " + options);
      INFO(companion << " " << options);
      CHECK(refused.status != 0);
      CHECK_THAT(refused.output, Catch::Contains(companion));
    }
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("x/generator.safetensors")));
}

TEST_CASE(
    "train --fold 0 trains on every clip, --validation-every 0 on its validation clips too - eval "
    "then says no test set",
    "[cli]") {
  TempDir dir;
  const Result trained =
      run("train --out " + dir.file("m") + " --fold 0 --epochs 1 --preset tiny --threads 1");
  INFO(trained.output);
  REQUIRE(trained.status == 0);
  CHECK_THAT(trained.output, Catch::Contains("every clip trains, none held out"));
  CHECK(std::filesystem::exists(dir.file("m/generator.safetensors")));
  const Result evaluated = run("eval --model " + dir.file("m") + " --fold 0");
  CHECK(evaluated.status == 1);
  CHECK_THAT(evaluated.output, Catch::Contains("held-out sequences"));
  // --validation-every 0: the validation clips train too, the epoch chosen by training L1.
  const Result all = run("train --out " + dir.file("all") +
                         " --fold 0 --validation-every 0 --epochs 1 --preset tiny --threads 1");
  INFO(all.output);
  REQUIRE(all.status == 0);
  CHECK_THAT(all.output, Catch::Contains(" 0 validation") &&
                             Catch::Contains("training L1 (no validation sequences)"));
  const Result none = run("train --out " + dir.file("none") + " --fold 0 --validation-every 1");
  CHECK(none.status != 0);
  CHECK_THAT(none.output,
             Catch::Contains("--validation-every") && Catch::Contains("nothing to train"));
  CHECK_FALSE(std::filesystem::exists(dir.file("none")));
}

TEST_CASE("a FIFO as a .csv, .json or .bvh input, as --start, the weights or a map is refused",
          "[cli][hostile]") {
  TempDir dir;
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes kick").status == 0);
  const std::string input = dir.file("d/s01s02/03/001/skeleton_pos.txt");
  for (const char* name : {"a.csv", "a.json", "a.bvh", "model/generator.safetensors", "map.json"}) {
    std::filesystem::create_directories(std::filesystem::path(dir.file(name)).parent_path());
    REQUIRE(mkfifo(dir.file(name).c_str(), 0600) == 0);
  }
  // Nothing ever writes to these FIFOs: a reader that opened one would block forever.
  for (const std::string& arguments :
       {"react --input " + dir.file("a.csv"), "react --input " + dir.file("a.json"),
        "react --input " + dir.file("a.bvh"),
        "react --input " + input + " --start " + dir.file("a.csv"),
        "react --input " + input + " --model " + dir.file("model"),
        "export --input " + input + " --rig " + input + " --map " + dir.file("map.json")}) {
    INFO(arguments);
    const Result result = run(arguments + " --out " + dir.file("b.glb"));
    CHECK(result.status == 1);
    CHECK_THAT(result.output, Catch::Contains("not a regular file"));
  }
}

TEST_CASE(
    "outputs never replace the inputs, never pass through a link inside --out, and "
    "never replace a device",
    "[cli][hostile]") {
  TempDir dir;
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes kick").status == 0);
  const std::string clip = dir.file("d/s01s02/03/001/skeleton_pos.txt");
  const std::string original = file_bytes(clip);
  // --out onto the input folder (however spelled): refused before anything is written.
  for (const std::string& arguments :
       {"react --input " + dir.file("d") + " --out " + dir.file("d"),
        "react --input " + dir.file("d") + " --out " + dir.file("d/s01s02/.."),
        "convert --data " + dir.file("d") + " --out " + dir.file("d") + "/"}) {
    INFO(arguments);
    const Result result = run(arguments);
    CHECK(result.status == 1);
    CHECK_THAT(result.output, Catch::Contains("is the input folder"));
  }
  CHECK(file_bytes(clip) == original);
  // One file onto itself (react and export), or its own BVH pair: refused, the input intact.
  REQUIRE(run("export --input " + clip + " --out " + dir.file("take.bvh")).status == 0);
  const std::string take = dir.file("take_A.bvh"), take_bytes = file_bytes(take);
  std::filesystem::copy_file(clip, dir.file("clip.txt"));
  for (const std::string& arguments :
       {"react --input " + dir.file("clip.txt") + " --out " + dir.file("clip.txt"),
        "export --input " + take + " --out " + dir.file("take.bvh")}) {  // take_A.bvh again
    INFO(arguments);
    const Result result = run(arguments);
    CHECK(result.status == 1);
    CHECK_THAT(result.output, Catch::Contains("is the file the motion was read from"));
  }
  CHECK(file_bytes(dir.file("clip.txt")) == original);
  CHECK(file_bytes(take) == take_bytes);
  // A link inside --out is not written through: that job fails, the others are written.
  std::filesystem::create_directories(dir.file("out"));
  std::filesystem::create_directories(dir.file("elsewhere"));
  std::filesystem::create_directory_symlink(dir.file("elsewhere"), dir.file("out/s01s02"));
  const Result linked = run("react --input " + dir.file("d") + " --out " + dir.file("out"));
  INFO(linked.output);
  CHECK(linked.status == 1);
  CHECK_THAT(linked.output, Catch::Contains("is a symbolic link inside --out"));
  CHECK(std::filesystem::is_empty(dir.file("elsewhere")));
  CHECK(std::filesystem::exists(dir.file("out/s02s03/03/001.txt")));
  // A link loop inside an input folder is passed over, not an internal error.
  std::filesystem::create_directory_symlink("loop", dir.file("d/s01s02/loop"));
  const Result loop = run("react --input " + dir.file("d") + " --out " + dir.file("out2"));
  CHECK(loop.status == 0);
  CHECK(loop.output.find("internal error") == std::string::npos);
  // A map written onto a FIFO (as onto a device node): refused, the FIFO left as it was.
  REQUIRE(mkfifo(dir.file("map.json").c_str(), 0600) == 0);
  const Result map = run("rig " + dir.file("take_B.bvh") + " --write-map " + dir.file("map.json"));
  CHECK(map.status == 1);
  CHECK_THAT(map.output, Catch::Contains("not a regular file"));
  CHECK(std::filesystem::is_fifo(dir.file("map.json")));
  // train --out into a folder of the user's own files: refused, the files untouched.
  std::filesystem::create_directories(dir.file("mine"));
  std::ofstream(dir.file("mine/config.json")) << "my own settings";
  std::ofstream(dir.file("mine/notes.txt")) << "my notes";
  const Result train =
      run("train --preset tiny --epochs 1 --per-class 1 --classes kick --out " + dir.file("mine"));
  CHECK(train.status == 1);
  CHECK_THAT(train.output,
             Catch::Contains("holds notes.txt") && Catch::Contains("not part of a reactgan model"));
  CHECK(file_bytes(dir.file("mine/config.json")) == "my own settings");
  CHECK(run("train --preset tiny --epochs 1 --per-class 1 --classes kick --force --out " +
            dir.file("mine"))
            .status == 0);
  CHECK(file_bytes(dir.file("mine/notes.txt")) == "my notes");
  // A checkpoint with a flipped byte, or a FIFO in its place: named, never an internal error.
  std::string checkpoint = file_bytes(dir.file("mine/checkpoint.pt"));
  REQUIRE(checkpoint.size() > 100);
  checkpoint[0] ^= 0x5a;
  std::ofstream(dir.file("mine/checkpoint.pt"), std::ios::binary | std::ios::trunc) << checkpoint;
  const Result flipped = run("train --resume --epochs 2 --out " + dir.file("mine"));
  CHECK(flipped.status == 1);
  CHECK_THAT(flipped.output, Catch::Contains("checkpoint.pt") && Catch::Contains("cannot resume"));
  CHECK(flipped.output.find("internal error") == std::string::npos);
  std::filesystem::remove(dir.file("mine/checkpoint.pt"));
  REQUIRE(mkfifo(dir.file("mine/checkpoint.pt").c_str(), 0600) == 0);
  const Result fifo = run("train --resume --epochs 2 --out " + dir.file("mine"));
  CHECK(fifo.status == 1);
  CHECK_THAT(fifo.output,
             Catch::Contains("checkpoint.pt") && Catch::Contains("not a regular file"));
  // Named joints 1e30 m away: refused like the 15-joint readers' 100 km.
  const reactgan::Interaction standing =
      reactgan::read_sbu_file(dir.file("d/s01s02/03/001/skeleton_pos.txt"), 15.0f);
  nlohmann::json frame = nlohmann::json::array();
  for (int j = 0; j < 15; ++j)
    frame.push_back({standing.a.at(0, j).x(), standing.a.at(0, j).y(), standing.a.at(0, j).z()});
  nlohmann::json far_frame = frame;
  far_frame[5][1] = 1e30;  // the left hand
  std::ofstream(dir.file("far.json")) << nlohmann::json{
      {"fps", 15},
      {"joint_names", reactgan::sbu_skeleton().joint_names},
      {"frames", {frame, far_frame}}}.dump();
  const Result far = run("react --input " + dir.file("far.json") + " --out " + dir.file("f.txt"));
  CHECK(far.status == 1);
  CHECK_THAT(far.output, Catch::Contains("far.json") && Catch::Contains("within 100 km"));
  // A file name holding an escape sequence reaches the terminal defused.
  const Result escaped =
      run("react --input '" + dir.file("bad\x1b[31mname.csv") + "' --out " + dir.file("e.txt"));
  CHECK(escaped.status == 1);
  CHECK(escaped.output.find('\x1b') == std::string::npos);
  CHECK_THAT(escaped.output, Catch::Contains("bad?[31mname.csv"));
}

TEST_CASE("a folder with SBU sets and loose motions beside them reacts to both", "[cli]") {
  TempDir dir;
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 1 --classes kick").status == 0);
  REQUIRE(run("export --input " + dir.file("d/s01s02/03/001/skeleton_pos.txt") + " --out " +
              dir.file("take.bvh"))
              .status == 0);
  std::filesystem::create_directories(dir.file("d/mocap"));
  std::filesystem::copy_file(dir.file("take_A.bvh"), dir.file("d/walk.bvh"));
  std::filesystem::copy_file(dir.file("take_A.bvh"), dir.file("d/mocap/run.bvh"));
  const Result reacted = run("react --input " + dir.file("d") + " --out " + dir.file("out"));
  INFO(reacted.output);
  CHECK(reacted.status == 0);
  CHECK_THAT(reacted.output, Catch::Contains("reacted to 23 of 23 sequences"));
  CHECK(std::filesystem::exists(dir.file("out/walk.txt")));
  CHECK(std::filesystem::exists(dir.file("out/mocap/run.txt")));
  CHECK(std::filesystem::exists(dir.file("out/s01s02/03/001.txt")));
}

TEST_CASE("a batch asking for more threads than the machine can start still does every input",
          "[cli][hostile]") {
  TempDir dir;
  REQUIRE(run("synth --out " + dir.file("d") + " --per-class 30 --classes kick").status == 0);
  // 630 sequences on --jobs 600 in 4 GB of address space: 600 thread stacks of 8 MB do not
  // fit, so creating them fails part way; that was an abort with 616 of 5,000 written.
  const Result converted = run_program(std::string("ulimit -v 4000000; ") + REACTGAN_BINARY,
                                       "convert --data " + dir.file("d") + " --out " +
                                           dir.file("out") + " --formats bvh --jobs 600");
  INFO(converted.output.substr(0, 2000));
  CHECK(converted.status == 0);
  CHECK_THAT(converted.output, Catch::Contains("converted 630 of 630 sequences"));
}
