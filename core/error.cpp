#include "core/error.h"

namespace reactgan {

std::string at_place(const std::string& path, long line, const std::string& message) {
  if (line > 0) return path + ":" + std::to_string(line) + ": " + message;
  return path + ": " + message;
}

std::string printable(const std::string& text, size_t limit) {
  std::string out;
  for (char c : text.substr(0, limit)) out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  return text.size() > limit ? out + "..." : out;
}

}  // namespace reactgan
