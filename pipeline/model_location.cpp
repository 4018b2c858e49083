#include "pipeline/model_location.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "core/error.h"

namespace reactgan::pipeline {

namespace fs = std::filesystem;

std::string default_model_dir() {
  if (const char* chosen = std::getenv("REACTGAN_MODEL"); chosen && *chosen) return chosen;
  std::error_code error;
  const fs::path binary_dir = fs::read_symlink("/proc/self/exe", error).parent_path();
  std::vector<fs::path> places = {fs::path("models")};
  if (!error)
    places.insert(places.end(), {binary_dir / ".." / "share" / "reactgan" / "models",
                                 binary_dir / ".." / ".." / "models"});
  places.push_back(fs::path(REACTGAN_SOURCE_DIR) / "models");
  for (const fs::path& place : places)
    for (const char* name : {"sbu", "sbu-fold1"})
      if (fs::exists(place / name / "generator.safetensors"))
        return (place / name).lexically_normal().string();
  return (places.back() / "sbu").string();
}

std::string generator_weights(const std::string& model_dir) {
  const fs::path weights = fs::path(model_dir) / "generator.safetensors";
  if (!fs::exists(weights))
    throw InputError(weights.string() + ": no generator weights; train a model into " + model_dir +
                     " first");
  return weights.string();
}

}  // namespace reactgan::pipeline
