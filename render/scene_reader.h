#pragma once
// Private to render/ (scene.cpp and scene_attributes.cpp): the scene parser's JSON walker and the few
// attribute-entry readers the other sections need. The entries of "attributes" (names, ramps, ranges,
// fields) are the largest part of the format and change on their own, so they live apart from the sections
// that lay them out (layout, background, continuity, camera, image, ...); both halves must report errors
// the same way, hence one SceneReader.
#include "render/json_locations.h"
#include "render/ramps.h"
#include "render/scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ab::scene_parse {

using Json = nlohmann::json;

// Walks the parsed JSON with the JSON pointer of each value, so every complaint names its line.
class SceneReader {
 public:
  SceneReader(const std::string& text, std::string file) : file_(std::move(file)), locations_(text) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    throw InputError(file_, locations_.line(pointer), message);
  }

  void allowKeys(const Json& object, const std::string& pointer, const std::vector<std::string_view>& keys) const {
    if (!object.is_object()) fail(pointer, "'" + name(pointer) + "' must be an object");
    for (const auto& item : object.items()) {
      if (std::none_of(keys.begin(), keys.end(), [&](std::string_view k) { return item.key() == k; }))
        fail(pointer + "/" + item.key(), "unknown key '" + item.key() + "' in " + where(pointer));
    }
  }

  double number(const Json& j, const std::string& pointer) const {
    if (!j.is_number()) fail(pointer, "'" + name(pointer) + "' must be a number");
    return j.get<double>();
  }
  int line(const std::string& pointer) const { return locations_.line(pointer); }
  int integer(const Json& j, const std::string& pointer, int lo, int hi) const {
    if (!j.is_number_integer() || j.get<long long>() < lo || j.get<long long>() > hi)
      fail(pointer,
           "'" + name(pointer) + "' must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return j.get<int>();
  }
  bool boolean(const Json& j, const std::string& pointer) const {
    if (!j.is_boolean()) fail(pointer, "'" + name(pointer) + "' must be true or false");
    return j.get<bool>();
  }
  std::string string(const Json& j, const std::string& pointer) const {
    if (!j.is_string()) fail(pointer, "'" + name(pointer) + "' must be a string");
    return j.get<std::string>();
  }
  glm::dvec2 pair(const Json& j, const std::string& pointer) const {
    if (!j.is_array() || j.size() != 2) fail(pointer, "'" + name(pointer) + "' must be a list of 2 numbers");
    return {number(j[0], pointer + "/0"), number(j[1], pointer + "/1")};
  }
  glm::dvec3 triple(const Json& j, const std::string& pointer) const {
    if (!j.is_array() || j.size() != 3) fail(pointer, "'" + name(pointer) + "' must be a list of 3 numbers");
    return {number(j[0], pointer + "/0"), number(j[1], pointer + "/1"), number(j[2], pointer + "/2")};
  }
  glm::vec3 color(const Json& j, const std::string& pointer) const {
    if (j.is_string()) {
      if (auto c = parseHexColor(j.get<std::string>())) return *c;
      fail(pointer, "bad colour '" + j.get<std::string>() + "' (use \"#rrggbb\" or [r, g, b] in 0..1)");
    }
    glm::dvec3 c = triple(j, pointer);
    if (std::min({c.x, c.y, c.z}) < 0.0 || std::max({c.x, c.y, c.z}) > 1.0)
      fail(pointer, "colour components must lie in [0, 1]");
    return glm::vec3(c);
  }

 private:
  static std::string name(const std::string& pointer) { return pointer.substr(pointer.rfind('/') + 1); }
  static std::string where(const std::string& pointer) { return pointer.empty() ? "the scene" : "'" + pointer + "'"; }

  std::string file_;
  JsonLocations locations_;
};

// The continuity attributes' names, for messages (the catalogue's line family).
std::string lineAttributeNames();

// The continuity attribute called `name`, or LineAttribute::None.
LineAttribute lineAttributeFromName(const std::string& name);

// The catalogue's attribute a.kind (geometric, highlight or continuity), with the defaults of its row.
void resolveAttributeName(const SceneReader& r, AttributeSpec& a, const std::string& p);

// The "attributes" list into s.attributes (and s.fields for the non-geometric entries).
void readAttributes(const SceneReader& r, const Json& j, Scene& s);

}  // namespace ab::scene_parse
