#pragma once
// InputError: the one error type for bad user input in every layer (a malformed model or scene file, an
// impossible option or scene value). Carries the file and, where there is one, the 1-based line, so main()
// can print one line `FILE:LINE: what is wrong` and exit 2. io and render throw it, and main() catches it.
//
// GeometryError: geometry's own refusal (a mesh OpenSubdiv rejects, a knot vector out of order, a triangle
// cap below one cell per span). Geometry knows no files and no command-line options, so its messages name
// neither; the layer that knows the file turns it into an InputError through inputErrorsAt(), once.
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace ab {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, const std::string& message)
      : std::runtime_error(format(file, line, message)), file_(std::move(file)), line_(line), message_(message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }                       // 0 when there is no line
  const std::string& message() const { return message_; }  // what is wrong, without file and line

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
  std::string message_;
};

class GeometryError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Runs work() and returns its result; a GeometryError it throws becomes InputError(file, line, prefix + what).
template <class Work>
decltype(auto) inputErrorsAt(const std::string& file, int line, Work&& work, std::string_view prefix = {}) {
  try {
    return std::forward<Work>(work)();
  } catch (const GeometryError& e) {
    std::string message(prefix);
    message.append(e.what());
    throw InputError(file, line, message);
  }
}

}  // namespace ab
