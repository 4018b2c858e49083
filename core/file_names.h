#pragma once
// File-name helpers shared by every reader and writer that dispatches on an extension.
#include <cctype>
#include <filesystem>
#include <string>

namespace reactgan {

// ".glb" for "clip.GLB": extensions are matched without regard to case.
inline std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace reactgan
