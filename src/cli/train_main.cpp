// reactgan-train: the commands of reactgan that run LibTorch (train, eval, crossval, demo).
// `reactgan train ...` runs this; it can be run directly too.
#include <CLI/CLI.hpp>

#include "src/cli/app.h"
#include "src/cli/commands.h"
#include "src/cli/model_options.h"
#include "src/cli/worker_launcher.h"

int main(int argc, char** argv) {
  reactgan::cli::remember_command_line(argc, argv);  // for train --nproc's workers
  const std::unique_ptr<CLI::App> app = reactgan::cli::make_app();
  reactgan::cli::add_train_command(*app);
  reactgan::cli::add_eval_command(*app);
  reactgan::cli::add_crossval_command(*app);
  reactgan::cli::add_demo_command(*app);
  for (CLI::App* command : app->get_subcommands([](CLI::App*) { return true; }))
    reactgan::cli::add_threads_option(*command);
  return reactgan::cli::run_app(*app, argc, argv);
}
