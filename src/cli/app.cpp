#include "src/cli/app.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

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

namespace {

// REACTGAN_CHECK_ARGS=1: parse and validate the command line (options, values, required
// ones, the files CLI11 checks), then stop before the work. tests/docs runs the docs' long
// trainings so. The top-level app's parse-complete callback runs after all of that and
// before any command's own callback (replacing those would free the options they own).
void skip_work_when_checking(CLI::App& app) {
  const char* check = std::getenv("REACTGAN_CHECK_ARGS");
  if (!check || std::string(check) != "1") return;
  app.parse_complete_callback([] { throw CLI::Success(); });
}

// Every floating-point option of every command is finite: CLI11's Range lets NaN through
// (every comparison with it is false), and a NaN --contact-approach spun the contact
// solver forever.
void require_finite_numbers(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& value) {
        // strtod reads "nan", "inf" and "-inf" as numbers, which stream extraction does not.
        char* end = nullptr;
        const double number = std::strtod(value.c_str(), &end);
        const bool whole = end && end != value.c_str() && *end == '\0';
        return whole && !std::isfinite(number) ? std::string("must be a finite number")
                                               : std::string();
      },
      "FINITE");
  std::vector<CLI::App*> commands = app.get_subcommands([](CLI::App*) { return true; });
  commands.push_back(&app);
  for (CLI::App* command : commands)
    for (CLI::Option* option : command->get_options())
      if (option->get_type_name().find("FLOAT") != std::string::npos) option->check(finite);
}

}  // namespace

int run_app(CLI::App& app, int argc, char** argv) {
  skip_work_when_checking(app);
  require_finite_numbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help and --version exit 0; every mistake on the command line exits 1, as bad input
    // does (CLI11's own codes, 105 for a failed check, say nothing a script can use).
    return app.exit(error) == 0 ? 0 : 1;
  } catch (const InputError& error) {  // what the user can fix: names the file and place
    std::fprintf(stderr, "reactgan: error: %s\n", for_terminal(error.what()).c_str());
    return 1;
  } catch (const std::exception& error) {  // a bug in reactgan, not the user's doing
    std::fprintf(stderr,
                 "reactgan: error: %s (an internal error: please report it with the command "
                 "that caused it)\n",
                 for_terminal(error.what()).c_str());
    return 1;
  }
  return 0;
}

}  // namespace reactgan::cli
