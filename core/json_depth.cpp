#include "core/json_depth.h"

#include <fstream>
#include <iterator>

#include "core/error.h"

namespace reactgan {

void require_json_depth(std::string_view text, const std::string& source, int max_depth) {
  int depth = 0;
  long line = 1;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (c == '\n') ++line;
    if (in_string) {  // brackets inside strings do not nest
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth)
        throw InputError(at_place(source, line,
                                  "JSON nested deeper than " + std::to_string(max_depth) +
                                      " levels; no reactgan file nests like that"));
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

std::optional<std::string> read_json_text(const std::string& path, int max_depth) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  require_json_depth(text, path, max_depth);
  return text;
}

}  // namespace reactgan
