#pragma once
// The one exception type of reactgan's libraries: it carries a message that names the
// file and the place (line, field) and what was expected, so the CLI can print it as is.
#include <stdexcept>
#include <string>

namespace reactgan {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "path:line: message" (line <= 0 leaves the line out), the format compilers use, so
// editors and terminals can jump to the place.
std::string at_place(const std::string& path, long line, const std::string& message);

// A piece of a file fit for a message: at most `limit` characters, unprintable bytes as '?',
// "..." when cut (binary junk or a megabyte-long name must not flood a terminal).
std::string printable(const std::string& text, size_t limit = 40);

// Text for a terminal: control characters (an escape sequence in a file name would recolour
// or rewrite the user's terminal) become '?'; newlines, tabs and UTF-8 stay.
std::string for_terminal(const std::string& text);

}  // namespace reactgan
