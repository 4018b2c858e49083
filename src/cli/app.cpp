#include "src/cli/app.h"

#include <cstdio>
#include <exception>

#include "core/error.h"

namespace reactgan::cli {

std::unique_ptr<CLI::App> make_app() {
  auto app = std::make_unique<CLI::App>(
      "reactgan: given the motion of character A, synthesise how character B reacts\n"
      "(GAN-based reactive motion synthesis, Men et al.), and work with interaction datasets.",
      "reactgan");
  app->require_subcommand(1);
  app->set_version_flag("--version", "reactgan 0.1.0");
  return app;
}

int run_app(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const InputError& error) {  // what the user can fix: names the file and place
    std::fprintf(stderr, "reactgan: error: %s\n", error.what());
    return 1;
  } catch (const std::exception& error) {  // a bug in reactgan, not the user's doing
    std::fprintf(stderr,
                 "reactgan: error: %s (an internal error: please report it with the command "
                 "that caused it)\n",
                 error.what());
    return 1;
  }
  return 0;
}

}  // namespace reactgan::cli
