#pragma once
// Where the shipped model is when the user names none.
#include <string>
#include <vector>

namespace reactgan::pipeline {

// $REACTGAN_MODEL; else models/sbu (trained on every SBU clip; an older install's
// models/sbu-fold1 too) in the working folder, beside an installed binary
// (BIN/../share/reactgan/models), in the repository the binary was built in
// (BIN/../../models, for build/bin), or where the source tree was at build time.
// extra_places are looked in after the working folder (the Python module's install: beside
// the module, not beside python).
std::string default_model_dir(const std::vector<std::string>& extra_places = {});

// The shipped model called name (e.g. "sbu-streaming"), looked for where default_model_dir
// looks; an InputError when it is in none of those places.
std::string shipped_model_dir(const std::string& name,
                              const std::vector<std::string>& extra_places = {});

// The model folder --model names: the folder itself when there is one, else the shipped
// model of that name ("sbu-lively" for models/sbu-lively, wherever shipped_model_dir finds
// it), else model as given (generator_weights then says what is missing).
std::string model_dir_named(const std::string& model,
                            const std::vector<std::string>& extra_places = {});

// The names of the shipped models in the first place that holds any ("sbu", "sbu-lively",
// ...), sorted; empty when there are none.
std::vector<std::string> shipped_model_names(const std::vector<std::string>& extra_places = {});

// MODEL/generator.safetensors, or an InputError saying to train a model into MODEL (and
// which shipped models there are to name instead).
std::string generator_weights(const std::string& model_dir);

}  // namespace reactgan::pipeline
