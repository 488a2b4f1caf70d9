#pragma once
// Private to mesh_header_check.cpp and ply_check.cpp: the number parsing and the messages that the OFF, PLY
// and STL checks share.
#include "base/input_error.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace ab::mesh_check {

inline bool parseLong(const std::string& t, long& x) {
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
  return ec == std::errc() && end == t.data() + t.size();
}

inline bool parseDouble(const std::string& t, double& x) {
  const char* b = t.data() + (!t.empty() && t[0] == '+');
  auto [end, ec] = std::from_chars(b, t.data() + t.size(), x);
  return !t.empty() && ec == std::errc() && end == t.data() + t.size();
}

// OpenMesh reads coordinates as floats: a larger value fails its streams (OFF, PLY) or is clamped (STL).
inline bool fitsFloat(double x) { return std::abs(x) <= std::numeric_limits<float>::max(); }

inline std::string tooLarge(long count, const char* what, std::uintmax_t fileSize) {
  return "declares " + std::to_string(count) + " " + what + ", more than a file of " + std::to_string(fileSize) +
         " bytes can hold";
}

// "face 7: " for item 7 of element `face`.
inline std::string itemWhere(std::string_view element, long item) {
  return std::string(element) + " " + std::to_string(item) + ": ";
}

// A face's vertex index (OFF and PLY faces, ASCII and binary): refused outside 0 .. vertices - 1.
inline void checkVertexIndex(const std::string& file, int line, std::string_view element, long item, long index,
                             long vertices) {
  if (index < 0 || index >= vertices)
    throw InputError(file, line,
                     itemWhere(element, item) + "vertex index " + std::to_string(index) + " out of range (" +
                         std::to_string(vertices) + " vertices)");
}

}  // namespace ab::mesh_check
