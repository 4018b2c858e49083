#pragma once
// A JSON text's nesting, checked before parsing: a million nested arrays in a file a user or
// an attacker hands over (an eval.json, a config, a map) cost gigabytes to build and blow
// the stack of any code that walks them. reactgan's own files nest at most 5 levels.
#include <optional>
#include <string>
#include <string_view>

namespace reactgan {

inline constexpr int kMaxJsonDepth = 64;

// Throws InputError naming source and the line where the nesting passes max_depth.
void require_json_depth(std::string_view text, const std::string& source,
                        int max_depth = kMaxJsonDepth);

// A JSON file's text, its nesting checked (require_json_depth); nothing when it cannot be
// opened (each reader says what it wanted).
std::optional<std::string> read_json_text(const std::string& path, int max_depth = kMaxJsonDepth);

}  // namespace reactgan
