#pragma once
// What both executables share: the app's name, description and version, and how errors
// reach the user (exit status 1 and one line on stderr: "reactgan: error: ...").
#include <CLI/CLI.hpp>
#include <memory>

namespace reactgan::cli {

std::unique_ptr<CLI::App> make_app();
int run_app(CLI::App& app, int argc, char** argv);

}  // namespace reactgan::cli
