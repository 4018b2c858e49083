#pragma once
// Each subcommand lives in its own file and adds itself to the app here.
namespace CLI {
class App;
}

namespace reactgan::cli {

void add_info_command(CLI::App& app);
void add_synth_command(CLI::App& app);
void add_demo_command(CLI::App& app);
void add_train_command(CLI::App& app);
void add_react_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_convert_command(CLI::App& app);
void add_rig_command(CLI::App& app);
void add_crossval_command(CLI::App& app);

}  // namespace reactgan::cli
