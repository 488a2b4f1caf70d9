#pragma once
// oneLine: an error message as the one line it must stay. Messages echo names and values from files and
// options; control characters in them (a newline in a scene key, a tab in a path) are written as escapes.
// The executable's main() and the Python module's InputError print the same line.
#include <cstdio>
#include <string>

namespace ab {

inline std::string oneLine(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

}  // namespace ab
