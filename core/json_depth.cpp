#include "core/json_depth.h"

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

}  // namespace reactgan
