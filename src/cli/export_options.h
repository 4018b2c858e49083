#pragma once
// --rig, --map, --smooth, --smooth-window, --foot-contacts, --contacts, --max-turn, ...:
// the rig and IK options of export, react and convert. Call pipeline::load_export_rig
// after parsing.
#include "pipeline/character_files.h"

namespace CLI {
class App;
}

namespace reactgan::cli {

void add_export_options(CLI::App& command, pipeline::ExportOptions& options);

}  // namespace reactgan::cli
