#include "model/train/trainer.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/metrics.h"
#include "core/normalisation.h"
#include "core/regular_file.h"
#include "core/skeleton.h"
#include "datasets/actor_roles.h"
#include "datasets/random.h"
#include "model/train/batch.h"
#include "model/train/discriminator.h"
#include "model/train/generator.h"
#include "model/train/generator_io.h"
#include "model/train/internal/flush_denormals.h"
#include "model/train/internal/gradient_group.h"
#include "model/train/losses.h"
#include "model/train/training_log.h"

namespace fs = std::filesystem;

namespace reactgan {

std::vector<float> reference_bone_lengths(const std::vector<Interaction>& interactions) {
  const auto bones = skeleton_bones();
  std::vector<std::vector<float>> samples(bones.size());
  for (const Interaction& interaction : interactions)
    for (int f = 0; f < interaction.b.frames; ++f)
      for (size_t i = 0; i < bones.size(); ++i)
        samples[i].push_back(
            (interaction.b.at(f, bones[i].first) - interaction.b.at(f, bones[i].second)).norm());
  std::vector<float> reference;
  for (auto& values : samples) {
    if (values.empty()) throw InputError("no frames to measure reference bone lengths on");
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    reference.push_back(values[values.size() / 2]);
  }
  return reference;
}

std::vector<float> mean_start_pose(const std::vector<Interaction>& interactions) {
  std::vector<double> sum;
  int count = 0;
  for (const Interaction& interaction : interactions) {
    if (interaction.b.frames == 0) continue;
    if (sum.empty()) sum.assign(static_cast<size_t>(interaction.b.joints) * 3, 0.0);
    for (size_t i = 0; i < sum.size(); ++i) sum[i] += interaction.b.positions[i];
    ++count;
  }
  if (count == 0) throw InputError("no frames of B to take a default start pose from");
  std::vector<float> mean(sum.size());
  for (size_t i = 0; i < sum.size(); ++i) mean[i] = static_cast<float>(sum[i] / count);
  return mean;
}

namespace {
Motion mirrored(const Motion& motion) {
  using namespace sbu;
  static const int kOther[kJointCount] = {kHead,       kNeck,      kTorso,        kRightShoulder,
                                          kRightElbow, kRightHand, kLeftShoulder, kLeftElbow,
                                          kLeftHand,   kRightHip,  kRightKnee,    kRightFoot,
                                          kLeftHip,    kLeftKnee,  kLeftFoot};
  Motion out = motion;
  for (int f = 0; f < motion.frames; ++f)
    for (int j = 0; j < motion.joints; ++j) {
      out.at(f, kOther[j]) = motion.at(f, j);
      out.at(f, kOther[j]).x() = -motion.at(f, j).x();
    }
  return out;
}
}  // namespace

std::vector<Interaction> with_mirrored(const std::vector<Interaction>& interactions) {
  std::vector<Interaction> out = interactions;
  for (const Interaction& interaction : interactions) {
    if (interaction.a.joints != sbu::kJointCount) continue;
    Interaction mirror = interaction;
    mirror.a = mirrored(interaction.a);
    mirror.b = mirrored(interaction.b);
    out.push_back(std::move(mirror));
  }
  return out;
}

std::vector<Interaction> with_both_ways(const std::vector<Interaction>& interactions) {
  std::vector<Interaction> out = interactions;
  for (const Interaction& interaction : interactions) {
    if (!is_mutual_class(interaction.label)) continue;
    Interaction turned = interaction;
    swap_people(turned);
    normalise(turned);  // on the new A's first frame, as every clip is
    out.push_back(std::move(turned));
  }
  return out;
}

namespace {

// Both people played `warp` times faster (fewer frames at the same rate).
Interaction time_warped(const Interaction& interaction, float warp) {
  Interaction out = interaction;
  for (Motion* motion : {&out.a, &out.b}) {
    Motion faster = *motion;
    faster.fps = motion->fps * warp;
    *motion = resample_motion(faster, motion->fps);
  }
  return out;
}

// B turned about the vertical through its pelvis at frame 0; A as it was.
Interaction b_turned(const Interaction& interaction, float degrees) {
  Interaction out = interaction;
  const Eigen::Vector3f centre = pelvis(interaction.b, 0);
  const Eigen::Matrix3f turn =
      Eigen::AngleAxisf(degrees * float(M_PI) / 180.0f, Eigen::Vector3f::UnitY())
          .toRotationMatrix();
  for (int f = 0; f < out.b.frames; ++f)
    for (int j = 0; j < out.b.joints; ++j)
      out.b.at(f, j) = centre + turn * (interaction.b.at(f, j) - centre);
  return out;
}

// Both people held at their first frame for `seconds` before the clip and at their last
// for as long after it.
Interaction idle_padded(const Interaction& interaction, float seconds) {
  Interaction out = interaction;
  for (Motion* motion : {&out.a, &out.b}) {
    const int lead = static_cast<int>(std::lround(seconds * motion->fps));
    Motion held(lead + motion->frames + lead, motion->joints, motion->fps);
    for (int f = 0; f < held.frames; ++f) {
      const int source = std::clamp(f - lead, 0, motion->frames - 1);
      for (int j = 0; j < motion->joints; ++j) held.at(f, j) = motion->at(source, j);
    }
    *motion = std::move(held);
  }
  return out;
}

// Both people held at their first frame for the clip's length.
Interaction still_pair(const Interaction& interaction) {
  Interaction out = interaction;
  out.a = interaction.a.held_first_frame();
  out.b = interaction.b.held_first_frame();
  return out;
}

// Every clip whose index takes the running share past a whole number: `share` of them,
// spread evenly over the classes' order rather than the first ones.
bool in_share(size_t index, float share) {
  return std::floor((index + 1) * double(share)) > std::floor(index * double(share));
}

Interaction scaled(const Interaction& interaction, float scale) {
  Interaction out = interaction;
  for (Motion* motion : {&out.a, &out.b})
    for (float& x : motion->positions) x *= scale;
  return out;
}

}  // namespace

std::vector<Interaction> with_augmented(const std::vector<Interaction>& interactions,
                                        const ModelConfig& config) {
  std::vector<Interaction> out = config.both_ways ? with_both_ways(interactions) : interactions;
  if (config.mirror) out = with_mirrored(out);
  const size_t originals = out.size();
  for (float warp : config.time_warps)
    for (size_t i = 0; i < originals; ++i)
      if (warp != 1.0f) out.push_back(time_warped(out[i], warp));
  const size_t warped = out.size();
  for (float turn : config.b_turns)
    for (size_t i = 0; i < warped; ++i)
      if (turn != 0.0f) out.push_back(b_turned(out[i], turn));
  const size_t turned = out.size();
  for (float scale : config.body_scales)
    for (size_t i = 0; i < turned; ++i)
      if (scale != 1.0f) out.push_back(scaled(out[i], scale));
  const size_t sized = out.size();
  for (float idle : config.idle_pads)
    for (size_t i = 0; i < sized; ++i)
      if (idle > 0.0f && out[i].a.frames > 0) out.push_back(idle_padded(out[i], idle));
  for (size_t i = 0; i < sized; ++i)
    if (config.still_pairs > 0.0f && in_share(i, config.still_pairs))
      out.push_back(still_pair(out[i]));
  return out;
}

std::vector<Interaction> sliding_windows(const std::vector<Interaction>& interactions, int window,
                                         int stride) {
  if (window <= 0) return interactions;
  std::vector<Interaction> out;
  for (const Interaction& interaction : interactions) {
    if (interaction.a.frames <= window) {
      out.push_back(interaction);
      continue;
    }
    for (int begin = 0; begin + window <= interaction.a.frames; begin += std::max(stride, 1)) {
      Interaction piece = interaction;
      piece.a = interaction.a.slice(begin, window);
      piece.b = interaction.b.slice(begin, window);
      out.push_back(std::move(piece));
    }
  }
  return out;
}

namespace {

template <typename Module>
Module on_device(Module module, const torch::Device& device) {
  module->to(device);
  return module;
}

// The generator's structural lengths (log metres) take config.structure_learning_rate, the
// rest config.learning_rate; without a rate of their own, one group as before.
torch::optim::RMSprop generator_optimizer_of(ReactionGenerator& generator,
                                             const ModelConfig& config) {
  const torch::optim::RMSpropOptions network(config.learning_rate);
  if (config.structure_learning_rate <= 0)
    return torch::optim::RMSprop(generator->parameters(), network);
  const std::vector<torch::Tensor> lengths = generator->structural_parameters();
  std::vector<torch::Tensor> weights;
  for (const torch::Tensor& parameter : generator->parameters()) {
    const bool structural =
        std::any_of(lengths.begin(), lengths.end(),
                    [&](const torch::Tensor& l) { return l.is_same(parameter); });
    if (!structural) weights.push_back(parameter);
  }
  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(weights, std::make_unique<torch::optim::RMSpropOptions>(network));
  if (!lengths.empty())
    groups.emplace_back(
        lengths, std::make_unique<torch::optim::RMSpropOptions>(config.structure_learning_rate));
  return torch::optim::RMSprop(groups, network);
}

struct TrainingState {
  torch::Device device;
  ReactionGenerator generator;
  ReactionGenerator average;  // the weights' moving average (config.ema_decay), or unused
  DualDiscriminator discriminator;
  torch::optim::RMSprop generator_optimizer;
  torch::optim::RMSprop discriminator_optimizer;
  int epoch = 0;
  int best_epoch = 0;
  double best_validation_afd = 1e30;
  int64_t averaged_steps = 0;  // steps in the plain mean (config.average_from_epoch)

  TrainingState(const ModelConfig& config, const torch::Device& training_device)
      : device(training_device),
        generator(on_device(ReactionGenerator(config), device)),
        average(on_device(ReactionGenerator(config), device)),
        discriminator(on_device(DualDiscriminator(config), device)),
        generator_optimizer(generator_optimizer_of(generator, config)),
        discriminator_optimizer(discriminator->parameters(),
                                torch::optim::RMSpropOptions(config.learning_rate)) {
    copy_weights(generator, average);
  }

  static void copy_weights(ReactionGenerator& from, ReactionGenerator& to) {
    torch::NoGradGuard no_grad;
    const std::vector<torch::Tensor> source = from->parameters(), target = to->parameters();
    for (size_t i = 0; i < source.size(); ++i) target[i].copy_(source[i]);
  }
  void update_average(float decay) {
    torch::NoGradGuard no_grad;
    const std::vector<torch::Tensor> source = generator->parameters(),
                                     target = average->parameters();
    for (size_t i = 0; i < source.size(); ++i) target[i].mul_(decay).add_(source[i], 1 - decay);
  }
  // After a step: the moving average, or from average_from_epoch the plain mean since.
  void update_saved_weights(const ModelConfig& config) {
    if (config.average_from_epoch > 0 && epoch + 1 >= config.average_from_epoch) {
      ++averaged_steps;  // the first step of the mean replaces whatever was averaged before
      update_average(static_cast<float>(averaged_steps - 1) / static_cast<float>(averaged_steps));
    } else if (config.ema_decay > 0) {
      update_average(config.ema_decay);
    }
  }
  // What validation scores and the model folder gets.
  ReactionGenerator& saved(const ModelConfig& config) {
    return config.ema_decay > 0 || averaged_steps > 0 ? average : generator;
  }
};

void save_checkpoint(TrainingState& state, const std::string& path) {
  torch::serialize::OutputArchive archive, generator, average, discriminator, g_optimizer,
      d_optimizer;
  state.generator->save(generator);
  state.average->save(average);
  archive.write("average", average);
  state.discriminator->save(discriminator);
  state.generator_optimizer.save(g_optimizer);
  state.discriminator_optimizer.save(d_optimizer);
  archive.write("generator", generator);
  archive.write("discriminator", discriminator);
  archive.write("generator_optimizer", g_optimizer);
  archive.write("discriminator_optimizer", d_optimizer);
  archive.write("epoch", torch::tensor(static_cast<int64_t>(state.epoch)));
  archive.write("best_epoch", torch::tensor(static_cast<int64_t>(state.best_epoch)));
  archive.write("best_validation_afd", torch::tensor(state.best_validation_afd, torch::kDouble));
  archive.write("averaged_steps", torch::tensor(state.averaged_steps));
  std::ostringstream bytes;
  archive.save_to(bytes);
  write_file_atomically(path, bytes.str());
}

void load_checkpoint(TrainingState& state, const std::string& path) {
  require_regular_file(path);  // a FIFO named checkpoint.pt would block the read forever
  torch::serialize::InputArchive archive, generator, discriminator, g_optimizer, d_optimizer;
  try {
    archive.load_from(path, state.device);
    archive.read("generator", generator);
    archive.read("discriminator", discriminator);
    archive.read("generator_optimizer", g_optimizer);
    archive.read("discriminator_optimizer", d_optimizer);
    state.generator->load(generator);
    TrainingState::copy_weights(state.generator, state.average);
    // Checkpoints before the moving average had none: it restarts from the weights.
    torch::serialize::InputArchive average;
    if (archive.try_read("average", average)) state.average->load(average);
    state.discriminator->load(discriminator);
    state.generator_optimizer.load(g_optimizer);
    state.discriminator_optimizer.load(d_optimizer);
    torch::Tensor value;
    archive.read("epoch", value);
    state.epoch = static_cast<int>(value.item<int64_t>());
    archive.read("best_epoch", value);
    state.best_epoch = static_cast<int>(value.item<int64_t>());
    archive.read("best_validation_afd", value);
    state.best_validation_afd = value.item<double>();
    // Checkpoints before the plain mean had none.
    if (archive.try_read("averaged_steps", value)) state.averaged_steps = value.item<int64_t>();
  } catch (const c10::Error& error) {
    throw InputError(at_place(
        path, 0,
        std::string("cannot resume from this checkpoint: ") + error.what_without_backtrace()));
  } catch (const std::exception& error) {  // a flipped byte can fail inside the zip reader
    throw InputError(at_place(
        path, 0,
        std::string("cannot resume from this checkpoint (") + printable(error.what(), 200) + ")"));
  }
  if (state.epoch < 0 || state.epoch > 10'000'000 || state.best_epoch < 0 ||
      state.best_epoch > state.epoch || std::isnan(state.best_validation_afd) ||
      state.averaged_steps < 0)
    throw InputError(at_place(path, 0, "cannot resume: its epoch counters are out of range"));
}

std::vector<const Interaction*> usable(const std::vector<Interaction>& interactions,
                                       const ModelConfig& config) {
  std::vector<const Interaction*> out;
  for (const Interaction& interaction : interactions)
    if (config.class_index(interaction.label) >= 0 && interaction.a.frames > 0)
      out.push_back(&interaction);
  return out;
}

double validation_afd(ReactionGenerator& generator, const std::vector<const Interaction*>& items,
                      const ModelConfig& config, const torch::Device& device) {
  if (items.empty()) return 0.0;
  torch::NoGradGuard no_grad;
  generator->eval();
  double sum = 0.0;
  for (size_t begin = 0; begin < items.size(); begin += 64) {
    const std::vector<const Interaction*> chunk(items.begin() + begin,
                                                items.begin() + std::min(items.size(), begin + 64));
    const Batch batch = to_device(make_batch(chunk, config), device);
    const torch::Tensor poses =
        generator->forward(batch.a, batch.mask, batch.lengths, batch.start).poses;
    for (size_t i = 0; i < chunk.size(); ++i)
      sum += average_frame_distance(tensor_to_motion(poses, static_cast<int>(i), chunk[i]->b.frames,
                                                     config.joints, config.fps),
                                    chunk[i]->b);
  }
  generator->train();
  return sum / items.size();
}

}  // namespace

namespace {

// The run's config: the checkpoint's when resuming (its architecture and losses win over
// the request's), else the request's with what the data decides filled in.
ModelConfig run_config(const TrainRequest& request, const std::vector<Interaction>& train_data) {
  if (request.resume) return read_model_config(request.model_dir);
  ModelConfig config = request.config;
  if (config.class_ids.empty()) {
    std::set<int> labels;
    for (const Interaction& interaction : train_data) labels.insert(interaction.label);
    config.class_ids.assign(labels.begin(), labels.end());
  }
  if (config.reference_bones.empty()) config.reference_bones = reference_bone_lengths(train_data);
  if (config.conditioned() && config.default_start.empty())
    config.default_start = mean_start_pose(train_data);
  return config;
}

// The epoch's batch order. It depends only on (seed, epoch), so a resumed run sees the
// same batches.
std::vector<const Interaction*> epoch_order(const std::vector<const Interaction*>& train,
                                            const ModelConfig& config, int epoch) {
  std::vector<const Interaction*> order = train;
  Random rng(derive_seed(config.seed, "epoch" + std::to_string(epoch)));
  for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.next() % i]);
  return order;
}

// This worker's part of a batch: all of it alone; with a group, a contiguous share
// (sizes differ by at most one), weighted by its share of the batch.
struct Shard {
  std::vector<const Interaction*> items;
  double weight = 1.0;
};
Shard shard_of(const std::vector<const Interaction*>& items, const GradientGroup* group) {
  if (!group) return {items, 1.0};
  const size_t size = static_cast<size_t>(group->size()), rank = static_cast<size_t>(group->rank());
  const size_t begin = items.size() * rank / size, end = items.size() * (rank + 1) / size;
  return {std::vector<const Interaction*>(items.begin() + begin, items.begin() + end),
          static_cast<double>(end - begin) / static_cast<double>(items.size())};
}

// Gradients averaged over the group (the whole batch's gradient), then the step.
void step(torch::optim::Optimizer& optimizer, const std::vector<torch::Tensor>& parameters,
          GradientGroup* group, double weight) {
  if (group) group->average_gradients(parameters, weight);
  optimizer.step();
}

// One step of D_b and D_m on the batch's real B and the generator's (detached) B.
// batch: null for a worker whose share of the batch is empty (it still joins the step).
double discriminator_step(TrainingState& state, const ModelConfig& config, const Batch* batch,
                          const torch::Tensor& fake, GradientGroup* group, double weight) {
  state.discriminator_optimizer.zero_grad();
  double loss = 0;
  if (batch) {
    const DiscriminatorOutput real_out = state.discriminator->forward(
        judged_input(config, batch->b, batch->a), batch->mask, batch->lengths);
    const DiscriminatorOutput fake_out = state.discriminator->forward(
        judged_input(config, fake.detach(), batch->a), batch->mask, batch->lengths);
    torch::Tensor d_loss = torch::zeros({}, fake.options());
    if (config.adversarial)
      d_loss = d_loss + discriminator_unsupervised_loss(real_out, fake_out, config.real_label);
    if (config.multiclass)
      d_loss = d_loss +
               discriminator_supervised_loss(real_out, fake_out, batch->labels, config.real_label);
    d_loss.backward();
    loss = d_loss.item<double>();
  }
  step(state.discriminator_optimizer, state.discriminator->parameters(), group, weight);
  return loss;
}

struct GeneratorLosses {
  torch::Tensor total, l1, bone, continuity;
  // The adversarial and reaction terms in total, each as it weighs in (weight x term), in
  // the order of logged_term_names, for the training log.
  std::vector<torch::Tensor> weighted_terms;
  ReachTerm reach;  // not in total: its mean is over the whole batch (reach_of_batch)
};

// Adds a weighted term to a running sum and keeps it for the log.
void add_term(torch::Tensor& sum, GeneratorLosses& losses, const torch::Tensor& weighted) {
  losses.weighted_terms.push_back(weighted);
  sum = sum + weighted;
}

// The names of the terms GeneratorLosses::weighted_terms holds for config, in its order,
// then the reach term's: the training log's columns beyond the paper's.
std::vector<std::string> logged_term_names(const ModelConfig& config) {
  std::vector<std::string> names;
  const std::vector<std::pair<bool, const char*>> terms = {
      {config.adversarial, "adversarial"},
      {config.multiclass, "class_aware"},
      {config.interaction_loss, "contact"},
      {config.l2_loss, "l2"},
      {config.ground_loss, "ground"},
      {config.motion_loss, "motion"},
      {config.velocity_loss, "velocity"},
      {config.timing_loss, "timing"},
      {config.articulation_loss, "articulation"},
      {config.class_loss, "class"},
      {config.peak_speed_loss, "peak"},
      {config.reach_loss, "reach"}};
  for (const auto& [on, name] : terms)
    if (on) names.push_back(name);
  return names;
}

// Each clip's weight in a term that classes choose (config.timing_classes, peak_classes): 1
// for a clip of those classes (every clip when there are none: undefined, the plain mean),
// else 0.
torch::Tensor class_clip_weights(const ModelConfig& config, const std::vector<int>& classes,
                                 const torch::Tensor& labels) {
  if (classes.empty()) return {};
  const torch::Tensor index = labels.to(torch::kCPU).to(torch::kLong).contiguous();
  std::vector<float> weights(static_cast<size_t>(index.numel()), 0.0f);
  for (int64_t i = 0; i < index.numel(); ++i) {
    const int64_t label = index.data_ptr<int64_t>()[i];
    if (label < 0 || label >= static_cast<int64_t>(config.class_ids.size())) continue;
    const int id = config.class_ids[static_cast<size_t>(label)];
    weights[static_cast<size_t>(i)] = std::count(classes.begin(), classes.end(), id) ? 1.0f : 0.0f;
  }
  return torch::tensor(weights).to(labels.device());
}

// The adversarial terms: the discriminators' verdict on the generated B.
torch::Tensor adversarial_terms(TrainingState& state, const ModelConfig& config, const Batch& batch,
                                const torch::Tensor& generated_b, GeneratorLosses& losses) {
  torch::Tensor terms = torch::zeros({}, generated_b.options());
  const DiscriminatorOutput judged = state.discriminator->forward(
      judged_input(config, generated_b, batch.a), batch.mask, batch.lengths);
  if (config.adversarial) add_term(terms, losses, generator_unsupervised_loss(judged));
  if (config.multiclass) add_term(terms, losses, generator_supervised_loss(judged, batch.labels));
  return terms;
}

// The paper's terms on B (L1 against the recording, bones, continuity), each kept in
// `losses` for the log whether or not it weighs in.
torch::Tensor paper_terms(const ModelConfig& config, const Batch& batch,
                          const torch::Tensor& generated_b, const torch::Tensor& fit_mask,
                          const torch::Tensor& reference_bones, GeneratorLosses& losses) {
  static const auto bones = skeleton_bones();
  losses.l1 = shift_tolerant_l1_loss(generated_b, batch.b, fit_mask, config.l1_shift);
  // A start-conditioned B keeps its own body: the bones of its first pose.
  const torch::Tensor bone_reference =
      config.conditioned() ? bone_lengths(batch.start, bones).unsqueeze(1) : reference_bones;
  losses.bone = bone_loss(generated_b, batch.mask, bones, bone_reference);
  losses.continuity = continuity_loss(generated_b, batch.mask, config.continuity_k,
                                      config.continuity_dt, config.continuity_lambda);
  torch::Tensor terms = torch::zeros({}, generated_b.options());
  if (config.l1_loss) terms = terms + config.gamma * losses.l1;
  if (config.bone_loss) terms = terms + config.alpha * losses.bone;
  if (config.continuity_loss) terms = terms + config.beta * losses.continuity;
  return terms;
}

// The terms beyond the paper's that ask B to react as the recording does: contact,
// squared error, ground, motion, velocity, timing, articulation, the class head and the
// peak speed.
torch::Tensor reaction_terms(TrainingState& state, const ModelConfig& config, const Batch& batch,
                             const GeneratorOutput& generated, const torch::Tensor& fit_mask,
                             GeneratorLosses& losses) {
  const torch::Tensor& generated_b = generated.poses;
  torch::Tensor terms = torch::zeros({}, generated_b.options());
  if (config.interaction_loss)
    add_term(terms, losses,
             config.interaction_weight * interaction_loss(batch.a, generated_b, batch.b, fit_mask,
                                                          config.interaction_reach));
  if (config.l2_loss)
    add_term(terms, losses, config.l2_weight * l2_loss(generated_b, batch.b, fit_mask));
  if (config.ground_loss)
    add_term(terms, losses,
             config.ground_weight * ground_loss(batch.a, generated_b, batch.b, fit_mask));
  if (config.motion_loss)
    add_term(terms, losses, config.motion_weight * motion_loss(generated_b, batch.b, fit_mask));
  if (config.velocity_loss)
    add_term(terms, losses, config.velocity_weight * velocity_loss(generated_b, batch.b, fit_mask));
  if (config.timing_loss)
    add_term(terms, losses,
             config.timing_weight *
                 timing_loss(generated_b, batch.b, fit_mask, config.timing_about_torso,
                             class_clip_weights(config, config.timing_classes, batch.labels)));
  if (config.articulation_loss)
    add_term(terms, losses,
             config.articulation_weight *
                 articulation_loss(generated_b, batch.b, fit_mask, config.l1_shift));
  if (config.class_loss)
    add_term(terms, losses,
             config.class_weight * class_loss(state.generator->class_logits(generated.encoded),
                                              batch.labels, batch.mask));
  if (config.peak_speed_loss)
    add_term(terms, losses,
             config.peak_speed_weight *
                 peak_speed_loss(generated_b, batch.b, fit_mask,
                                 class_clip_weights(config, config.peak_classes, batch.labels)));
  return terms;
}

// The generator's loss on the batch: the adversarial terms, the paper's and the reaction
// terms; the reach term's parts beside them, which the step weighs itself. The terms
// against the recording count the frames of fit_mask (the batch's mask, or under the
// variety loss the closer samples' rows).
GeneratorLosses generator_losses(TrainingState& state, const ModelConfig& config,
                                 const Batch& batch, const GeneratorOutput& generated,
                                 const torch::Tensor& fit_mask,
                                 const torch::Tensor& reference_bones, bool adversarial) {
  const torch::Tensor& generated_b = generated.poses;
  GeneratorLosses losses;
  // In this order, the one the terms were built in before they had names, so that the
  // gradients sum in the same order and a run's weights stay bit for bit.
  losses.total = adversarial ? adversarial_terms(state, config, batch, generated_b, losses)
                             : torch::zeros({}, generated_b.options());
  losses.total =
      losses.total + paper_terms(config, batch, generated_b, fit_mask, reference_bones, losses);
  losses.total = losses.total + reaction_terms(state, config, batch, generated, fit_mask, losses);
  if (config.reach_loss)
    losses.reach = reach_term(batch.a, generated_b, batch.b, fit_mask, config.interaction_reach);
  return losses;
}

// How many samples of each clip a training step draws: one without a sampler, two with
// one, variety_samples under the variety loss.
int64_t samples_per_clip(const ModelConfig& config) {
  if (config.noise_dims <= 0) return 1;
  return config.variety_loss ? config.variety_samples : 2;
}

// What the generator reacts with in a training step: the batch, and for a model with a
// sampler the batch repeated once per sample with a fresh z for each copy.
struct StepInput {
  Batch batch;
  torch::Tensor noise;  // [S*B, noise_dims], or undefined
  int64_t clips = 0;    // B: rows k*B to (k+1)*B - 1 are sample k + 1
  int64_t samples = 1;  // S
};
StepInput step_input(const std::vector<const Interaction*>& items, const ModelConfig& config,
                     const torch::Device& device) {
  StepInput in;
  in.batch = to_device(make_batch(items, config), device);
  in.clips = in.batch.a.size(0);
  in.samples = samples_per_clip(config);
  if (config.sensor_noise > 0) in.batch = with_sensor_noise(in.batch, config.sensor_noise);
  if (in.samples > 1) {
    in.batch = repeated(in.batch, static_cast<int>(in.samples));
    in.noise = torch::randn({in.samples * in.clips, config.noise_dims}, in.batch.a.options());
  }
  return in;
}

// The frames the terms against the recording count: every real frame, or under the variety
// loss only those of each clip's sample closest to the recording in L1 (the first on a tie).
torch::Tensor fit_mask(const ModelConfig& config, const StepInput& in, const torch::Tensor& fake) {
  const torch::Tensor& mask = in.batch.mask;
  if (!config.variety_loss || in.samples < 2) return mask;
  torch::NoGradGuard no_grad;
  const torch::Tensor per_clip =
      ((fake - in.batch.b).abs().sum(2) * mask).sum(1) / mask.sum(1).clamp_min(1.0f);  // [S*B]
  const torch::Tensor closest = per_clip.view({in.samples, in.clips}).argmin(0);       // [B]
  const torch::Tensor chosen =
      torch::one_hot(closest, in.samples).t().reshape({-1}).to(mask.dtype());  // [S*B]
  return mask * chosen.unsqueeze(1);
}

// The sampler's hinge between each clip's consecutive samples, averaged over the pairs
// (zero without a sampler).
torch::Tensor diversity_term(const ModelConfig& config, const StepInput& in,
                             const torch::Tensor& fake) {
  if (in.samples < 2) return torch::zeros({}, fake.options());
  const torch::Tensor mask = in.batch.mask.narrow(0, 0, in.clips);
  torch::Tensor sum = torch::zeros({}, fake.options());
  for (int64_t k = 0; k + 1 < in.samples; ++k)
    sum = sum + diversity_loss(fake.narrow(0, k * in.clips, in.clips),
                               fake.narrow(0, (k + 1) * in.clips, in.clips), mask,
                               config.diversity_target);
  return sum / static_cast<double>(in.samples - 1);
}

// The weighted reach term of this worker's share: its error sum over the meeting clips of
// the whole batch (all workers'), divided by the share's weight, which averaging the
// gradients multiplies back. Every worker joins the count's sum, an empty share too.
torch::Tensor reach_of_batch(const ModelConfig& config, const GeneratorLosses* losses,
                             GradientGroup* group, double weight) {
  std::vector<double> meeting = {losses ? losses->reach.meeting_clips : 0.0};
  if (group) group->sum(meeting);
  if (!losses) return {};
  return losses->reach.error_sum * (config.reach_weight / (std::max(meeting[0], 1.0) * weight));
}

// One training step on a batch: the discriminators, then the generator (and its moving
// average). With a group, this worker runs its share and the gradients are averaged.
// Adds the step's (whole-batch) losses to report.
void train_step(TrainingState& state, const ModelConfig& config,
                const std::vector<const Interaction*>& items, const torch::Tensor& reference_bones,
                GradientGroup* group, EpochReport& report) {
  const bool adversarial = config.adversarial || config.multiclass;
  const Shard shard = shard_of(items, group);
  std::optional<StepInput> in;
  GeneratorOutput generated;
  if (!shard.items.empty()) {
    in = step_input(shard.items, config, state.device);
    const Batch& batch = in->batch;
    generated =
        state.generator->forward(batch.a, batch.mask, batch.lengths, batch.start, in->noise);
  }
  const torch::Tensor& fake = generated.poses;
  const std::vector<std::string> term_names = logged_term_names(config);
  // generator, discriminator, L1, bone, continuity, diversity, then the named terms
  std::vector<double> losses(6 + term_names.size(), 0.0);
  if (adversarial)
    losses[1] =
        discriminator_step(state, config, in ? &in->batch : nullptr, fake, group, shard.weight);
  state.generator_optimizer.zero_grad();
  std::optional<GeneratorLosses> g;
  if (in)
    g = generator_losses(state, config, in->batch, generated, fit_mask(config, *in, fake),
                         reference_bones, adversarial);
  const torch::Tensor reach = config.reach_loss
                                  ? reach_of_batch(config, g ? &*g : nullptr, group, shard.weight)
                                  : torch::Tensor();
  if (in) {
    const torch::Tensor diversity = diversity_term(config, *in, fake);
    torch::Tensor total = g->total + config.diversity_weight * diversity;
    if (reach.defined()) total = total + reach;
    total.backward();
    losses[0] = total.item<double>();
    losses[2] = g->l1.item<double>();
    losses[3] = g->bone.item<double>();
    losses[4] = g->continuity.item<double>();
    losses[5] = diversity.item<double>();
    std::vector<torch::Tensor> terms = g->weighted_terms;
    if (reach.defined()) terms.push_back(reach);
    if (terms.size() != term_names.size())
      throw std::logic_error("train_step: the logged terms do not match logged_term_names");
    for (size_t i = 0; i < terms.size(); ++i) losses[6 + i] = terms[i].item<double>();
  }
  step(state.generator_optimizer, state.generator->parameters(), group, shard.weight);
  state.update_saved_weights(config);
  if (group) {
    for (double& value : losses) value *= shard.weight;
    group->sum(losses);
  }
  report.generator_loss += losses[0];
  report.discriminator_loss += losses[1];
  report.l1 += losses[2];
  report.bone += losses[3];
  report.continuity += losses[4];
  report.diversity += losses[5];
  if (report.terms.empty())
    for (const std::string& name : term_names) report.terms.emplace_back(name, 0.0);
  for (size_t i = 0; i < term_names.size(); ++i) report.terms[i].second += losses[6 + i];
}

// After an epoch: the validation AFD (the training L1 without a validation split, said
// by has_validation), the best generator saved, a checkpoint when due.
void finish_epoch(TrainingState& state, const ModelConfig& config, const TrainRequest& request,
                  const std::vector<const Interaction*>& validation, bool stopping,
                  EpochReport& report) {
  const fs::path dir(request.model_dir);
  ++state.epoch;
  if (!request.parallel.writes_files()) return;  // rank 0 validates and writes for the job
  report.has_validation = !validation.empty();
  report.validation_afd =
      validation.empty() ? report.l1
                         : validation_afd(state.saved(config), validation, config, state.device);
  if (report.validation_afd < state.best_validation_afd) {
    state.best_validation_afd = report.validation_afd;
    state.best_epoch = state.epoch;
    report.improved = true;
    save_generator_safetensors(state.saved(config), (dir / kGeneratorFile).string());
  }
  if (stopping || state.epoch % std::max(request.checkpoint_every, 1) == 0 ||
      state.epoch == request.epochs)
    save_checkpoint(state, (dir / kCheckpointFile).string());
}

// What a model folder holds (and what train may replace there): a new run into a folder
// holding anything else would overwrite a user's config.json beside their own files.
bool model_folder_file(const std::string& name) {
  return name == kConfigFile || name == kCheckpointFile || name == kGeneratorFile ||
         name == kTrainingLogFile || name == "classifiers" || name.rfind("eval", 0) == 0 ||
         name.find(".reactgan-tmp") != std::string::npos;
}

void require_model_folder(const fs::path& dir) {
  std::error_code error;
  if (!fs::exists(dir, error)) return;
  if (!fs::is_directory(dir, error))
    throw InputError("--out " + dir.string() + ": is a file, not a folder to train into");
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error))
    if (!model_folder_file(entry.path().filename().string()))
      throw InputError("--out " + dir.string() + ": holds " + entry.path().filename().string() +
                       ", which is not part of a reactgan model; train into a new or empty "
                       "folder, or a model folder (--resume continues one)");
}

// A new run writes its config; a resumed one continues from its checkpoint. Every worker
// of a data-parallel job then starts from rank 0's weights.
void start_or_resume(TrainingState& state, const ModelConfig& config, const TrainRequest& request,
                     GradientGroup* group) {
  const fs::path dir(request.model_dir);
  const std::string checkpoint_path = (dir / kCheckpointFile).string();
  if (request.resume) {
    if (!fs::exists(checkpoint_path))
      throw InputError(at_place(checkpoint_path, 0, "no checkpoint to resume from"));
    load_checkpoint(state, checkpoint_path);
  } else if (request.parallel.writes_files()) {
    if (!request.force) require_model_folder(dir);
    write_file_atomically((dir / kConfigFile).string(), config.to_json());
  }
  if (group)
    for (torch::nn::Module* module : {static_cast<torch::nn::Module*>(state.generator.get()),
                                      static_cast<torch::nn::Module*>(state.average.get()),
                                      static_cast<torch::nn::Module*>(state.discriminator.get())})
      group->broadcast(module->parameters());
}

// One epoch's steps over the shuffled training set; the report holds the mean losses.
EpochReport train_epoch(TrainingState& state, const ModelConfig& config,
                        const std::vector<const Interaction*>& train,
                        const torch::Tensor& reference_bones, GradientGroup* group, int epochs) {
  const std::vector<const Interaction*> order = epoch_order(train, config, state.epoch);
  EpochReport report;
  report.epoch = state.epoch + 1;
  report.epochs = epochs;
  int batches = 0;
  for (size_t begin = 0; begin < order.size(); begin += config.batch_size, ++batches) {
    const std::vector<const Interaction*> items(
        order.begin() + begin, order.begin() + std::min(order.size(), begin + config.batch_size));
    train_step(state, config, items, reference_bones, group, report);
  }
  for (double* value : {&report.generator_loss, &report.discriminator_loss, &report.l1,
                        &report.bone, &report.continuity, &report.diversity})
    *value /= std::max(batches, 1);
  for (auto& [name, value] : report.terms) value /= std::max(batches, 1);
  return report;
}

// Whether to stop after this epoch (Ctrl-C): all workers stop at the same epoch, or the
// others would wait forever.
bool stop_requested(const TrainRequest& request, GradientGroup* group) {
  bool stopping = request.stop && request.stop->load();
  if (group) {
    std::vector<double> stops = {stopping ? 1.0 : 0.0};
    group->sum(stops);
    stopping = stops[0] > 0;
  }
  return stopping;
}

}  // namespace

TrainResult train_reaction_gan(const TrainRequest& request,
                               const std::vector<Interaction>& train_data,
                               const std::vector<Interaction>& validation_data) {
  // For LibTorch's ops on this thread too (the discriminators' LSTMs): the fused
  // recurrences set it on their own threads.
  const FlushDenormals flush;
  const ModelConfig config = run_config(request, train_data);
  const std::vector<Interaction> windows =
      sliding_windows(with_augmented(train_data, config), config.window, config.window_stride);
  const std::vector<const Interaction*> train = usable(windows, config);
  const std::vector<const Interaction*> validation = usable(validation_data, config);
  if (train.empty()) throw InputError("no training sequences of the model's classes");

  // Every worker of a data-parallel job joins here.
  const std::unique_ptr<GradientGroup> group =
      request.parallel.enabled() ? std::make_unique<GradientGroup>(request.parallel) : nullptr;
  torch::manual_seed(config.seed);
  TrainingState state(config, preferred_device());
  start_or_resume(state, config, request, group.get());

  const torch::Tensor reference_bones = torch::tensor(config.reference_bones).to(state.device);
  std::optional<TrainingLog> log;
  if (request.parallel.writes_files()) log.emplace(request.model_dir, state.epoch);
  TrainResult result;
  state.generator->train();
  state.discriminator->train();
  while (state.epoch < request.epochs) {
    const auto start = std::chrono::steady_clock::now();
    EpochReport report =
        train_epoch(state, config, train, reference_bones, group.get(), request.epochs);
    const bool stopping = stop_requested(request, group.get());
    finish_epoch(state, config, request, validation, stopping, report);
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (log) log->add(report);
    result.history.push_back(report);
    if (request.on_epoch && request.parallel.writes_files()) request.on_epoch(report);
    if (stopping) {
      result.interrupted = true;
      break;
    }
  }
  result.epochs_done = state.epoch;
  result.best_epoch = state.best_epoch;
  result.best_validation_afd = state.best_validation_afd;
  result.has_validation = !validation.empty();
  return result;
}

struct TrainingSteps::State {
  ModelConfig config;
  TrainingState training;
  torch::Tensor reference_bones;
  explicit State(const ModelConfig& run)
      : config(run),
        training(run, preferred_device()),
        reference_bones(torch::tensor(run.reference_bones).to(training.device)) {}
};

TrainingSteps::TrainingSteps(const ModelConfig& config, const std::vector<Interaction>& data) {
  TrainRequest request;
  request.config = config;
  const ModelConfig run = run_config(request, data);
  torch::manual_seed(run.seed);
  state_ = std::make_unique<State>(run);
  state_->training.generator->train();
  state_->training.discriminator->train();
}

TrainingSteps::~TrainingSteps() = default;

void TrainingSteps::run(const std::vector<const Interaction*>& batch) {
  const FlushDenormals flush;  // as train_reaction_gan
  EpochReport ignored;
  train_step(state_->training, state_->config, batch, state_->reference_bones, nullptr, ignored);
}

}  // namespace reactgan
