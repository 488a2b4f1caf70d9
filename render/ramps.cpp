#include "render/ramps.h"

#include "base/format.h"
#include "geometry/model/attribute_catalogue.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace ab {

namespace {

struct NamedRamp {
  const char* name;
  bool diverging;
  std::vector<const char*> colors;  // evenly spaced, low to high
};

// Viridis and magma: matplotlib's maps sampled at 10 points; Blues/Reds/Greens/Greys and RdBu: ColorBrewer;
// coolwarm: Moreland's diverging map (2009) at 9 points.
const std::array<NamedRamp, 9>& namedRamps() {
  static const std::array<NamedRamp, 9> ramps = {{
      {"viridis",
       false,
       {"#440154", "#482878", "#3e4a89", "#31688e", "#26828e", "#1f9e89", "#35b779", "#6dcd59", "#b4de2c", "#fde725"}},
      {"magma",
       false,
       {"#000004", "#180f3e", "#451077", "#721f81", "#9f2f7f", "#cd4071", "#f1605d", "#fd9567", "#fec98d", "#fcfdbf"}},
      {"blues",
       false,
       {"#f7fbff", "#deebf7", "#c6dbef", "#9ecae1", "#6baed6", "#4292c6", "#2171b5", "#08519c", "#08306b"}},
      {"reds",
       false,
       {"#fff5f0", "#fee0d2", "#fcbba1", "#fc9272", "#fb6a4a", "#ef3b2c", "#cb181d", "#a50f15", "#67000d"}},
      {"greens",
       false,
       {"#f7fcf5", "#e5f5e0", "#c7e9c0", "#a1d99b", "#74c476", "#41ab5d", "#238b45", "#006d2c", "#00441b"}},
      {"greys",
       false,
       {"#ffffff", "#f0f0f0", "#d9d9d9", "#bdbdbd", "#969696", "#737373", "#525252", "#252525", "#000000"}},
      {"coolwarm",
       true,
       {"#3b4cc0", "#6282ea", "#8db0fe", "#b8d0f9", "#dddddd", "#f5c4ad", "#f49a7b", "#de604d", "#b40426"}},
      {"RdBu",
       true,
       {"#67001f", "#b2182b", "#d6604d", "#f4a582", "#fddbc7", "#f7f7f7", "#d1e5f0", "#92c5de", "#4393c3", "#2166ac",
        "#053061"}},
      {"BuRd",
       true,
       {"#053061", "#2166ac", "#4393c3", "#92c5de", "#d1e5f0", "#f7f7f7", "#fddbc7", "#f4a582", "#d6604d", "#b2182b",
        "#67001f"}},
  }};
  return ramps;
}

const NamedRamp* findRamp(const std::string& name) {
  for (const NamedRamp& r : namedRamps())
    if (name == r.name) return &r;
  return nullptr;
}

}  // namespace

bool isNamedRamp(const std::string& name) { return findRamp(name) != nullptr; }
bool isDivergingRamp(const std::string& name) {
  const NamedRamp* r = findRamp(name);
  return r && r->diverging;
}

namespace {
std::string rampList(bool onlyDiverging) {
  std::string s;
  for (const NamedRamp& r : namedRamps())
    if (r.diverging || !onlyDiverging) s += (s.empty() ? "" : ", ") + std::string(r.name);
  return s;
}
}  // namespace

std::string namedRampList() { return rampList(false); }
std::string divergingRampList() { return rampList(true); }

std::optional<glm::vec3> parseHexColor(const std::string& text) {
  // Exactly '#' and six hex digits: sscanf's %x would also take signs and "0x" ("#-1-1-1").
  if (text.size() != 7 || text[0] != '#' ||
      !std::all_of(text.begin() + 1, text.end(), [](unsigned char c) { return std::isxdigit(c) != 0; }))
    return std::nullopt;
  const unsigned v = static_cast<unsigned>(std::stoul(text.substr(1), nullptr, 16));
  return glm::vec3(static_cast<float>(v >> 16), static_cast<float>((v >> 8) & 0xff), static_cast<float>(v & 0xff)) /
         255.0f;
}

int rampAttributeCode(const AttributeSpec& spec) { return spec.field >= 0 ? shared::kAttrField : spec.code; }

std::string attributeLegendDescription(const Scene& scene, const AttributeSpec& spec) {
  if (spec.field >= 0) {
    const FieldSpec& f = scene.fields.at(static_cast<std::size_t>(spec.field));
    // Short: the legend keeps what fits of "name: description".
    if (f.samples.empty())
      return "distance to " + std::filesystem::path(f.reference).stem().string() +
             (f.scale == 1.0 ? std::string() : " x " + formatNumber(f.scale));
    return "IDW samples" + (f.column == f.name ? std::string() : " (" + f.column + ")");
  }
  const AttributeRow* row = catalogueRow(spec.code);
  return row ? std::string(row->description) : std::string();
}

shared::RampParams makeRampParams(const AttributeSpec& spec, double lo, double hi, int code) {
  shared::RampParams r{};
  r.lo = static_cast<float>(lo);
  r.hi = static_cast<float>(hi);
  r.center = static_cast<float>(spec.center);
  r.kind = spec.diverging ? shared::kRampDiverging : shared::kRampSequential;
  r.scale = spec.logScale ? shared::kScaleLog : shared::kScaleLinear;
  r.steps = spec.steps;
  r.attributeCode = code;
  r.attributeParams = glm::vec4(spec.params);
  r.limited = spec.limited ? 1 : 0;
  r.below = static_cast<float>(spec.below);
  std::vector<glm::vec4> stops;
  if (!spec.stops.empty()) {
    // User stops sit at their values: positions relative to the range (stops outside it clamp).
    for (const ColorStop& s : spec.stops) {
      double t = hi > lo ? (s.value - lo) / (hi - lo) : 0.5;
      if (spec.logScale && s.value > 0.0 && lo > 0.0 && hi > lo) t = std::log(s.value / lo) / std::log(hi / lo);
      stops.emplace_back(s.color, static_cast<float>(std::clamp(t, 0.0, 1.0)));
    }
  } else {
    std::vector<glm::vec3> colors = spec.colors;
    if (colors.empty())
      for (const char* c : findRamp(spec.ramp)->colors) colors.push_back(*parseHexColor(c));
    for (std::size_t i = 0; i < colors.size(); ++i)
      stops.emplace_back(colors[i], static_cast<float>(i) / static_cast<float>(colors.size() - 1));
  }
  r.stopCount = static_cast<int>(stops.size());
  for (std::size_t i = 0; i < stops.size(); ++i) r.stops[i] = stops[i];
  return r;
}

}  // namespace ab
