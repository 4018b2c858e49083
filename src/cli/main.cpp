// reactgan: synthesise the reactive half of a two-person interaction.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli/commands.h"
#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App app{
      "reactgan: given the motion of character A, synthesise how character B reacts\n"
      "(GAN-based reactive motion synthesis, Men et al.), and work with interaction datasets."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "reactgan 0.1.0");
  reactgan::cli::add_info_command(app);
  reactgan::cli::add_synth_command(app);
  reactgan::cli::add_train_command(app);
  reactgan::cli::add_react_command(app);
  reactgan::cli::add_eval_command(app);
  reactgan::cli::add_crossval_command(app);
  reactgan::cli::add_export_command(app);
  reactgan::cli::add_convert_command(app);
  reactgan::cli::add_rig_command(app);
  reactgan::cli::add_demo_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const reactgan::InputError& error) {
    std::fprintf(stderr, "reactgan: error: %s\n", error.what());
    return 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "reactgan: error: %s\n", error.what());
    return 1;
  }
  return 0;
}
