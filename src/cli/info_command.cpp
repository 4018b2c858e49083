// reactgan info: what a dataset holds, and which of its files are bad.
#include <CLI/CLI.hpp>
#include <memory>

#include "src/cli/commands.h"
#include "src/cli/data_options.h"
#include "src/cli/summary_table.h"

namespace reactgan::cli {

void add_info_command(CLI::App& app) {
  struct Options {
    DataSource source;
    bool per_set = true;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "info", "Summarise a dataset: sequences and frames per class and set, and the bad files");
  add_data_source_options(*command, options->source);
  command->add_flag("!--no-sets", options->per_set, "leave out the per-set table");
  command->callback([options] {
    const DatasetScan scan = load_data_source(options->source);
    print_dataset_summary(scan, options->per_set, stdout);
  });
}

}  // namespace reactgan::cli
