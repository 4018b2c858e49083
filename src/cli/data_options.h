#pragma once
// --data, --seed, --per-class, --fps (where the interactions come from) and --fold, --loso,
// --classes, --validation-every (the split), shared by info, train, eval, crossval and demo.
#include <optional>

#include "datasets/data_source.h"
#include "datasets/experiment_data.h"

namespace CLI {
class App;
}

namespace reactgan::cli {

void add_data_source_options(CLI::App& command, DataSource& source);
// --roles: which of a strike's two people is A; `default_said` says what applies without it.
void add_roles_option(CLI::App& command, std::optional<Roles>& roles, const char* default_said);
void add_split_options(CLI::App& command, SplitOptions& split);
// --validation-every alone (crossval has its own unit options beside it).
void add_validation_option(CLI::App& command, SplitOptions& split);
// prepare_experiment, with the files it skipped said on stderr.
ExperimentData load_experiment(const DataSource& source, const SplitOptions& split);

}  // namespace reactgan::cli
