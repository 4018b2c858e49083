// reactgan react: B's reaction to A's motion, with a trained model.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/character_files.h"
#include "cli/commands.h"
#include "cli/input_errors.h"
#include "core/body_size.h"
#include "core/error.h"
#include "core/normalisation.h"
#include "datasets/motion_io.h"
#include "datasets/sbu_writer.h"
#include "exporters/attention_map.h"
#include "exporters/exr.h"
#include "runtime/runtime_generator.h"

namespace reactgan::cli {

namespace {
namespace fs = std::filesystem;

// The shipped model: $REACTGAN_MODEL; else models/sbu-fold1 in the working folder, beside
// an installed binary (BIN/../share/reactgan/models), in the repository the binary was
// built in (BIN/../../models, for build/bin), or where the source tree was at build time.
std::string default_model_dir() {
  if (const char* chosen = std::getenv("REACTGAN_MODEL"); chosen && *chosen) return chosen;
  std::error_code error;
  const fs::path binary_dir = fs::read_symlink("/proc/self/exe", error).parent_path();
  std::vector<fs::path> places = {fs::path("models")};
  if (!error)
    places.insert(places.end(), {binary_dir / ".." / "share" / "reactgan" / "models",
                                 binary_dir / ".." / ".." / "models"});
  places.push_back(fs::path(REACTGAN_SOURCE_DIR) / "models");
  for (const fs::path& place : places)
    if (fs::exists(place / "sbu-fold1" / "generator.safetensors"))
      return (place / "sbu-fold1").lexically_normal().string();
  return (places.back() / "sbu-fold1").string();
}

// The frame rate the model was trained at, from its config.json (15, SBU's, without one).
float model_frame_rate(const std::string& model_dir) {
  std::ifstream in(fs::path(model_dir) / "config.json");
  if (!in) return 15.0f;
  try {
    const nlohmann::json config = nlohmann::json::parse(in);
    const float fps = config.value("fps", 15.0f);
    if (!plausible_frame_rate(fps))
      throw InputError((fs::path(model_dir) / "config.json").string() +
                       ": 'fps' must be from 0.1 to 10000");
    return fps;
  } catch (const nlohmann::json::exception& error) {
    throw InputError((fs::path(model_dir) / "config.json").string() + ": not valid JSON (" +
                     error.what() + ")");
  }
}

// B's start state in world space (one frame), or an empty motion for none: --start FILE's
// B (or its only character), else the input's own recorded B unless --no-start.
Motion start_state(const std::string& start_file, bool no_start, const Interaction& input,
                   float fps) {
  if (!start_file.empty()) {
    const Interaction source = read_any_input(start_file, fps);
    const Motion& character = source.b.empty() ? source.a : source.b;
    if (character.empty()) throw InputError(start_file + ": no frames to take B's start from");
    return character.slice(0, 1);
  }
  if (no_start || input.b.empty()) return Motion();
  return input.b.slice(0, 1);
}

// Long clips react in windows, each started where B ended in the one before: the model was
// trained on clips of up to 46 frames, and attention over a whole long clip costs
// frames^2 (a 30,000-frame clip took minutes). Each window is normalised on its own first
// frame of A, as the model expects. a and start: the whole clip's normalised frame.
constexpr int kReactWindow = 128;
Motion react_in_windows(const runtime::RuntimeGenerator& model, const Motion& a,
                        const Motion& start) {
  Motion b(a.frames, a.joints, a.fps);
  Motion from = start;  // B's state entering the window (empty: the model's default)
  for (int begin = 0; begin < a.frames; begin += kReactWindow) {
    const int count = std::min(kReactWindow, a.frames - begin);
    const Motion window = a.slice(begin, count);
    const NormalisingTransform local = normalising_transform(window);
    const Motion local_start = from.empty() ? Motion() : apply_transform(local, from);
    Motion piece(count, a.joints, a.fps);
    piece.positions = model.forward(apply_transform(local, window).positions.data(), count, nullptr,
                                    local_start.empty() ? nullptr : local_start.positions.data());
    piece = invert_transform(local, piece);
    std::copy(piece.positions.begin(), piece.positions.end(),
              b.positions.begin() + static_cast<size_t>(begin) * a.joints * 3);
    from = piece.slice(count - 1, 1);
  }
  return b;
}

}  // namespace

void add_react_command(CLI::App& app) {
  struct Options {
    std::string model = default_model_dir();
    std::string input, out, attention, start;
    float fps = 15.0f;
    bool truth = false, no_start = false;
    ExportOptions exporting;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("react", "Synthesise B's reaction to A's motion with a trained model");
  command
      ->add_option("--model", options->model,
                   "model folder (default: the shipped start-conditioned SBU fold-1 model; the "
                   "paper's is models/sbu-fold1-paper)")
      ->capture_default_str();
  command
      ->add_option("--input", options->input,
                   "A's motion: SBU skeleton_pos.txt, .csv or .json of 15 joints (metres), or .bvh")
      ->required();
  command
      ->add_option("--out", options->out,
                   "where to write A and B: .txt (SBU layout), .json, .glb/.gltf (both, rigged "
                   "by IK), .bvh (FILE_A.bvh and FILE_B.bvh) or .exr (joint textures)")
      ->required();
  command->add_option("--attention", options->attention,
                      "also write the attention map as FILE.csv, FILE.png and FILE.exr (float)");
  command->add_option("--start", options->start,
                      "B's start state: the first frame of B (or of the only character) in any "
                      "file --input takes; default: the input's own B, when it has one");
  command->add_flag("--no-start", options->no_start,
                    "ignore the input's recorded B: the model places B by itself");
  command->add_flag("--truth", options->truth,
                    "glTF: also show the input's recorded B (when it has one) in green");
  add_export_options(*command, options->exporting);
  command->add_option("--fps", options->fps, "frame rate of inputs that do not state one")
      ->check(CLI::Range(0.1f, 10000.0f))
      ->capture_default_str();
  command->callback([options] {
    load_export_rig(options->exporting);
    const std::string out_ext = lowercase_extension(options->out);
    if (out_ext != ".txt" && out_ext != ".json" && !is_character_format(options->out))
      throw InputError(options->out + ": unknown output format '" + out_ext +
                       "'; use .txt (SBU), .json, .glb, .gltf, .bvh or .exr");
    // The Eigen runtime: no LibTorch is needed to react (it matches LibTorch to 1e-5 m).
    const fs::path weights = fs::path(options->model) / "generator.safetensors";
    if (!fs::exists(weights))
      throw InputError(weights.string() + ": no generator weights; train a model into " +
                       options->model + " first");
    const runtime::RuntimeGenerator model = runtime::RuntimeGenerator::load(weights.string());
    if (!options->attention.empty() && model.shape().generator != "part_attentive")
      throw InputError("--attention: this model's generator (" + model.shape().generator +
                       ") has no attention");
    naming_input(options->input, [&] {
      Interaction interaction = read_any_input(options->input, options->fps);
      const Motion recorded_b = interaction.b;
      if (options->truth) {
        if (recorded_b.empty())
          throw InputError("--truth: " + options->input + " has no recorded B to show");
        options->exporting.ground_truth = &recorded_b;
      }
      if (interaction.a.joints != model.shape().joints)
        throw InputError(options->input + ": the model expects " +
                         std::to_string(model.shape().joints) + " joints");
      const NormalisingTransform transform = normalising_transform(interaction.a);
      const Motion a = apply_transform(transform, interaction.a);
      const Motion start_world =
          start_state(options->start, options->no_start, interaction, options->fps);
      if (!start_world.empty() && start_world.joints != model.shape().joints)
        throw InputError((options->start.empty() ? options->input : options->start) +
                         ": B's start state needs " + std::to_string(model.shape().joints) +
                         " joints");
      const Motion start = start_world.empty() ? Motion() : apply_transform(transform, start_world);
      if (model.shape().conditioned && start.empty())
        std::fprintf(stderr,
                     "no start state for B (the input has no B; give --start FILE): the model "
                     "places B where it learned B usually stands\n");
      if (!model.shape().conditioned && !options->start.empty())
        std::fprintf(stderr,
                     "--start: this model is not start-conditioned (condition none); it places B "
                     "by itself\n");
      // The model sees A at the frame rate it was trained at (SBU: 15 fps), so that a kick
      // takes as many frames as in training; B comes back at A's own rate and length.
      const float model_fps = model_frame_rate(options->model);
      const bool resample = std::abs(a.fps - model_fps) > 0.01f * model_fps;
      const Motion a_model = resample ? resample_motion(a, model_fps) : a;
      // The frames x frames attention map only when asked for: a long clip's would not fit.
      std::vector<float> attention;
      Motion b(a_model.frames, a_model.joints, a_model.fps);
      if (model.shape().conditioned && options->attention.empty() && a_model.frames > kReactWindow)
        b = react_in_windows(model, a_model, start);
      else
        b.positions = model.forward(a_model.positions.data(), a_model.frames,
                                    options->attention.empty() ? nullptr : &attention,
                                    start.empty() ? nullptr : start.positions.data());
      if (resample) {
        b = resample_motion(b, a.fps, a.frames);
        std::printf("resampled A from %g to the model's %g fps and B back\n", a.fps, model_fps);
      }
      // B starts as it stands and keeps its body: the start pose's bone lengths throughout.
      if (model.shape().conditioned && !start.empty()) b = from_start(b, start);
      interaction.b = invert_transform(transform, b);
      if (out_ext == ".txt")
        write_sbu_file(options->out, with_contacts(interaction, options->exporting));
      else if (out_ext == ".json")
        write_interaction_json(options->out, with_contacts(interaction, options->exporting));
      else
        for (const WrittenCharacter& file :
             write_character_files(interaction, options->out, options->exporting))
          std::printf("wrote %s: %s (IK error: mean %.1f mm)\n", file.path.c_str(),
                      file.character.c_str(), 1000 * file.mean_error_m);
      std::printf("reacted to %d frames of %s; wrote %s\n", interaction.a.frames,
                  options->input.c_str(), options->out.c_str());
      if (!options->attention.empty()) {
        fs::path base(options->attention);
        if (base.extension() == ".csv" || base.extension() == ".png" || base.extension() == ".exr")
          base.replace_extension();
        // At the model's frame rate: rows and columns are the frames the model saw.
        write_attention_csv(base.string() + ".csv", attention, a_model.frames);
        write_attention_png(base.string() + ".png", attention, a_model.frames);
        write_attention_exr(base.string() + ".exr", attention, a_model.frames);
        std::printf("attention map: %s.csv, %s.png, %s.exr\n", base.c_str(), base.c_str(),
                    base.c_str());
      }
    });
  });
}

}  // namespace reactgan::cli
