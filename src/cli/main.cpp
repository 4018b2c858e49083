// reactgan: synthesise the reactive half of a two-person interaction. This executable links
// no LibTorch; train, eval, crossval and demo are handed to reactgan-train beside it.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "src/cli/app.h"
#include "src/cli/commands.h"
#include "src/cli/training_commands.h"
#include "src/cli/training_launcher.h"

int main(int argc, char** argv) {
  if (argc >= 2 && !reactgan::cli::training_command_description(argv[1]).empty())
    return reactgan::cli::run_training_executable(argc, argv);
  const std::unique_ptr<CLI::App> app = reactgan::cli::make_app();
  reactgan::cli::add_info_command(*app);
  reactgan::cli::add_synth_command(*app);
  reactgan::cli::list_training_commands(*app);
  reactgan::cli::add_react_command(*app);
  reactgan::cli::add_export_command(*app);
  reactgan::cli::add_convert_command(*app);
  reactgan::cli::add_rig_command(*app);
  return reactgan::cli::run_app(*app, argc, argv);
}
