#include "render/scene.h"

#include "kernels/gpu_layout.h"

#include "render/json_locations.h"
#include "render/ramps.h"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <string_view>

namespace ab {

namespace {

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

RangeSpec readRange(const SceneReader& r, const Json& j, const std::string& p) {
  RangeSpec range;
  if (j.is_string()) {
    const std::string name = j.get<std::string>();
    if (name == "minmax")
      range.kind = RangeKind::Minmax;
    else if (name != "auto")
      r.fail(p, "bad range '" + name + "' (use \"auto\", \"minmax\", [min, max] or {\"percentile\": [lo, hi]})");
    return range;
  }
  if (j.is_array()) {
    glm::dvec2 m = r.pair(j, p);
    if (!(m.x < m.y)) r.fail(p, "bad range: min must be below max");
    range.kind = RangeKind::Explicit;
    range.a = m.x;
    range.b = m.y;
    return range;
  }
  if (j.is_object()) {
    r.allowKeys(j, p, {"percentile"});
    if (!j.contains("percentile")) r.fail(p, "bad range: expected {\"percentile\": [lo, hi]}");
    glm::dvec2 q = r.pair(j["percentile"], p + "/percentile");
    if (!(q.x >= 0.0 && q.x < q.y && q.y <= 100.0))
      r.fail(p + "/percentile", "bad range: percentiles need 0 <= lo < hi <= 100");
    range.kind = RangeKind::Percentile;
    range.a = q.x;
    range.b = q.y;
    return range;
  }
  r.fail(p, "bad range (use \"auto\", \"minmax\", [min, max] or {\"percentile\": [lo, hi]})");
}

// "su sv ... k2", from the attribute table.
std::string knownAttributes() {
  std::string names;
  for (Attribute a : kAllAttributes) names += (names.empty() ? "" : " ") + std::string(attributeName(a));
  return names;
}

constexpr const char* kLineAttributeNames = "c1jump c2jump c3jump g1angle g2jump multiplicity class";

LineAttribute lineAttributeFromName(const std::string& name) {
  static const char* const names[] = {"c1jump", "c2jump", "c3jump", "g1angle", "g2jump", "multiplicity", "class"};
  for (int i = 0; i < 7; ++i)
    if (name == names[i]) return static_cast<LineAttribute>(i + 1);
  return LineAttribute::None;
}

// Geometric attribute, highlight or continuity attribute of a.name. Continuity attributes default to magma
// over the sampled range. Highlights default to hard black/white stripes over their
// fixed range [0, 1] (black below 0.5, white above), which an explicit ramp, steps or range overrides.
void resolveAttributeName(const SceneReader& r, AttributeSpec& a, const std::string& p) {
  if (a.name == "zebra" || a.name == "isophotes") {
    a.highlight = a.name == "zebra" ? Highlight::Zebra : Highlight::Isophotes;
    a.attribute = Attribute::N;
    a.ramp = "stops";
    const glm::vec3 black(0.0f), white(1.0f);
    a.stops = {{0.0, black}, {0.499, black}, {0.501, white}, {1.0, white}};
    a.range = {RangeKind::Explicit, 0.0, 1.0};
    return;
  }
  if (const LineAttribute line = lineAttributeFromName(a.name); line != LineAttribute::None) {
    a.line = line;
    a.attribute = Attribute::N;  // stand-in that fills the per-vertex slot
    a.ramp = "magma";
    a.range.kind = RangeKind::Minmax;
    return;
  }
  auto attr = attributeFromName(a.name);
  if (!attr)
    r.fail(p, "unknown attribute '" + a.name + "' (known: " + knownAttributes() + " zebra isophotes " +
                  kLineAttributeNames + ")");
  a.attribute = *attr;
}

// The ramp keys of an attribute entry (geometric or not): ramp, colors, stops, center, symmetric, range,
// steps and (`scaleKey`) the linear/log scale.
void readRamp(const SceneReader& r, const Json& j, const std::string& p, AttributeSpec& a, const char* scaleKey) {
  const bool hasColors = j.contains("colors"), hasStops = j.contains("stops");
  if (j.contains("ramp")) {
    a.stops.clear();
    a.ramp = r.string(j["ramp"], p + "/ramp");
    if (!isNamedRamp(a.ramp)) r.fail(p + "/ramp", "bad ramp '" + a.ramp + "' (known: " + namedRampList() + ")");
    if (hasColors || hasStops) r.fail(p + "/ramp", "bad ramp: give either 'ramp', 'colors' or 'stops'");
    a.diverging = isDivergingRamp(a.ramp);
  }
  if (hasColors && hasStops) r.fail(p + "/stops", "bad ramp: give either 'colors' or 'stops'");
  if (hasColors || hasStops) a.stops.clear();
  if (hasColors) {
    const Json& c = j["colors"];
    if (!c.is_array() || c.size() < 2 || c.size() > 3)
      r.fail(p + "/colors", "bad ramp: 'colors' needs 2 (single) or 3 (double) colours");
    for (std::size_t i = 0; i < c.size(); ++i) a.colors.push_back(r.color(c[i], p + "/colors/" + std::to_string(i)));
    a.ramp = "colors";
    a.diverging = c.size() == 3;
  }
  if (hasStops) {
    const Json& s = j["stops"];
    if (!s.is_array() || s.size() < 2 || s.size() > 16)
      r.fail(p + "/stops", "bad ramp: 'stops' needs 2..16 [value, colour] pairs");
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::string q = p + "/stops/" + std::to_string(i);
      if (!s[i].is_array() || s[i].size() != 2) r.fail(q, "bad ramp: a stop is [value, colour]");
      ColorStop stop{r.number(s[i][0], q + "/0"), r.color(s[i][1], q + "/1")};
      if (!a.stops.empty() && !(stop.value > a.stops.back().value)) r.fail(q, "bad ramp: stop values must increase");
      a.stops.push_back(stop);
    }
    a.ramp = "stops";
  }
  if (j.contains("center")) {
    a.center = r.number(j["center"], p + "/center");
    if (!a.diverging)
      r.fail(p + "/center", "bad ramp: 'center' needs a diverging ramp (" + divergingRampList() + " or 3 colors)");
  }
  if (j.contains("symmetric")) a.symmetric = r.boolean(j["symmetric"], p + "/symmetric");
  if (j.contains("range")) a.range = readRange(r, j["range"], p + "/range");
  const std::string scaleAt = p + "/" + (scaleKey ? scaleKey : "");
  if (scaleKey && j.contains(scaleKey)) {
    const std::string s = r.string(j[scaleKey], scaleAt);
    if (s != "linear" && s != "log") r.fail(scaleAt, "bad scale '" + s + "' (linear or log)");
    a.logScale = s == "log";
    if (a.logScale && a.diverging) r.fail(scaleAt, "bad ramp: a log scale needs a sequential ramp");
    if (a.logScale && a.range.kind == RangeKind::Explicit && !(a.range.a > 0.0))
      r.fail(p + "/range", "bad range: a log scale needs min > 0");
  }
  if (j.contains("steps")) a.steps = r.integer(j["steps"], p + "/steps", 0, 64);
  if (a.highlight != Highlight::None && a.range.kind != RangeKind::Explicit)
    r.fail(p + "/range", "bad range: '" + a.name + "' has the fixed range [0, 1] (give [min, max] or leave it out)");
  if (a.range.kind == RangeKind::Explicit && a.diverging && !(a.range.a < a.center && a.center < a.range.b))
    r.fail(p + "/range", "bad range: the center must lie inside [min, max] of a diverging ramp");
}

// The keys of an entry: its own and the ramp keys readRamp reads.
std::vector<std::string_view> keysWith(std::vector<std::string_view> keys) {
  for (std::string_view k : {"ramp", "center", "range", "colors", "steps", "stops", "symmetric"}) keys.push_back(k);
  return keys;
}

AttributeSpec readAttribute(const SceneReader& r, const Json& j, const std::string& p) {
  AttributeSpec a;
  if (j.is_string()) {
    a.name = j.get<std::string>();
    resolveAttributeName(r, a, p);
    return a;
  }
  r.allowKeys(j, p, keysWith({"name", "scale"}));
  if (!j.contains("name")) r.fail(p, "attribute needs a 'name'");
  a.name = r.string(j["name"], p + "/name");
  resolveAttributeName(r, a, p + "/name");
  readRamp(r, j, p, a, "scale");
  return a;
}

bool isFieldEntry(const Json& j) { return j.is_object() && (j.contains("samples") || j.contains("reference")); }

// A non-geometric entry: its inputs (FieldSpec) and, in `a`, its name and ramp. `scale` is the ramp's
// linear/log scale for samples and the spring constant (a number) for a reference.
FieldSpec readField(const SceneReader& r, const Json& j, const std::string& p, AttributeSpec& a) {
  FieldSpec f;
  f.line = r.line(p);
  if (!j.contains("name")) r.fail(p, "attribute needs a 'name'");
  f.name = r.string(j["name"], p + "/name");
  if (f.name.empty()) r.fail(p + "/name", "attribute name must not be empty");
  if (attributeFromName(f.name)) r.fail(p + "/name", "'" + f.name + "' is a geometric attribute's name");
  // The name becomes a key of probe/pick records, a CSV column and a PLY/VTU property.
  const bool plain = std::isalpha(static_cast<unsigned char>(f.name[0])) &&
                     std::all_of(f.name.begin(), f.name.end(),
                                 [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-' || c == '.'; });
  if (!plain)
    r.fail(p + "/name", "attribute name '" + f.name + "' must be a letter followed by letters, digits, _ - .");
  for (const char* reserved :
       {"face",     "u",      "v",     "point", "normal",    "x",     "y",     "z",    "nx",      "ny",    "nz",
        "distance", "inside", "pixel", "hit",   "attribute", "shown", "color", "span", "refined", "zebra", "isophotes"})
    if (f.name == reserved) r.fail(p + "/name", "attribute name '" + f.name + "' is a reserved record key");
  if (j.contains("samples")) {
    r.allowKeys(j, p, keysWith({"name", "samples", "column", "power", "neighbours", "space", "scale"}));
    f.samples = r.string(j["samples"], p + "/samples");
    f.column = j.contains("column") ? r.string(j["column"], p + "/column") : f.name;
    if (j.contains("power")) {
      f.power = r.number(j["power"], p + "/power");
      if (!(f.power > 0.0)) r.fail(p + "/power", "'power' must be positive");
    }
    if (j.contains("neighbours")) f.neighbours = r.integer(j["neighbours"], p + "/neighbours", 1, 1 << 30);
    if (j.contains("space")) {
      const std::string sp = r.string(j["space"], p + "/space");
      if (sp != "space" && sp != "parameter") r.fail(p + "/space", "'space' must be \"space\" or \"parameter\"");
      f.parameterSpace = sp == "parameter";
    }
  } else {
    r.allowKeys(j, p, keysWith({"name", "reference", "scale"}));
    f.reference = r.string(j["reference"], p + "/reference");
    if (j.contains("scale")) f.scale = r.number(j["scale"], p + "/scale");
  }
  a.name = f.name;
  a.attribute = Attribute::N;
  readRamp(r, j, p, a, f.samples.empty() ? nullptr : "scale");
  return f;
}

// Index of a lens attribute (layout cells, background): continuity attributes are refused.
int attributeIndex(const SceneReader& r, const Scene& s, const std::string& name, const std::string& p) {
  for (std::size_t i = 0; i < s.attributes.size(); ++i)
    if (s.attributes[i].name == name) {
      if (s.attributes[i].line != LineAttribute::None)
        r.fail(p, "'" + name +
                      "' is defined on knot lines and shared edges only: draw it with \"continuity\": "
                      "{\"attribute\": \"" +
                      name + "\"}, not in a lens");
      return static_cast<int>(i);
    }
  r.fail(p, "unknown attribute '" + name + "' (not in 'attributes')");
}

void readLayout(const SceneReader& r, const Json& j, Scene& s) {
  r.allowKeys(j, "/layout", {"cells"});
  if (!j.contains("cells")) r.fail("/layout", "layout needs 'cells'");
  const Json& rows = j["cells"];
  if (!rows.is_array() || rows.empty()) r.fail("/layout/cells", "'cells' must be a non-empty list of rows");
  s.cells.clear();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string p = "/layout/cells/" + std::to_string(i);
    if (!rows[i].is_array() || rows[i].empty()) r.fail(p, "a layout row must be a non-empty list");
    if (i > 0 && rows[i].size() != rows[0].size()) r.fail(p, "all layout rows need the same number of cells");
    std::vector<int> row;
    for (std::size_t k = 0; k < rows[i].size(); ++k) {
      const std::string q = p + "/" + std::to_string(k);
      row.push_back(rows[i][k].is_null() ? -1 : attributeIndex(r, s, r.string(rows[i][k], q), q));
    }
    s.cells.push_back(row);
  }
  if (s.rows() * s.columns() > shared::kMaxCells)
    r.fail("/layout/cells", "the layout may have at most " + std::to_string(shared::kMaxCells) + " cells");
}

void readCamera(const SceneReader& r, const Json& j, CameraSpec& c) {
  r.allowKeys(j, "/camera", {"auto", "azimuth", "elevation", "fov", "zoom", "eye", "target", "up"});
  if (j.contains("auto")) c.autoFrame = r.boolean(j["auto"], "/camera/auto");
  if (j.contains("eye") || j.contains("target")) {
    if (!j.contains("eye") || !j.contains("target")) r.fail("/camera", "camera needs both 'eye' and 'target'");
    if (j.contains("auto") && c.autoFrame) r.fail("/camera/auto", "'auto' camera conflicts with 'eye'/'target'");
    c.autoFrame = false;
    c.eye = r.triple(j["eye"], "/camera/eye");
    c.target = r.triple(j["target"], "/camera/target");
    // The view direction is target - eye: without one every pixel would be the same.
    if (!(glm::length(c.target - c.eye) > 0.0))
      r.fail("/camera/target", "'target' equals 'eye': the camera has no view direction");
  } else if (!c.autoFrame) {
    r.fail("/camera", "a camera without 'auto' needs 'eye' and 'target'");
  }
  if (j.contains("up")) c.up = r.triple(j["up"], "/camera/up");
  if (!c.autoFrame && !(glm::length(glm::cross(glm::normalize(c.target - c.eye), c.up)) > 1e-9))
    r.fail(j.contains("up") ? "/camera/up" : "/camera/target",
           "'up' is parallel to the view direction (target - eye): the picture's orientation is undefined");
  if (j.contains("azimuth")) c.azimuth = r.number(j["azimuth"], "/camera/azimuth");
  if (j.contains("elevation")) c.elevation = r.number(j["elevation"], "/camera/elevation");
  if (j.contains("zoom")) c.zoom = r.number(j["zoom"], "/camera/zoom");
  if (j.contains("fov")) c.fov = r.number(j["fov"], "/camera/fov");
  if (!(c.fov > 1.0 && c.fov < 170.0)) r.fail("/camera/fov", "'fov' must lie in (1, 170) degrees");
  if (!(c.zoom > 0.0)) r.fail("/camera/zoom", "'zoom' must be positive");
}

// The "tiling" section.
void readTiling(const SceneReader& r, const Json& j, Scene& s) {
  const Json& t = j["tiling"];
  r.allowKeys(t, "/tiling", {"space", "blocks", "size"});
  if (t.contains("space")) {
    const std::string v = r.string(t["space"], "/tiling/space");
    if (v != "parameter" && v != "pixel") r.fail("/tiling/space", "bad tiling space '" + v + "' (parameter or pixel)");
    s.space = v == "pixel" ? TilingSpace::Pixel : TilingSpace::Parameter;
    if (s.space == TilingSpace::Pixel) s.blocks = {160.0, 160.0};
  }
  if (t.contains("blocks") && t.contains("size")) r.fail("/tiling/size", "give either 'blocks' or 'size'");
  for (const char* key : {"blocks", "size"}) {
    if (!t.contains(key)) continue;
    const std::string p = std::string("/tiling/") + key;
    s.blocks = t[key].is_number() ? glm::dvec2(r.number(t[key], p)) : r.pair(t[key], p);
    if (!(s.blocks.x > 0.0 && s.blocks.y > 0.0)) r.fail(p, "'" + std::string(key) + "' must be positive");
  }
}

// The "lens" section.
void readLens(const SceneReader& r, const Json& j, Scene& s) {
  const Json& l = j["lens"];
  r.allowKeys(l, "/lens", {"size", "phase", "crawl"});
  if (l.contains("size")) s.lensSize = r.number(l["size"], "/lens/size");
  if (!(s.lensSize >= 0.0 && s.lensSize <= 1.0)) r.fail("/lens/size", "lens 'size' must lie in [0, 1]");
  if (l.contains("phase")) s.phase = r.pair(l["phase"], "/lens/phase");
  if (l.contains("crawl")) s.crawl = r.pair(l["crawl"], "/lens/crawl");
}

// The "background" section.
void readBackground(const SceneReader& r, const Json& j, Scene& s) {
  const std::string b = r.string(j["background"], "/background");
  if (b == "shaded")
    s.background = BackgroundMode::Shaded;
  else if (b == "none")
    s.background = BackgroundMode::None;
  else {
    s.background = BackgroundMode::Attribute;
    std::string names;
    for (const AttributeSpec& a : s.attributes) names += (names.empty() ? "" : ", ") + a.name;
    if (std::none_of(s.attributes.begin(), s.attributes.end(), [&](const AttributeSpec& a) { return a.name == b; }))
      r.fail("/background",
             "background '" + b + "' is not 'shaded', 'none' or an attribute of 'attributes' (" + names + ")");
    s.backgroundAttribute = attributeIndex(r, s, b, "/background");
  }
}

// The "overlays" section.
void readOverlays(const SceneReader& r, const Json& j, Scene& s) {
  const Json& o = j["overlays"];
  r.allowKeys(o, "/overlays", {"edges", "spans", "dashes", "isolines", "width"});
  if (o.contains("edges")) s.edges = r.boolean(o["edges"], "/overlays/edges");
  if (o.contains("spans")) {
    const Json& sp = o["spans"];
    if (sp.is_string() && sp.get<std::string>() == "dashed") {
      s.spans = true;
      s.spanDashes = 24;
    } else if (sp.is_string() || !sp.is_boolean()) {
      r.fail("/overlays/spans", "'spans' must be true, false or \"dashed\"");
    } else {
      s.spans = sp.get<bool>();
    }
  }
  if (o.contains("dashes")) s.spanDashes = r.integer(o["dashes"], "/overlays/dashes", 0, 10000);
  if (o.contains("isolines")) s.isolines = r.integer(o["isolines"], "/overlays/isolines", 0, 1000);
  if (o.contains("width")) s.lineWidth = r.number(o["width"], "/overlays/width");
  if (!(s.lineWidth > 0.0 && s.lineWidth <= 20.0)) r.fail("/overlays/width", "'width' must lie in (0, 20] px");
}

// The "precision" key: float, double or auto (docs/gpu-precision.md).
void readPrecision(const SceneReader& r, const Json& j, Scene& s) {
  const std::string e = r.string(j["precision"], "/precision");
  if (e != "auto" && e != "float" && e != "double")
    r.fail("/precision", "bad precision '" + e + "' (auto, float or double)");
  s.precision = e == "float" ? Precision::Float : e == "double" ? Precision::Double : Precision::Auto;
}

// The "evaluation" section.
void readEvaluation(const SceneReader& r, const Json& j, Scene& s) {
  const std::string e = r.string(j["evaluation"], "/evaluation");
  if (e != "exact" && e != "interpolated") r.fail("/evaluation", "bad evaluation '" + e + "' (exact or interpolated)");
  s.evaluation = e == "exact" ? Evaluation::Exact : Evaluation::Interpolated;
}

// The "image" section.
void readImage(const SceneReader& r, const Json& j, Scene& s) {
  const Json& im = j["image"];
  r.allowKeys(im, "/image", {"width", "height", "legend"});
  if (im.contains("width")) s.width = r.integer(im["width"], "/image/width", 16, 16384);
  if (im.contains("height")) s.height = r.integer(im["height"], "/image/height", 16, 16384);
  if (im.contains("legend")) s.legend = r.boolean(im["legend"], "/image/legend");
}

// The "tessellation" section.
void readTessellationSettings(const SceneReader& r, const Json& j, Scene& s) {
  const Json& t = j["tessellation"];
  r.allowKeys(t, "/tessellation", {"tolerance", "max_triangles", "max_edge"});
  if (t.contains("max_edge")) {
    s.maxEdge = r.number(t["max_edge"], "/tessellation/max_edge");
    if (!(s.maxEdge >= 0.0) || !std::isfinite(s.maxEdge))
      r.fail("/tessellation/max_edge", "'max_edge' must be 0 (automatic) or a positive length");
  }
  if (t.contains("tolerance")) {
    s.tolerance = r.number(t["tolerance"], "/tessellation/tolerance");
    // 0 means automatic; a subnormal tolerance would only make the triangle cap do all the work.
    if (s.tolerance != 0.0 && !(s.tolerance >= 1e-300))
      r.fail("/tessellation/tolerance", "'tolerance' must be 0 (automatic) or a positive number >= 1e-300");
  }
  if (t.contains("max_triangles"))
    s.maxTriangles = r.integer(t["max_triangles"], "/tessellation/max_triangles", 2, 16'000'000);
}

// The "highlights" section: zebra strips and isophote light (normalized where they are used, so that a
// written scene reads back the same numbers).
void readHighlights(const SceneReader& r, const Json& j, Scene& s) {
  const Json& h = j["highlights"];
  r.allowKeys(h, "/highlights", {"zebra", "isophotes"});
  const auto unit = [&r](const Json& v, const std::string& q) {
    const glm::dvec3 d = r.triple(v, q);
    if (!(glm::length(d) > 0.0)) r.fail(q, "'" + q.substr(q.rfind('/') + 1) + "' must be a non-zero direction");
    return d;
  };
  if (h.contains("zebra")) {
    const Json& z = h["zebra"];
    r.allowKeys(z, "/highlights/zebra", {"axis", "stripes"});
    if (z.contains("axis")) s.highlights.zebraAxis = unit(z["axis"], "/highlights/zebra/axis");
    if (z.contains("stripes")) s.highlights.zebraStripes = r.integer(z["stripes"], "/highlights/zebra/stripes", 1, 256);
  }
  if (h.contains("isophotes")) {
    const Json& i = h["isophotes"];
    r.allowKeys(i, "/highlights/isophotes", {"light", "bands"});
    if (i.contains("light")) s.highlights.light = unit(i["light"], "/highlights/isophotes/light");
    if (i.contains("bands")) s.highlights.isophoteBands = r.integer(i["bands"], "/highlights/isophotes/bands", 1, 256);
  }
}

// The "continuity" section: which continuity attribute the bands show (added to the attributes with its
// default ramp when they do not list it), band width, which lines, samples per line.
void readContinuity(const SceneReader& r, const Json& j, Scene& s) {
  const Json& c = j["continuity"];
  r.allowKeys(c, "/continuity", {"attribute", "width", "lines", "samples"});
  if (!c.contains("attribute"))
    r.fail("/continuity", "'continuity' needs an 'attribute' (" + std::string(kLineAttributeNames) + ")");
  const std::string name = r.string(c["attribute"], "/continuity/attribute");
  if (lineAttributeFromName(name) == LineAttribute::None)
    r.fail("/continuity/attribute", "'" + name + "' is not a continuity attribute (" + kLineAttributeNames + ")");
  const auto listed = std::find_if(s.attributes.begin(), s.attributes.end(),
                                   [&name](const AttributeSpec& a) { return a.name == name; });
  if (listed == s.attributes.end()) {
    if (s.attributes.size() >= static_cast<std::size_t>(shared::kMaxSlots))
      r.fail("/continuity/attribute",
             "no room for '" + name + "': 'attributes' already has " + std::to_string(shared::kMaxSlots) + " entries");
    AttributeSpec a;
    a.name = name;
    resolveAttributeName(r, a, "/continuity/attribute");
    s.attributes.push_back(a);
    s.continuity.attribute = static_cast<int>(s.attributes.size()) - 1;
  } else {
    s.continuity.attribute = static_cast<int>(listed - s.attributes.begin());
  }
  if (c.contains("width")) s.continuity.width = r.number(c["width"], "/continuity/width");
  if (!(s.continuity.width > 0.0 && s.continuity.width <= 64.0))
    r.fail("/continuity/width", "'width' must lie in (0, 64] px");
  if (c.contains("lines")) {
    const std::string l = r.string(c["lines"], "/continuity/lines");
    if (l != "all" && l != "knots" && l != "edges")
      r.fail("/continuity/lines", "bad lines '" + l + "' (all, knots or edges)");
    s.continuity.knotLines = l != "edges";
    s.continuity.sharedEdges = l != "knots";
  }
  if (c.contains("samples")) s.continuity.samples = r.integer(c["samples"], "/continuity/samples", 2, 4097);
}

// Everything after the attributes and the layout: one reader per section.
void readRest(const SceneReader& r, const Json& j, Scene& s) {
  if (j.contains("tiling")) readTiling(r, j, s);
  if (j.contains("lens")) readLens(r, j, s);
  if (j.contains("background")) readBackground(r, j, s);
  if (j.contains("lighting")) s.lighting = r.boolean(j["lighting"], "/lighting");
  if (j.contains("overlays")) readOverlays(r, j, s);
  if (j.contains("evaluation")) readEvaluation(r, j, s);
  if (j.contains("precision")) readPrecision(r, j, s);
  if (j.contains("camera")) readCamera(r, j["camera"], s.camera);
  if (j.contains("image")) readImage(r, j, s);
  if (j.contains("tessellation")) readTessellationSettings(r, j, s);
  if (j.contains("highlights")) readHighlights(r, j, s);
  if (j.contains("continuity")) readContinuity(r, j, s);
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& file) {
  if (const int deep = lineDeeperThanLimit(text))
    throw InputError(file, deep, "bad JSON: nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  Json j;
  try {
    j = Json::parse(text, nullptr, true, true);
  } catch (const Json::parse_error& e) {
    const std::size_t end = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
    std::string what = e.what();
    throw InputError(file, line, "bad JSON: " + what.substr(what.find(':') + 2));
  } catch (const Json::exception& e) {
    // e.g. out_of_range 406 "number overflow parsing '1e400'": no byte offset, so find the token.
    std::string what = e.what();
    what = what.substr(what.find(']') + 2);
    int line = 0;
    if (const auto q = what.find('\''); q != std::string::npos) {
      const std::string token = what.substr(q + 1, what.find('\'', q + 1) - q - 1);
      if (const auto at = text.find(token); !token.empty() && at != std::string::npos)
        line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    }
    throw InputError(file, line, "bad JSON: " + what);
  }
  SceneReader r(text, file);
  r.allowKeys(j, "",
              {"surface", "faces", "attributes", "layout", "tiling", "lens", "background", "lighting", "overlays",
               "evaluation", "precision", "camera", "image", "tessellation", "highlights", "continuity"});
  Scene s;
  s.file = file;
  if (!j.contains("surface")) r.fail("", "the scene needs a 'surface'");
  const Json& surf = j["surface"];
  if (surf.is_array()) {
    for (std::size_t i = 0; i < surf.size(); ++i)
      s.surfaces.push_back(r.string(surf[i], "/surface/" + std::to_string(i)));
    if (s.surfaces.empty()) r.fail("/surface", "'surface' needs at least one file");
  } else {
    s.surfaces.push_back(r.string(surf, "/surface"));
  }
  if (j.contains("faces")) {
    const Json& f = j["faces"];
    s.facesLine = r.line("/faces");
    if (f.is_string() && f.get<std::string>() == "all") {
    } else if (f.is_array()) {
      for (std::size_t i = 0; i < f.size(); ++i)
        s.faces.push_back(r.integer(f[i], "/faces/" + std::to_string(i), 0, 1 << 30));
    } else {
      r.fail("/faces", "'faces' must be \"all\" or a list of face indices");
    }
  }
  if (!j.contains("attributes")) r.fail("", "the scene needs 'attributes'");
  const Json& attrs = j["attributes"];
  if (!attrs.is_array() || attrs.empty() || attrs.size() > static_cast<std::size_t>(shared::kMaxSlots))
    r.fail("/attributes", "'attributes' must list 1.." + std::to_string(shared::kMaxSlots) + " attributes");
  std::set<std::string> names;
  for (std::size_t i = 0; i < attrs.size(); ++i) {
    const std::string p = "/attributes/" + std::to_string(i);
    if (isFieldEntry(attrs[i])) {
      AttributeSpec a;
      a.field = static_cast<int>(s.fields.size());
      s.fields.push_back(readField(r, attrs[i], p, a));
      s.attributes.push_back(std::move(a));
    } else {
      s.attributes.push_back(readAttribute(r, attrs[i], p));
    }
    if (!names.insert(s.attributes.back().name).second)
      r.fail(p, "attribute '" + s.attributes.back().name + "' is listed twice");
  }
  if (j.contains("layout")) {
    readLayout(r, j["layout"], s);
  } else {
    // Continuity attributes are drawn on lines, not in the default layout; with only those, no lenses.
    s.cells = {{}};
    for (std::size_t i = 0; i < s.attributes.size(); ++i)
      if (s.attributes[i].line == LineAttribute::None) s.cells[0].push_back(static_cast<int>(i));
    if (s.cells[0].empty()) s.cells[0].push_back(-1);
  }
  readRest(r, j, s);
  return s;
}

Scene loadScene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseScene(text.str(), path);
}

std::string surfacePath(const Scene& scene, std::size_t i) { return scenePath(scene, scene.surfaces.at(i)); }

std::string scenePath(const Scene& scene, const std::string& written) {
  const std::filesystem::path p(written);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(scene.file).parent_path() / p).lexically_normal().string();
}

}  // namespace ab
