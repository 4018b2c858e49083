#include "pipeline/model_location.h"

#include <algorithm>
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

// The shipped model called name, as an absolute folder, or "".
std::string find_shipped(const std::vector<fs::path>& places, const std::string& name) {
  const std::string found = find_model(places, {name});
  return found.empty() ? "" : fs::absolute(found).lexically_normal().string();
}

// A bare name ("sbu-lively"), not a path: what --model looks up among the shipped models.
bool is_plain_name(const std::string& model) {
  return !model.empty() && fs::path(model).filename() == model;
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
  const std::string found = find_shipped(places, name);
  if (!found.empty()) return found;
  throw InputError("no shipped model '" + name + "' in " + places.front().string() + ", " +
                   places.back().string() +
                   " or beside reactgan; train it with "
                   "scripts/train_shipped_models.sh");
}

std::string model_dir_named(const std::string& model,
                            const std::vector<std::string>& extra_places) {
  std::error_code error;
  if (fs::is_directory(model, error) || !is_plain_name(model)) return model;
  const std::string found = find_shipped(model_places(extra_places), model);
  return found.empty() ? model : found;
}

std::vector<std::string> shipped_model_names(const std::vector<std::string>& extra_places) {
  for (const fs::path& place : model_places(extra_places)) {
    std::vector<std::string> names;
    std::error_code error;
    for (const fs::directory_entry& entry : fs::directory_iterator(place, error))
      if (fs::exists(entry.path() / "generator.safetensors"))
        names.push_back(entry.path().filename().string());
    if (!names.empty()) {
      std::sort(names.begin(), names.end());
      return names;
    }
  }
  return {};
}

std::string generator_weights(const std::string& model_dir) {
  const fs::path weights = fs::path(model_dir) / "generator.safetensors";
  if (fs::exists(weights)) return weights.string();
  std::string shipped;
  for (const std::string& name : shipped_model_names())
    shipped += (shipped.empty() ? "" : ", ") + name;
  const std::string or_shipped =
      shipped.empty() ? std::string() : ", or name a shipped model: " + shipped;
  std::error_code error;
  if (model_dir.empty()) throw InputError("--model is empty: give a model folder" + or_shipped);
  if (fs::exists(model_dir, error) && !fs::is_directory(model_dir, error))
    throw InputError(model_dir +
                     ": not a model folder (a model is a folder holding "
                     "generator.safetensors)" +
                     or_shipped);
  if (!fs::exists(model_dir, error))
    throw InputError(model_dir + ": no such model folder" +
                     (is_plain_name(model_dir) ? ", nor a shipped model of that name" : "") +
                     "; train a model into it (reactgan train --out " + model_dir + ")" +
                     or_shipped);
  throw InputError(weights.string() + ": no generator weights; train a model into " + model_dir +
                   " first" + or_shipped);
}

}  // namespace reactgan::pipeline
