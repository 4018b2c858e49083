#include "datasets/synthetic.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/skeleton.h"
#include "datasets/folds.h"
#include "datasets/internal/body_pose.h"
#include "datasets/internal/interaction_script.h"
#include "datasets/random.h"
#include "datasets/sbu_format.h"
#include "datasets/sbu_writer.h"

namespace reactgan {

namespace {

// A subject keeps its body across all the sets it appears in.
BodyShape subject_body(uint64_t seed, int subject) {
  Random rng(derive_seed(seed, "subject" + std::to_string(subject)));
  const BodyShape base = BodyShape::of_height(rng.uniform(1.55f, 1.92f));
  std::array<float, 8> proportions;
  for (float& p : proportions) p = 1.0f + rng.normal(0.04f);
  return base.scaled_segments(proportions);
}

// Kinect skeletons change bone lengths from frame to frame.
BodyShape jittered(const BodyShape& body, float relative_noise, Random& rng) {
  std::array<float, 8> factors;
  for (float& f : factors) f = 1.0f + rng.normal(relative_noise);
  return body.scaled_segments(factors);
}

void add_joint_noise(Eigen::Vector3f* joints, float sigma, Random& rng) {
  for (int j = 0; j < sbu::kJointCount; ++j) {
    joints[j].x() += rng.normal(sigma);
    joints[j].y() += rng.normal(sigma);
    joints[j].z() += rng.normal(1.5f * sigma);  // depth is the noisiest Kinect axis
  }
}

}  // namespace

Interaction synthesise_interaction(const SynthOptions& options, const std::string& set_name,
                                   int label, int sequence_index) {
  int subject_a = 0, subject_b = 0;
  if (!sbu_format::parse_set_name(set_name, subject_a, subject_b))
    throw std::invalid_argument("set name '" + set_name + "' is not of the form sAAsBB");
  char sequence[16];
  std::snprintf(sequence, sizeof sequence, "%03d", sequence_index + 1);
  Random rng(derive_seed(options.seed, set_name + "/" + std::to_string(label) + "/" + sequence));

  const int frames = rng.integer(options.min_frames, options.max_frames);
  const ScriptedInteraction script = script_interaction(label, frames, options.fps, rng);
  const BodyShape body_a = subject_body(options.seed, subject_a);
  const BodyShape body_b = subject_body(options.seed, subject_b);

  // The pair stands in front of the camera; A on the image's left (+X in SBU's metres).
  const float depth = rng.uniform(2.4f, 3.2f);
  const float floor = -rng.uniform(0.75f, 1.0f);
  const float pair_yaw = rng.uniform(-0.5f, 0.5f);
  const Eigen::Vector3f midpoint(rng.uniform(-0.3f, 0.3f), floor, depth);
  const Eigen::Vector3f a_to_b(-std::cos(pair_yaw), 0.0f, std::sin(pair_yaw));
  const Eigen::Vector3f base_a = midpoint - 0.5f * script.standing_distance * a_to_b;
  const Eigen::Vector3f base_b = midpoint + 0.5f * script.standing_distance * a_to_b;
  const float heading_a = std::atan2(a_to_b.x(), a_to_b.z()) + rng.normal(0.08f);
  const float heading_b = heading_a + 3.14159265f + rng.normal(0.12f);

  Interaction interaction;
  interaction.a = Motion(frames, sbu::kJointCount, options.fps);
  interaction.b = Motion(frames, sbu::kJointCount, options.fps);
  Eigen::Vector3f joints[sbu::kJointCount];
  for (int f = 0; f < frames; ++f) {
    pose_joints(jittered(body_a, options.bone_length_noise, rng), base_a, heading_a, script.a[f],
                joints);
    add_joint_noise(joints, options.joint_jitter_m, rng);
    for (int j = 0; j < sbu::kJointCount; ++j) interaction.a.at(f, j) = joints[j];
    pose_joints(jittered(body_b, options.bone_length_noise, rng), base_b, heading_b, script.b[f],
                joints);
    add_joint_noise(joints, options.joint_jitter_m, rng);
    for (int j = 0; j < sbu::kJointCount; ++j) interaction.b.at(f, j) = joints[j];
  }
  interaction.label = label;
  interaction.set_name = set_name;
  interaction.subject_a = subject_a;
  interaction.subject_b = subject_b;
  interaction.sequence = sequence;
  return interaction;
}

std::vector<Interaction> synthesise_dataset(const SynthOptions& options) {
  if (options.sequences_per_class < 1)
    throw std::invalid_argument("sequences per class must be at least 1");
  if (options.min_frames < 2 || options.max_frames < options.min_frames)
    throw std::invalid_argument("frame range must satisfy 2 <= min <= max");
  if (!(options.fps > 0.0f)) throw std::invalid_argument("fps must be positive");
  const std::vector<int> classes =
      options.classes.empty() ? sbu_format::paper_class_ids() : options.classes;
  std::vector<int> sorted_classes = classes;
  std::sort(sorted_classes.begin(), sorted_classes.end());
  std::vector<std::string> sets = options.sets.empty() ? all_official_sets() : options.sets;
  std::sort(sets.begin(), sets.end());
  std::vector<Interaction> out;
  for (const std::string& set : sets)
    for (int label : sorted_classes)
      for (int i = 0; i < options.sequences_per_class; ++i)
        out.push_back(synthesise_interaction(options, set, label, i));
  return out;
}

void write_sbu_dataset(const std::vector<Interaction>& interactions, const std::string& root,
                       const std::string& readme_text,
                       const std::function<void(int, int)>& progress) {
  namespace fs = std::filesystem;
  const int total = static_cast<int>(interactions.size());
  for (int i = 0; i < total; ++i) {
    const Interaction& interaction = interactions[i];
    char class_folder[16];
    std::snprintf(class_folder, sizeof class_folder, "%02d", interaction.label);
    const fs::path file = fs::path(root) / interaction.set_name / class_folder /
                          interaction.sequence / sbu_format::kSkeletonFile;
    write_sbu_file(file.string(), interaction);
    if (progress) progress(i + 1, total);
  }
  write_file_atomically((fs::path(root) / "README.txt").string(), readme_text);
}

std::string describe(const SynthOptions& options) {
  std::string classes;
  for (int id : options.classes.empty() ? sbu_format::paper_class_ids() : options.classes)
    classes += (classes.empty() ? "" : ", ") + sbu_format::class_name(id);
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "Synthetic two-person interactions written by reactgan in the SBU Kinect "
                "Interaction layout (<set>/<class>/<seq>/skeleton_pos.txt).\n"
                "seed %llu, %d sequences per set and class, %.3g fps, %d-%d frames, joint "
                "jitter %.3g m, bone-length noise %.3g\nclasses: %s\n",
                static_cast<unsigned long long>(options.seed), options.sequences_per_class,
                options.fps, options.min_frames, options.max_frames, options.joint_jitter_m,
                options.bone_length_noise, classes.c_str());
  return buffer;
}

}  // namespace reactgan
