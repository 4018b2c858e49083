#pragma once
// The commands that run LibTorch (train, eval, crossval, demo) live in a second
// executable, reactgan-train, beside reactgan: reactgan itself links no LibTorch, so react,
// export, convert, info, synth and rig start in milliseconds instead of loading ~300
// shared libraries. reactgan lists these commands in its --help and hands them on.
#include <string_view>

namespace reactgan::cli {

struct TrainingCommand {
  std::string_view name, description;
};

inline constexpr TrainingCommand kTrainingCommands[] = {
    {"train",
     "Train the reactive GAN (part-based attentive generator, dual discriminator) into a model "
     "folder"},
    {"eval",
     "Evaluate a model on the held-out fold: AFD, MPJPE, nearest-neighbour baseline, "
     "classifier accuracy, FID and diversity on its features"},
    {"crossval",
     "Cross-validate: train and evaluate every fold (or subject) of a split, keep each model "
     "under --out, resume where a run stopped, report mean and std over the units"},
    {"demo",
     "Run the pipeline on the embedded synthetic dataset: synthesise, write, load back, "
     "normalise and summarise"},
};

inline constexpr std::string_view kTrainingExecutable = "reactgan-train";

// The description of a command in kTrainingCommands (empty for others).
constexpr std::string_view training_command_description(std::string_view name) {
  for (const TrainingCommand& command : kTrainingCommands)
    if (command.name == name) return command.description;
  return {};
}

}  // namespace reactgan::cli
