#pragma once
// InputError: bad user input (a malformed file, an impossible option value). Carries the file and, where
// there is one, the 1-based line, so main() can print one line `FILE:LINE: what is wrong` and exit 2.
#include <stdexcept>
#include <string>

namespace ab {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, const std::string& what)
      : std::runtime_error(format(file, line, what)), file_(std::move(file)), line_(line) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 0 when there is no line

 private:
  static std::string format(const std::string& file, int line, const std::string& what) {
    // append() rather than operator+ chains: GCC 12 warns falsely (-Wrestrict) on the latter.
    std::string s;
    s.append(file);
    if (line > 0) s.append(":").append(std::to_string(line));
    if (!s.empty()) s.append(": ");
    s.append(what);
    return s;
  }
  std::string file_;
  int line_;
};

}  // namespace ab
