#pragma once
// reactgan's side of the training commands: listed in its --help, run in reactgan-train.
namespace CLI {
class App;
}

namespace reactgan::cli {

// Adds train, eval, crossval and demo to app's help (their options: reactgan train --help).
void list_training_commands(CLI::App& app);
// Replaces this process with reactgan-train from the folder of this executable, with the
// same arguments; returns 1 (after saying why) only when it cannot be started.
int run_training_executable(int argc, char** argv);

}  // namespace reactgan::cli
