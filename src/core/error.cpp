#include "core/error.h"

namespace reactgan {

std::string at_place(const std::string& path, long line, const std::string& message) {
  if (line > 0) return path + ":" + std::to_string(line) + ": " + message;
  return path + ": " + message;
}

}  // namespace reactgan
