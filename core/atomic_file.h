#pragma once
// Writes a file so that readers see either the old content or the whole new one: the bytes
// go to a temporary file beside the target, which is then renamed over it. A crash or a
// full disk never leaves a half-written file under the target's name.
#include <string>
#include <string_view>

namespace reactgan {

// Creates missing parent folders. Throws InputError naming the path on failure.
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace reactgan
