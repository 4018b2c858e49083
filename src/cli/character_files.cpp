#include "cli/character_files.h"

#include <filesystem>

#include "bvh.h"
#include "retarget/humanoid_fit.h"

namespace reactgan::cli {

std::vector<WrittenCharacter> write_bvh_pair(const Interaction& interaction,
                                             const std::string& out) {
  namespace fs = std::filesystem;
  const fs::path base(out);
  const fs::path stem = base.parent_path() / base.stem();
  std::vector<WrittenCharacter> written;
  for (const auto& [motion, name] : {std::pair{&interaction.a, "A"}, {&interaction.b, "B"}}) {
    if (motion->empty()) continue;
    const IkResult fit = fit_humanoid(*motion);
    const std::string path = stem.string() + "_" + name + ".bvh";
    write_bvh(path, fit.rig, fit.animation);
    written.push_back({path, fit.mean_error_m, fit.max_error_m});
  }
  return written;
}

}  // namespace reactgan::cli
