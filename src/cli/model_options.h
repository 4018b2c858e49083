#pragma once
// The model and training options of `train` (presets, ablations, loss weights).
#include <optional>
#include <string>
#include <vector>

#include "model/runtime/model_config.h"
#include "model/train/classifier.h"
#include "src/cli/data_options.h"

namespace CLI {
class App;
}

namespace reactgan::cli {

// The epochs train and crossval run by default, and the shipped models' (scripts/
// train_shipped_models.sh). On SBU's held-out people (leave-one-subject-out, three seeds)
// 150 score the AFD of 100 with B moving more, faster and sooner; 200 lost AFD
// (docs/evaluation.md).
inline constexpr int kDefaultEpochs = 150;

struct ModelOptions {
  std::string preset = "sbu";
  std::string generator = "part_attentive";
  // The paper's five and the pose about the torso: on SBU's leave-one-subject-out units,
  // 0.0625 -> 0.0621 (seed 1) and 0.0633 -> 0.0617 (seed 2), B's pose closer on every class.
  std::vector<std::string> losses = {"adv", "dm",           "skl",   "con",
                                     "l1",  "articulation", "reach", "timing"};
  std::string condition = "start", decode = "residual";
  bool paper = false;  // the paper's own mode: no start state, absolute poses, its five losses
  bool no_dm = false;
  float learning_rate = -1;           // < 0: the config's default
  float structure_learning_rate = 0;  // --structure-lr (0: --lr's)
  int batch_size = 32;
  bool windows = false;
  bool both_ways = true;                       // --both-ways (--no-both-ways)
  bool mirror = true;                          // --mirror (--no-mirror; off with --paper)
  bool discriminator_sees_a = false;           // --discriminator-a
  float encoder_motion_gain = -1;              // --motion-gain (-1: the config's default)
  bool decoder_sees_a = false;                 // --decoder-a (measured: no gain on SBU fold 1)
  int motion_gate_lead = -1;                   // --motion-gate LEAD (-1: the default, 0)
  bool no_motion_gate = false;                 // --no-motion-gate
  bool hand_reach = false;                     // --hand-reach
  bool path_gate = false;                      // --path-gate (the default with the motion gate)
  bool no_path_gate = false;                   // --no-path-gate
  bool no_hand_reach = false;                  // --no-hand-reach
  float hand_contact = -1;                     // --hand-contact METRES (-1: the config's)
  float hand_radius = -1;                      // --hand-radius METRES (-1: the config's)
  bool return_gate = false;                    // --return-gate
  std::string decoder_frame = "a";             // --decoder-frame
  std::vector<float> time_warps, body_scales;  // --time-warp, --body-scale: augmentation
  std::vector<float> b_turns;                  // --b-turn: augmentation, degrees
  std::vector<float> idle_pads;                // --idle: augmentation, seconds
  float still_pairs = 0;                       // --still-pairs: share of clips
  float sensor_noise = 0;                      // --sensor-noise: sd in metres on A
  int window = 40, stride = 5;
  int continuity_k = -1, continuity_dt = -1;
  float continuity_lambda = -1, alpha = -1, beta = -1, gamma = -1;
  int l1_shift = 0;  // --l1-shift FRAMES: L1 against the recording at its best shift per clip
  float dropout = -1;
  float ema = -1;
  int average_from = 0;
  float contact_weight = -1, contact_reach = -1, ground_weight = -1;
  int noise = 0;  // --noise: z's size for a sampler (0: deterministic)
  float diversity_weight = -1, diversity_target = -1;
  bool variety = false;     // --variety: the sampler's recording terms on the closer sample
  int variety_samples = 2;  // --variety-samples: samples per clip under --variety
  float motion_weight = -1, velocity_weight = -1, timing_weight = -1, articulation_weight = -1,
        class_weight = -1, reach_weight = -1, peak_weight = -1;
  std::string timing_of;  // --timing-of body|pose: the timing term's movement curve
  std::vector<std::string> timing_classes;  // --timing-classes: the clips it shapes
  std::vector<std::string> peak_classes;    // --peak-classes: the clips the peak term asks
  // --attention-prior SIGMA (frames); 0: the paper's attention. 2 (0.13 s at 15 fps): on SBU's
  // seven leave-one-subject-out units, the same mean AFD as none, every unit below "still"
  // (none: one above), attention following A in time (docs/evaluation.md).
  float attention_prior = 2;
};

// --preset NAME, checked against model_presets() (the one list of sizes).
void add_preset_option(CLI::App& command, std::string& preset);
void add_model_options(CLI::App& command, ModelOptions& options);
ModelConfig make_model_config(const ModelOptions& options, const DataSource& source);
// The roles train and crossval read the data with: --roles, else recorded for --paper and
// kTrainingRoles for every other model.
Roles training_roles(const std::optional<Roles>& given, const ModelOptions& options);
// The same for a run that continues the model in model_dir: without --roles, the roles that
// model learnt from (its config.json), so that a resumed run reads the data as it began.
Roles resumed_roles(const std::optional<Roles>& given, const std::string& model_dir);
// --threads N for a command that runs LibTorch: set once its options are parsed, before it
// runs (default: OMP_NUM_THREADS, else every logical CPU).
void add_threads_option(CLI::App& command);
// --classifier-epochs and --classifier-units, for the commands that evaluate.
void add_classifier_options(CLI::App& command, ClassifierOptions& options);

// --classifier-cache as given: its folder, default_dir when not given, none for "none".
std::string classifier_cache_dir(const std::string& given, const std::string& default_dir);

}  // namespace reactgan::cli
