#include "src/cli/training_launcher.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "src/cli/training_commands.h"

namespace reactgan::cli {

void list_training_commands(CLI::App& app) {
  for (const TrainingCommand& command : kTrainingCommands)
    app.add_subcommand(std::string(command.name), std::string(command.description))
        ->allow_extras();  // never parsed here: main() hands these to reactgan-train
}

int run_training_executable(int /*argc*/, char** argv) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path trainer =
      (error ? std::filesystem::path(argv[0]).parent_path() : self.parent_path()) /
      std::string(kTrainingExecutable);
  execv(trainer.c_str(), argv);
  std::fprintf(stderr,
               "reactgan: error: %s: cannot run it (%s); `reactgan %s` runs in %s, which is "
               "built and installed beside reactgan\n",
               trainer.c_str(), std::strerror(errno), argv[1],
               std::string(kTrainingExecutable).c_str());
  return 1;
}

}  // namespace reactgan::cli
