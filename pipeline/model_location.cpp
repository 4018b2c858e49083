#include "pipeline/model_location.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "core/error.h"

namespace reactgan::pipeline {

namespace fs = std::filesystem;

namespace {

// Where shipped models may lie, in the order they are looked in.
std::vector<fs::path> model_places(const std::vector<std::string>& extra_places) {
  std::error_code error;
  const fs::path binary_dir = fs::read_symlink("/proc/self/exe", error).parent_path();
  std::vector<fs::path> places = {fs::path("models")};
  places.insert(places.end(), extra_places.begin(), extra_places.end());
  if (!error)
    places.insert(places.end(), {binary_dir / ".." / "share" / "reactgan" / "models",
                                 binary_dir / ".." / ".." / "models"});
  places.push_back(fs::path(REACTGAN_SOURCE_DIR) / "models");
  return places;
}

// The first place holding one of names with its weights, or "".
std::string find_model(const std::vector<fs::path>& places, const std::vector<std::string>& names) {
  for (const fs::path& place : places)
    for (const std::string& name : names)
      if (fs::exists(place / name / "generator.safetensors"))
        return (place / name).lexically_normal().string();
  return "";
}

}  // namespace

std::string default_model_dir(const std::vector<std::string>& extra_places) {
  if (const char* chosen = std::getenv("REACTGAN_MODEL"); chosen && *chosen) return chosen;
  const std::vector<fs::path> places = model_places(extra_places);
  const std::string found = find_model(places, {"sbu", "sbu-fold1"});
  return found.empty() ? (places.back() / "sbu").string() : found;
}

std::string shipped_model_dir(const std::string& name,
                              const std::vector<std::string>& extra_places) {
  const std::vector<fs::path> places = model_places(extra_places);
  const std::string found = find_model(places, {name});
  if (!found.empty()) return fs::absolute(found).lexically_normal().string();
  throw InputError("no shipped model '" + name + "' in " + places.front().string() + ", " +
                   places.back().string() +
                   " or beside reactgan; train it with "
                   "scripts/train_shipped_models.sh");
}

std::string generator_weights(const std::string& model_dir) {
  const fs::path weights = fs::path(model_dir) / "generator.safetensors";
  if (!fs::exists(weights))
    throw InputError(weights.string() + ": no generator weights; train a model into " + model_dir +
                     " first");
  return weights.string();
}

}  // namespace reactgan::pipeline
