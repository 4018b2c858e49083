#pragma once
// Where the shipped model is when the user names none.
#include <string>

namespace reactgan::pipeline {

// $REACTGAN_MODEL; else models/sbu (trained on every SBU clip; an older install's
// models/sbu-fold1 too) in the working folder, beside an installed binary
// (BIN/../share/reactgan/models), in the repository the binary was built in
// (BIN/../../models, for build/bin), or where the source tree was at build time.
std::string default_model_dir();

// MODEL/generator.safetensors, or an InputError saying to train a model into MODEL.
std::string generator_weights(const std::string& model_dir);

}  // namespace reactgan::pipeline
