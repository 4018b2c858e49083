#pragma once
// Everything that defines a reactgan model and its training, saved as config.json in the
// model folder and in the metadata of generator.safetensors. No LibTorch here, so the CLI
// and the runtime can read it cheaply.
#include <cstdint>
#include <string>
#include <vector>

namespace reactgan {

struct ModelConfig {
  std::string preset = "sbu";
  // Generator architecture (the ablation of Fig. 4): "seq2seq", "part" or "part_attentive".
  std::string generator = "part_attentive";
  int part_units = 40;           // LSTM units per body part (seq2seq: 5x this in one LSTM)
  int decoder_units = 200;       // the attentive decoder LSTM
  int discriminator_units = 64;  // per direction of the bidirectional LSTM
  // The discriminators see B beside the A it answers ([b_t; a_t] per frame), a conditional
  // GAN's critic, instead of B alone (the paper): B alone cannot be told from a B that moves
  // at the wrong time, so only this critic can call a reaction fake for not following A.
  bool discriminator_sees_a = false;
  int joints = 15;
  // Streaming variant: decoder step t attends only to A's frames s <= t + lookahead, so B's
  // frame t is ready once A's frame t + lookahead has arrived (the encoder is causal).
  bool causal = false;
  int lookahead = 0;
  // The encoder reads A's first pose plus this many times A's motion since (a_0 + g (a_t -
  // a_0)); 1: A itself, the paper. A's motion over a clip is a few tens of cm beside poses a
  // metre or more from A's origin, so an encoder of A's plain coordinates hears its pose and
  // barely its motion: on SBU a network of gain 1 makes nearly the same B for an A that
  // stands still.
  float encoder_motion_gain = 1.0f;
  // The attention's prior on time (model/runtime/attention_prior.h): sigma in frames, 0 none.
  float attention_prior = 0;
  std::vector<int> class_ids;          // SBU class ids in the order of D_m's outputs
  std::vector<float> reference_bones;  // skl_ref: one uniform reference skeleton (metres)

  // B's start state. "none" is the paper: the decoder starts from x_hat(-1) = 0 and must
  // guess where B stands and how big B is. "start": x_hat(-1) is B's first pose (in A's
  // normalised frame), and the bone loss measures against that pose's bone lengths.
  std::string condition = "none";
  // "absolute" (the paper): the output layer gives B's pose. "residual": it gives the
  // change from the previous pose, so B stays where it stands unless the model moves it.
  std::string decode = "absolute";
  // The decoder also sees A's pose at the frame it decodes ([x_hat(t-1); r_t; a_t]), so a
  // hand can reach for where A's hand is rather than for a summary of A (not in the paper).
  bool decoder_sees_a = false;
  // "a" (the paper): the decoder works in A's normalised frame, as the encoder does. "b":
  // in B's own frame (model/runtime/decoder_frame.h), from B's start pose, so that B's
  // flinch is the same at every heading; its input also holds where A stands as B sees it.
  // "b-pose": B's pose about its torso in B's frame, B's path over the floor in A's.
  // "a+b": both at once; the decoder moves B in A's frame and in B's, and the pose is the
  // sum, so that each motion takes the frame it is simplest in.
  std::string decoder_frame = "a";
  // Dropout on the decoder's input (context and A's frame) while training; 0 in the paper.
  // Inference never drops, so the runtime needs nothing for it.
  float dropout = 0.0f;
  // The saved generator is an exponential moving average of the trained one's weights
  // (ema = decay * ema + (1 - decay) * weights after every step; 0 off, the paper), as GAN
  // generators since Karras et al. 2018 are: it damps the adversarial game's jitter.
  float ema_decay = 0.0f;
  // From this epoch on (counted from 1; 0 off), the saved generator is instead the plain
  // mean of the trained weights after every step since (stochastic weight averaging,
  // Izmailov et al. 2018): a long average that, unlike a long EMA, carries nothing of the
  // untrained weights. Validation still picks the epoch saved.
  int average_from_epoch = 0;
  // Diverse reactions (the paper's future work, "accommodating random noise z"): a noise
  // vector z of noise_dims values, drawn once per clip from N(0, I), joins the decoder's
  // input at every frame. 0: deterministic (the paper). z = 0 is the model's typical
  // reaction, what react gives without --samples.
  int noise_dims = 0;
  // Training draws two z per clip. Each sample takes every loss, and their mean squared
  // joint distance (an AFD between the two, m^2) is pushed up to diversity_target by a
  // hinge of this weight: the samples must differ, and the cheapest way for them to differ
  // under the reconstruction and adversarial losses is where the recorded B's vary.
  float diversity_weight = 30.0f;
  float diversity_target = 0.015f;  // m^2
  // The terms against the recording (L1, motion, timing, reach, ...) take, per clip, only
  // the closer of its two samples (the variety loss of Gupta et al. 2018); bone, continuity
  // and the critics take both. Each sample is then free to be one person's reaction instead
  // of both being pulled to the mean of them, which moves less than any one of them.
  bool variety_loss = false;
  // Under the variety loss, how many samples each clip draws in training (2-8): the closest
  // of them takes the terms against the recording. More samples let each one stray further
  // from the mean, at their cost in training time.
  int variety_samples = 2;
  // B's motion gated by how far A has moved (a condition "start" model): each frame's pose
  // is start + g_t (decoded - start), g_t = m_t^2 / (m_t^2 + s^2), where m_t is the largest
  // mean joint distance of A from its first frame up to frame t + motion_gate_lead, and s a
  // learnt scale (metres, from 3 cm). For an A that stands still B stands still, and B can
  // move only as far ahead of A as the lead; without it B moves on the clock, as much for a
  // still A as with one. A causal model's lead is at most its lookahead.
  bool motion_gate = false;
  int motion_gate_lead = 0;  // frames at the model's rate
  // Each of B's hands closes its gap to A's nearer hand once within a learnt reach, by a
  // learnt share (runtime/hand_reach.h), as a hand finishes a handshake it has begun; its
  // strength is the motion gate's, so that it too holds for a still A. SBU's 15 joints.
  bool hand_reach = false;
  // Where training starts the hand reach's learnt contact distance (metres); the runtime
  // reads the learnt one from the weights. From 0.1 it was learnt at 9.5-10.5 cm on SBU,
  // above the 2-4 cm a recorded handshake's hands come to; from 0.05 at 5-6 cm, and the
  // mirrored default's AFD on SBU's held-out people is then lower on two seeds
  // (docs/evaluation.md, "Levers with the actor first"): the default since 2026-12-24.
  float hand_reach_start_contact = 0.05f;
  // Where training starts the hand reach's learnt reach (metres): hands nearer A's than
  // this close on them. On SBU it is learnt at 36-40 cm from 0.3, and from 0.5 back to
  // 38-45 cm at a higher AFD, the hands no closer (docs/evaluation.md).
  float hand_reach_start_radius = 0.3f;
  // B's way over the floor gated by A's (a motion-gated model): B's torso's horizontal
  // displacement since its start is kept by g_t = p_t^2 / (p_t^2 + s^2), where p_t is the
  // farthest A's torso has gone over the floor from its first frame up to frame t +
  // motion_gate_lead and s a learnt scale (from 3 cm); B's pose about its torso is the
  // motion gate's. So B steps as far as A does: a handover's B keeps its place while a
  // pushed B steps back (runtime/motion_gate.h). SBU's 15 joints.
  bool path_gate = false;
  // B's pose eases back as A's does (a motion-gated model): B's pose about its torso, as
  // changed since its start, is kept by h_t = m_t / M_t, A's mean joint distance from its
  // first frame at frame t + motion_gate_lead over the farthest it has been up to then (the
  // motion gate's M_t). So a kicked B's flinch eases as the kick comes back, while B's torso
  // and its way over the floor stay where the gates put them (runtime/motion_gate.h). SBU's
  // 15 joints.
  bool return_gate = false;
  // The start pose used when the caller has none: the mean first pose of B in training.
  std::vector<float> default_start;

  // Losses (section 3.3). Ablations switch terms off.
  bool adversarial = true;  // L_unsup through D_b
  bool multiclass = true;   // L_sup through D_m
  bool bone_loss = true;
  bool continuity_loss = true;
  bool l1_loss = true;
  float alpha = 0.01f;      // bone
  float beta = 0.01f;       // continuity
  float gamma = 1.0f;       // L1
  float real_label = 0.9f;  // one-sided label smoothing of real targets
  int continuity_k = 2;     // k = 1 makes the loss constant (the two norms coincide)
  int continuity_dt = 1;
  float continuity_lambda = 0.001f;
  // L1 and the articulation term against the recording shifted in time by up to this many
  // frames either way, the best shift per clip and term (not in the paper; 0: frame by
  // frame). A person's reaction comes a frame or two sooner or later from take to take;
  // frame by frame, L1 pulls B to the blur of those timings, a ramp slower and smaller than
  // any of them (train/losses.h's shift_tolerant_l1_loss). The timing term keeps B's timing.
  int l1_shift = 0;
  // Contact and ground (not in the paper; off in its mode). Interaction: generated vs real
  // A-B joint distances, weighted where the real ones are below interaction_reach
  // (InterGen's masked distance map). Ground: generated feet below the clip's floor (the
  // lowest real foot of A and B over the clip).
  bool interaction_loss = false;
  // L2 (squared error) beside or instead of L1: AFD is a squared error, so this aims at it.
  bool l2_loss = false;
  float l2_weight = 5.0f;
  bool ground_loss = false;
  float interaction_weight = 1.0f;
  float interaction_reach = 0.3f;  // metres
  float ground_weight = 1.0f;
  // The amount of movement and the velocity against the recording (not in the paper):
  // train/losses.h's motion_loss and velocity_loss.
  bool motion_loss = false;
  float motion_weight = 1.0f;
  // train/losses.h's peak_speed_loss: B's fastest moment as fast as the recording's.
  bool peak_speed_loss = false;
  float peak_speed_weight = 1.0f;
  // The classes (SBU ids) whose clips the peak speed term asks to be fast; empty: every class.
  std::vector<int> peak_classes;
  bool velocity_loss = false;
  float velocity_weight = 1.0f;
  // The shape of B's movement over the clip against the recording's, whatever its size
  // (train/losses.h's timing_loss): B moving when A does rather than at an even rate.
  bool timing_loss = false;
  float timing_weight = 1.0f;
  // The timing term on B's pose about its torso alone: B's path (where B stands) is left to
  // the other terms. On the whole body the term also shapes the path's movement over the
  // clip, and a path that must move in A's rhythm steps where a person would stand still.
  bool timing_about_torso = false;
  // The classes (SBU ids) whose clips the timing term shapes; empty: every class. A strike
  // (kick, punch, push) sets B's timing; a handover's or a handshake's small reaction is
  // better left to the other terms than made to follow its curve in whatever direction.
  std::vector<int> timing_classes;
  // The pose about B's torso against the recording's, apart from B's path (train/losses.h).
  bool articulation_loss = false;
  float articulation_weight = 1.0f;
  // B's closest hand approach to A's against the recording's, where the recording's hands
  // come within interaction_reach (train/losses.h's reach_loss).
  bool reach_loss = false;
  float reach_weight = 1.0f;
  // A's class told from each frame's encoder state, by a linear head trained beside the
  // generator (cross-entropy, clips of a model class only; train/losses.h's class_loss).
  // The generator is never told the class; the head makes the states the decoder attends
  // carry it. Training only: the runtime does not read the head.
  bool class_loss = false;
  float class_weight = 0.1f;

  // Optimisation.
  // RMSprop. The paper's 0.01 diverges here (SBU fold 1, sbu preset: validation AFD
  // 17 m^2 after one epoch, 46 after five); 0.001 reaches 0.19 (epoch 49). See the README.
  float learning_rate = 0.001f;
  // The learning rate of the generator's few structural lengths (the motion and path
  // gates' scales, the hand reach's lengths: log metres); 0: learning_rate. RMSprop steps each
  // parameter by about its learning rate, so at 0.001 a log length moves at most 0.4 in SBU's 400
  // steps.
  float structure_learning_rate = 0.0f;
  int batch_size = 32;
  uint64_t seed = 1;
  float fps = 15.0f;
  // Who was A in the training data's strikes: "recorded" (the files' first skeleton) or
  // "actor-first" (whoever kicks, pushes or punches; datasets/actor_roles.h). eval scores a
  // model on the roles it learnt unless told otherwise.
  std::string roles = "recorded";
  // Also train on every sequence mirrored left-right (x -> -x, left and right joints
  // swapped, in A's normalised frame): a push with the left hand is a push all the same.
  bool mirror = false;
  // Also train on every handshake, hug and handover with A and B swapped (renormalised on
  // the new A): in a mutual interaction either person's motion answers the other's.
  bool both_ways = false;
  // Also train on copies played faster or slower (each factor a copy; 1.25: the whole
  // interaction in 80% of the time, both people), and on copies of both people scaled about
  // A's normalised origin (taller people standing further apart). What SBU's 21 people at one
  // frame rate do not show: other tempos and other bodies.
  std::vector<float> time_warps;
  std::vector<float> body_scales;
  // Also train on copies with B turned about the vertical through its first pelvis by each
  // angle (degrees), A unchanged: SBU's B faces A within +-45 degrees (sd), so its reaction
  // comes at many headings, and a network learns the same flinch at each only from copies.
  std::vector<float> b_turns;
  // Also train on copies with both people standing still for each of these (seconds)
  // before the clip and after it: SBU's clips are cut where A starts and stops, but a mocap
  // take opens and ends with a second or more of idle, and a B that has only seen cut clips
  // sets off before A moves and drifts on after A stops.
  std::vector<float> idle_pads;
  // Also train on this share (0-1) of the clips as still pairs: A and B both held at their
  // first frame for the clip's length. Every SBU clip is cut where A starts, so time since
  // the first frame tells B's phase as well as A's motion does, and a network trained on
  // cut clips alone moves B on that clock (for an A that stands still, B moves as far as
  // with A). A still pair is the one copy where the clock runs and B must not move.
  float still_pairs = 0.0f;
  // Gaussian noise of this sd (metres) on every coordinate of A in each training batch,
  // drawn afresh at every step: another sensor's jitter, which SBU's one Kinect does not show.
  float sensor_noise = 0.0f;
  int window = 0;  // sliding windows of this many frames (0: whole sequences)
  int window_stride = 5;

  std::string to_json() const;
  // Throws InputError naming `source` when a field is missing or has the wrong type.
  static ModelConfig from_json(const std::string& text, const std::string& source);
  int class_count() const { return static_cast<int>(class_ids.size()); }
  int class_index(int class_id) const;  // -1 when not a class of the model
  bool conditioned() const { return condition == "start"; }
  bool b_frame() const {
    return decoder_frame == "b" || decoder_frame == "b-pose" || decoder_frame == "a+b";
  }
  // The decoder's own state (x_prev, the output layer's rows): B's pose, or for "a+b" B's
  // motion in A's frame and B's pose in B's frame, summed into the pose.
  int decoder_state_dims() const { return (decoder_frame == "a+b" ? 2 : 1) * joints * 3; }
  // The decoder input's placement values (DecoderFrame::placement) of a "b" model.
  int placement_dims() const { return b_frame() ? 4 : 0; }
  bool residual() const { return decode == "residual"; }
};

// The paper's sizes: "sbu" (40 per part, 200 attentive), "hhoi" (60, 300), "2c" (200,
// 1000); "sbu_streaming" is sbu with causal attention and a 2-frame look-ahead; "tiny"
// is for tests. preset_config throws InputError for other names.
struct ModelPreset {
  std::string name, description;
  ModelConfig config;
};
// The named model sizes (--preset), the one list train, crossval and demo offer.
const std::vector<ModelPreset>& model_presets();
std::vector<std::string> preset_names();
ModelConfig preset_config(const std::string& name);

}  // namespace reactgan
