#include "src/cli/model_options.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <memory>
#include <string>
#include <tuple>

#include "core/error.h"
#include "datasets/sbu_format.h"
#include "model/train/compute_threads.h"
#include "model/train/generator_io.h"

namespace reactgan::cli {

void add_preset_option(CLI::App& command, std::string& preset) {
  std::string help = "model size:";
  for (const ModelPreset& each : model_presets())
    help +=
        std::string(help.back() == ':' ? " " : "; ") + each.name + " (" + each.description + ")";
  command.add_option("--preset", preset, help)
      ->check(CLI::IsMember(preset_names()))
      ->capture_default_str();
}

void add_model_options(CLI::App& command, ModelOptions& o) {
  add_preset_option(command, o.preset);
  command
      .add_option("--generator", o.generator, "ablation of Fig. 4: seq2seq, part or part_attentive")
      ->check(CLI::IsMember({"seq2seq", "part", "part_attentive"}))
      ->capture_default_str();
  command
      .add_option(
          "--losses", o.losses,
          "loss terms: the paper's adv (D_b), dm (D_m), skl (bone), con (continuity), l1, "
          "and l2 (squared error, what AFD measures), contact (A-B joint distances where "
          "they are close), ground (feet below the floor), motion (each joint's distance "
          "from B's first frame against the recording's), velocity (frame-to-frame "
          "steps against the recording's), timing (the shape of B's movement over the clip "
          "against the recording's, whatever its size), articulation (the pose about B's torso "
          "against the recording's, apart from B's path), reach (B's closest hand "
          "approach to A's hands against the recording's, where those meet), class (A's "
          "class told from each frame's encoder state by a head used only in training) and "
          "peak (B's fastest moment, over 5 frames, as fast as the recording's, whenever it "
          "comes); "
          "e.g. --losses l1")
      ->delimiter(',')
      ->check(CLI::IsMember({"adv", "dm", "skl", "con", "l1", "l2", "contact", "ground", "motion",
                             "velocity", "timing", "articulation", "reach", "class", "peak"}))
      ->capture_default_str();
  command
      .add_option("--condition", o.condition,
                  "start: the decoder starts from B's first pose (B's start state); none: from "
                  "zeros, as in the paper")
      ->check(CLI::IsMember({"none", "start"}))
      ->capture_default_str();
  command
      .add_option("--decode", o.decode,
                  "residual: each frame is a step from the previous one; absolute: the pose "
                  "itself, as in the paper")
      ->check(CLI::IsMember({"absolute", "residual"}))
      ->capture_default_str();
  command.add_flag("--paper", o.paper,
                   "the paper's own mode: --condition none --decode absolute --losses "
                   "adv,dm,skl,con,l1 --decoder-frame a --roles recorded (no --mirror, "
                   "--both-ways, --decoder-a, "
                   "--discriminator-a, --motion-gain, --dropout, --ema, --average-from or "
                   "--attention-prior)");
  command.add_flag("--no-dm", o.no_dm,
                   "train without the multi-class discriminator D_m (Table 4's ablation)");
  command.add_option(
      "--lr", o.learning_rate,
      "RMSprop learning rate (default 0.001; the paper's 0.01 diverges, see README)");
  command
      .add_option(
          "--structure-lr", o.structure_learning_rate,
          "RMSprop learning rate of the generator's structural lengths, the motion "
          "and path gates' scales and the hand reach's (log metres; default: --lr's, at which "
          "they barely move from where they start)")
      ->check(CLI::Range(0.0f, 1.0f));
  command.add_option("--batch-size", o.batch_size, "sequences per batch")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command
      .add_option("--l1-shift", o.l1_shift,
                  "L1 and the articulation term against the recording shifted up to this "
                  "many frames (at the model's rate) either way, the best shift per clip, so "
                  "that a reaction whose timing differs from take to take is not learnt as "
                  "their blur (0: frame by frame, the paper's)")
      ->check(CLI::Range(0, 30));
  command.add_option("--motion-weight", o.motion_weight, "weight of --losses ...,motion (1)")
      ->check(CLI::Range(0.0f, 1000.0f));
  command.add_option("--velocity-weight", o.velocity_weight, "weight of --losses ...,velocity (1)")
      ->check(CLI::Range(0.0f, 1000.0f));
  command
      .add_option("--peak-weight", o.peak_weight,
                  "weight of --losses ...,peak (1; at 3 on SBU's held-out people B moves "
                  "0.83-0.86 as far as the recording at 0.72-0.81 of its peak speed, against "
                  "0.71 and 0.50, at a higher AFD; with --timing-of body, models/sbu-lively's "
                  "options, 0.81-0.83 at 0.65-0.67 and on time)")
      ->check(CLI::Range(0.0f, 1000.0f));
  command
      .add_option("--peak-classes", o.peak_classes,
                  "the classes whose clips --losses ...,peak asks to be fast, e.g. "
                  "kick,push,punch (default: every class)")
      ->delimiter(',');
  command
      .add_option("--timing-weight", o.timing_weight,
                  "weight of --losses ...,timing (5; one minus the correlation of B's movement "
                  "curve with the recording's)")
      ->check(CLI::Range(0.0f, 1000.0f));
  command
      .add_option("--timing-of", o.timing_of,
                  "whose movement curve --losses ...,timing shapes: pose (B's pose about its "
                  "torso, leaving B's path to the other terms; default) or body (B's joints, "
                  "path and pose)")
      ->check(CLI::IsMember({"body", "pose"}));
  command
      .add_option("--timing-classes", o.timing_classes,
                  "the classes whose clips --losses ...,timing shapes, e.g. kick,push,punch "
                  "(default: every class)")
      ->delimiter(',');
  command
      .add_option("--articulation-weight", o.articulation_weight,
                  "weight of --losses ...,articulation (1)")
      ->check(CLI::Range(0.0f, 1000.0f));
  command.add_option("--class-weight", o.class_weight, "weight of --losses ...,class (0.1)")
      ->check(CLI::Range(0.0f, 1000.0f));
  command
      .add_option("--reach-weight", o.reach_weight,
                  "weight of --losses ...,reach (1; metres of closest hand approach)")
      ->check(CLI::Range(0.0f, 1000.0f));
  command
      .add_option("--attention-prior", o.attention_prior,
                  "a prior on when B attends to A: decoder step t favours A's frames near t, "
                  "sigma in frames at the model's rate (0: the paper's attention; --paper: 0)")
      ->check(CLI::Range(0.0f, 1000.0f))
      ->capture_default_str();
  command
      .add_option("--motion-gain", o.encoder_motion_gain,
                  "the encoder reads A's first pose plus this many times A's motion since, so "
                  "that it hears A move as well as stand (default 1, A itself; --paper: 1)")
      ->check(CLI::Range(0.1f, 100.0f));
  command
      .add_option("--motion-gate", o.motion_gate_lead,
                  "B moves from its start only as far as A has moved from its own (a learnt "
                  "scale from 3 cm), seeing A this many frames ahead, so that B stands still "
                  "while A does (default 2, or a causal model's lookahead if less; off with "
                  "--paper, --condition none or --no-motion-gate)")
      ->check(CLI::Range(0, 1000));
  command.add_flag("--no-motion-gate", o.no_motion_gate,
                   "B moves on the decoder's own clock, as much for a still A as with one "
                   "(the models before 2026-12-20)");
  command.add_flag("--hand-reach", o.hand_reach,
                   "each of B's hands closes its gap to A's nearer hand, down to a learnt "
                   "contact distance (from 5 cm), once within a learnt reach (from 30 cm), as "
                   "a hand finishes the handshake it has begun; as strong as the motion gate "
                   "(the default wherever the motion gate is on; not with --paper)");
  command
      .add_option("--hand-contact", o.hand_contact,
                  "where training starts the hand reach's learnt contact distance, in metres "
                  "(0.05, the default since 2026-12-24: the handshake's hands come 1.1-1.3 cm "
                  "closer on SBU's held-out people than from 0.1, at a lower AFD)")
      ->check(CLI::Range(0.005f, 0.5f));
  command
      .add_option("--hand-radius", o.hand_radius,
                  "where training starts the hand reach's learnt reach, in metres: B's hands "
                  "nearer A's than this close on them (0.3; from 0.5 SBU's training learns it "
                  "back to 38-45 cm, the hands no closer, at a higher AFD)")
      ->check(CLI::Range(0.05f, 1.5f));
  command.add_flag("--no-hand-reach", o.no_hand_reach,
                   "B's hands go where the decoder puts them (the default models before "
                   "2026-12-21's second session)");
  command.add_flag("--path-gate", o.path_gate,
                   "B steps over the floor only as far as A's torso has (a learnt scale from "
                   "3 cm), its pose about the torso left to the motion gate: a handover's B "
                   "keeps its place, a pushed B steps back (the default wherever the motion "
                   "gate is on; not with --paper)");
  command.add_flag("--no-path-gate", o.no_path_gate,
                   "B's way over the floor moves as the decoder says, under the motion gate "
                   "alone (the default models before the path gate)");
  command.add_flag("--return-gate", o.return_gate,
                   "B's pose about its torso eases back as A comes back from the farthest it "
                   "has moved (A's distance from its first frame over its farthest so far), so "
                   "that a kicked B's flinch eases as the kick comes back; B's way over the "
                   "floor is left to the path gate (needs the motion gate; not with --paper)");
  command.add_flag("--discriminator-a,!--no-discriminator-a", o.discriminator_sees_a,
                   "the discriminators judge B beside the A it answers, so that a B moving at "
                   "the wrong time is fake (the paper's discriminators see B alone)");
  command.add_flag("--decoder-a,!--no-decoder-a", o.decoder_sees_a,
                   "the decoder also sees A's pose at the frame it decodes (the paper's decoder "
                   "sees A only through attention)");
  command
      .add_option("--decoder-frame", o.decoder_frame,
                  "a: the decoder works in A's normalised frame, as the encoder (the paper); b: in "
                  "B's own frame from B's first pose (B at the origin facing +Z), so a flinch is "
                  "the same at every heading, and it also sees where A stands as B sees it; "
                  "b-pose: B's pose about its torso in B's frame, B's path over the floor in A's; "
                  "a+b: the decoder moves B in both frames and the pose is the sum (--paper: a)")
      ->check(CLI::IsMember({"a", "b", "b-pose", "a+b"}))
      ->capture_default_str();
  command.add_flag("--both-ways,!--no-both-ways", o.both_ways,
                   "also train on each handshake, hug and handover with A and B swapped (in a "
                   "mutual interaction either person answers the other; the default, not with "
                   "--paper)");
  command.add_flag("--mirror,!--no-mirror", o.mirror,
                   "also train on left-right mirrored copies of the training sequences (a kick "
                   "with the left leg is a kick all the same; the default, not with --paper)");
  command
      .add_option("--time-warp", o.time_warps,
                  "also train on copies played this many times faster, per factor (e.g. "
                  "0.8,1.25: both people slower and faster)")
      ->delimiter(',')
      ->check(CLI::Range(0.25f, 4.0f));
  command
      .add_option("--body-scale", o.body_scales,
                  "also train on copies of both people scaled by each factor (e.g. 0.9,1.1)")
      ->delimiter(',')
      ->check(CLI::Range(0.5f, 2.0f));
  command
      .add_option("--b-turn", o.b_turns,
                  "also train on copies with B turned about the vertical through its first "
                  "pelvis by each angle in degrees, A unchanged (e.g. -20,20)")
      ->delimiter(',')
      ->check(CLI::Range(-90.0f, 90.0f));
  command
      .add_option("--idle", o.idle_pads,
                  "also train on copies with both people standing still for this many "
                  "seconds before and after the clip, per value, as a mocap take opens and "
                  "ends with idle (e.g. 1)")
      ->delimiter(',')
      ->check(CLI::Range(0.0f, 5.0f));
  command
      .add_option("--still-pairs", o.still_pairs,
                  "also train on this share of the clips (0-1) with A and B both standing "
                  "still for the clip's length, so that B learns to move because A does, "
                  "not because the clip has begun (e.g. 0.25)")
      ->check(CLI::Range(0.0f, 1.0f));
  command
      .add_option("--sensor-noise", o.sensor_noise,
                  "Gaussian noise of this sd (metres) on A's joints in every training batch, "
                  "fresh at each step (e.g. 0.02: another sensor's jitter)")
      ->check(CLI::Range(0.0f, 0.5f));
  command.add_flag("--windows", o.windows,
                   "train on sliding windows (the paper's 40 frames every 5)");
  command.add_option("--window", o.window, "window length with --windows")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command.add_option("--stride", o.stride, "window stride with --windows")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command.add_option("--continuity-k", o.continuity_k,
                     "continuity loss k (default 2; k = 1 makes it constant)");
  command.add_option("--continuity-dt", o.continuity_dt,
                     "continuity loss dt in frames (default 1)");
  command.add_option("--continuity-lambda", o.continuity_lambda,
                     "continuity loss lambda (default 0.001)");
  command.add_option("--alpha", o.alpha, "bone loss weight (default 0.01)");
  command.add_option("--beta", o.beta, "continuity loss weight (default 0.01)");
  command.add_option("--gamma", o.gamma, "L1 loss weight (default 1)");
  command.add_option("--dropout", o.dropout,
                     "dropout on the decoder's input while training (default 0)");
  command
      .add_option("--ema", o.ema,
                  "save the moving average of the generator's weights with this decay per "
                  "step (default 0.99; 0 saves the trained weights, as --paper does)")
      ->check(CLI::Range(0.0f, 0.9999f));
  command
      .add_option("--average-from", o.average_from,
                  "from this epoch on, save the plain mean of the generator's weights after "
                  "every step since instead of --ema's moving average (stochastic weight "
                  "averaging; default 0, off)")
      ->check(CLI::Range(0, 10'000'000));
  command.add_option("--contact-weight", o.contact_weight, "contact loss weight (default 1)");
  command.add_option("--contact-reach", o.contact_reach,
                     "A-B joint distances below this count in the contact loss, metres "
                     "(default 0.3)");
  command.add_option("--ground-weight", o.ground_weight, "ground loss weight (default 1)");
  command
      .add_option("--noise", o.noise,
                  "train a sampler: a noise vector z of this many values joins the decoder's "
                  "input, so that `react --samples K` gives K different reactions "
                  "(e.g. 16; default 0: one deterministic reaction, as the paper)")
      ->check(CLI::Range(0, 1024));
  command
      .add_option("--diversity", o.diversity_weight,
                  "weight of the sampler's diversity hinge (default 30)")
      ->check(CLI::NonNegativeNumber);
  command
      .add_option("--diversity-target", o.diversity_target,
                  "how far apart two samples of the same A are pushed: their AFD, m^2 "
                  "(default 0.015)")
      ->check(CLI::NonNegativeNumber);
  command
      .add_flag("--variety", o.variety,
                "with --noise: the terms against the recording take only the closer of "
                "each clip's two samples (a variety loss), so that each sample may react as "
                "one person does rather than as the mean of them")
      ->needs("--noise");
  command
      .add_option("--variety-samples", o.variety_samples,
                  "with --variety: samples each clip draws in training, the closest of them "
                  "taking the terms against the recording (2-8, default 2)")
      ->check(CLI::Range(2, 8))
      ->needs("--variety");
}

namespace {

// SBU's ids of the classes an option names; an unknown name is refused by the option's name.
std::vector<int> class_ids_of(const std::vector<std::string>& names, const std::string& option) {
  std::vector<int> ids;
  for (const std::string& name : names) {
    const int id = sbu_format::class_id_from_name(name);
    if (id == 0)
      throw InputError(option + ": unknown class '" + name +
                       "' (give names such as kick, push, punch, or SBU ids)");
    ids.push_back(id);
  }
  return ids;
}

// --timing-weight, --timing-of and --timing-classes shape the timing term; the last two
// are refused without it, and an unknown class is refused by name.
void apply_timing_options(const ModelOptions& o, ModelConfig& config) {
  // Weight 5 on B's pose about its torso: with the gates' two frames' lead it lowers the
  // held-out AFD on three seeds, B moving more, sooner and faster; exchanging stays below
  // "still" on two seeds of three (docs/evaluation.md, "The timing term with the lead").
  constexpr float kDefaultTimingWeight = 5.0f;
  if (o.timing_weight >= 0)
    config.timing_weight = o.timing_weight;
  else if (config.timing_loss)
    config.timing_weight = kDefaultTimingWeight;
  if (!o.timing_of.empty() && !config.timing_loss)
    throw InputError("--timing-of " + o.timing_of +
                     " shapes the timing term: add timing to --losses (e.g. --losses "
                     "adv,dm,skl,con,l1,articulation,reach,timing)");
  config.timing_about_torso = config.timing_loss && o.timing_of != "body";
  if (!o.timing_classes.empty() && !config.timing_loss)
    throw InputError(
        "--timing-classes chooses the clips of the timing term: add timing to --losses");
  config.timing_classes = class_ids_of(o.timing_classes, "--timing-classes");
}

// --peak-weight and --peak-classes shape the peak speed term; the classes are refused
// without it, and an unknown class by name.
void apply_peak_options(const ModelOptions& o, ModelConfig& config) {
  if (o.peak_weight >= 0) config.peak_speed_weight = o.peak_weight;
  if (!o.peak_classes.empty() && !config.peak_speed_loss)
    throw InputError(
        "--peak-classes chooses the clips of the peak speed term: add peak to "
        "--losses");
  config.peak_classes = class_ids_of(o.peak_classes, "--peak-classes");
}

// The motion gate is on for every model with B's start (measured on SBU's held-out people,
// docs/evaluation.md): --motion-gate LEAD sets its lead, and asking for it where it cannot
// apply is refused by name.
void apply_motion_gate(const ModelOptions& o, ModelConfig& config) {
  const bool asked = o.motion_gate_lead >= 0;
  if (asked && o.no_motion_gate)
    throw InputError("--motion-gate and --no-motion-gate: give one of them");
  if (o.paper || o.no_motion_gate) return;
  if (!config.conditioned()) {
    if (asked)
      throw InputError("--motion-gate gates B's motion from its start: it needs --condition start");
    return;
  }
  // Two frames ahead (133 ms at SBU's 15 fps) lowers the held-out AFD of every class on
  // two seeds (docs/evaluation.md); a causal model sees at most its lookahead.
  constexpr int kDefaultLead = 2;
  const int lead = asked           ? o.motion_gate_lead
                   : config.causal ? std::min(kDefaultLead, config.lookahead)
                                   : kDefaultLead;
  if (config.causal && lead > config.lookahead)
    throw InputError("--motion-gate " + std::to_string(lead) + ": a causal model sees A only " +
                     std::to_string(config.lookahead) + " frames ahead; give at most that");
  config.motion_gate = true;
  config.motion_gate_lead = lead;
}

// The hand reach, the path gate and the return gate work beside the motion gate, so they
// need it; the path gate is on by default where the motion gate is.
void apply_gate_companions(const ModelOptions& o, ModelConfig& config) {
  for (const auto& [asked, option, field] :
       {std::tuple{o.hand_reach, "--hand-reach", &ModelConfig::hand_reach},
        std::tuple{o.path_gate, "--path-gate", &ModelConfig::path_gate},
        std::tuple{o.return_gate, "--return-gate", &ModelConfig::return_gate}}) {
    if (!asked) continue;
    if (o.paper)
      throw InputError(std::string(option) + " and --paper: the paper's generator has neither");
    if (!config.motion_gate)
      throw InputError(std::string(option) +
                       " works beside the motion gate: it needs the gate (drop "
                       "--no-motion-gate; --condition start)");
    config.*field = true;
  }
  if (o.path_gate && o.no_path_gate)
    throw InputError("--path-gate and --no-path-gate: give one of them");
  if (o.hand_reach && o.no_hand_reach)
    throw InputError("--hand-reach and --no-hand-reach: give one of them");
  // On SBU's held-out people the path gate lowers the mean AFD on two seeds, and the hand
  // reach brings the hands 3 cm closer at the same AFD on three, the handover further below
  // "still" (docs/evaluation.md): both are on wherever the motion gate is.
  const bool sbu_joints = config.motion_gate && config.joints == 15;
  if (sbu_joints && !o.no_path_gate) config.path_gate = true;
  if (sbu_joints && !o.no_hand_reach) config.hand_reach = true;
  // The hand reach's starting lengths are for a model that has one.
  for (const auto& [metres, flag, start] :
       {std::tuple{o.hand_contact, "--hand-contact", &ModelConfig::hand_reach_start_contact},
        std::tuple{o.hand_radius, "--hand-radius", &ModelConfig::hand_reach_start_radius}}) {
    if (metres <= 0) continue;
    if (!config.hand_reach)
      throw InputError(std::string(flag) +
                       ": this model has no hand reach (it needs the motion gate and SBU's 15 "
                       "joints; drop --no-hand-reach)");
    config.*start = metres;
  }
}

}  // namespace

Roles training_roles(const std::optional<Roles>& given, const ModelOptions& options) {
  return given.value_or(options.paper ? Roles::recorded : kTrainingRoles);
}

Roles resumed_roles(const std::optional<Roles>& given, const std::string& model_dir) {
  return given ? *given : roles_from_name(read_model_config(model_dir).roles);
}

ModelConfig make_model_config(const ModelOptions& o, const DataSource& source) {
  ModelConfig config = preset_config(o.preset);
  config.generator = o.generator;
  auto has = [&](const char* name) {
    return std::find(o.losses.begin(), o.losses.end(), name) != o.losses.end();
  };
  config.adversarial = has("adv");
  config.multiclass = has("dm") && !o.no_dm;
  config.bone_loss = has("skl");
  config.continuity_loss = has("con");
  config.l1_loss = has("l1");
  config.interaction_loss = has("contact");
  config.l2_loss = has("l2");
  config.ground_loss = has("ground");
  config.motion_loss = has("motion");
  config.velocity_loss = has("velocity");
  config.timing_loss = has("timing");
  config.articulation_loss = has("articulation");
  config.reach_loss = has("reach");
  config.class_loss = has("class");
  config.peak_speed_loss = has("peak");
  config.condition = o.condition;
  config.decode = o.decode;
  if (o.paper) {
    config.condition = "none", config.decode = "absolute";
    config.interaction_loss = config.ground_loss = config.l2_loss = false;
    config.motion_loss = config.velocity_loss = config.articulation_loss = false;
    config.timing_loss = false;
    config.reach_loss = config.class_loss = config.peak_speed_loss = false;
  }
  if (!config.adversarial && !config.multiclass && !config.bone_loss && !config.continuity_loss &&
      !config.l1_loss && !has("l2"))
    throw InputError("--losses: at least one loss term is needed");
  if (o.learning_rate > 0) config.learning_rate = o.learning_rate;
  config.structure_learning_rate = o.structure_learning_rate;
  config.batch_size = o.batch_size;
  config.mirror = o.mirror && !o.paper;
  config.both_ways = o.both_ways && !o.paper;
  if (!o.paper) config.time_warps = o.time_warps, config.body_scales = o.body_scales;
  if (!o.paper) config.sensor_noise = o.sensor_noise, config.b_turns = o.b_turns;
  if (!o.paper) config.idle_pads = o.idle_pads, config.still_pairs = o.still_pairs;
  config.decoder_sees_a = o.decoder_sees_a && !o.paper;
  apply_motion_gate(o, config);
  apply_gate_companions(o, config);
  config.discriminator_sees_a = o.discriminator_sees_a && !o.paper;
  if (o.encoder_motion_gain > 0 && !o.paper) config.encoder_motion_gain = o.encoder_motion_gain;
  config.decoder_frame = o.paper ? "a" : o.decoder_frame;
  if (o.paper) config.dropout = 0;
  if (o.windows) config.window = o.window, config.window_stride = o.stride;
  if (o.continuity_k > 0) config.continuity_k = o.continuity_k;
  if (o.continuity_dt > 0) config.continuity_dt = o.continuity_dt;
  if (o.continuity_lambda >= 0) config.continuity_lambda = o.continuity_lambda;
  if (o.alpha >= 0) config.alpha = o.alpha;
  if (o.beta >= 0) config.beta = o.beta;
  if (o.gamma >= 0) config.gamma = o.gamma;
  config.l1_shift = o.paper ? 0 : o.l1_shift;
  if (o.dropout >= 0 && !o.paper) config.dropout = o.dropout;
  // Measured on SBU fold 1 (README): 0.99 lowers the mean AFD from 0.068 to 0.065.
  config.ema_decay = o.paper ? 0.0f : o.ema >= 0 ? o.ema : 0.99f;
  config.average_from_epoch = o.paper ? 0 : o.average_from;
  if (o.contact_weight >= 0) config.interaction_weight = o.contact_weight;
  if (o.contact_reach >= 0) config.interaction_reach = o.contact_reach;
  if (o.ground_weight >= 0) config.ground_weight = o.ground_weight;
  if (o.motion_weight >= 0) config.motion_weight = o.motion_weight;
  if (o.velocity_weight >= 0) config.velocity_weight = o.velocity_weight;
  apply_timing_options(o, config);
  apply_peak_options(o, config);
  if (o.articulation_weight >= 0) config.articulation_weight = o.articulation_weight;
  if (o.reach_weight >= 0) config.reach_weight = o.reach_weight;
  if (o.class_weight >= 0) config.class_weight = o.class_weight;
  config.attention_prior = o.paper ? 0.0f : o.attention_prior;
  config.noise_dims = o.paper ? 0 : o.noise;
  if (o.diversity_weight >= 0) config.diversity_weight = o.diversity_weight;
  if (o.diversity_target >= 0) config.diversity_target = o.diversity_target;
  if (o.variety && o.noise <= 0)
    throw InputError("--variety needs a sampler: add --noise N (e.g. --noise 16)");
  config.variety_loss = o.variety && config.noise_dims > 0;
  config.variety_samples = o.variety_samples;
  config.seed = source.seed;
  config.fps = source.fps;
  config.roles = roles_name(source.roles);
  return config;
}

void add_threads_option(CLI::App& command) {
  auto threads = std::make_shared<int>(0);
  command
      .add_option("--threads", *threads,
                  "CPU threads for LibTorch and the fused recurrences (default: OMP_NUM_THREADS, "
                  "else all " +
                      std::to_string(default_compute_threads()) + " here; --nproc shares them out)")
      ->check(CLI::Range(1, 4096));
  command.parse_complete_callback([threads] { set_compute_threads(*threads); });
}

void add_classifier_options(CLI::App& command, ClassifierOptions& options) {
  command.add_option("--classifier-epochs", options.epochs, "epochs of the prototype classifier")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command
      .add_option("--classifier-units", options.units,
                  "LSTM units of the prototype classifier (paper: 512)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command.add_option("--classifier-cache", options.cache_dir,
                     "folder of prototype classifiers trained before, reused for the same data "
                     "and options (eval: MODEL/classifiers; crossval: OUT/classifiers; 'none': "
                     "train it every time)");
}

std::string classifier_cache_dir(const std::string& given, const std::string& default_dir) {
  if (given == "none") return "";
  return given.empty() ? default_dir : given;
}

}  // namespace reactgan::cli
