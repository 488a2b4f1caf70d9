// The entries of "attributes": geometric attributes, highlights, continuity attributes and the
// non-geometric fields, each with its ramp, range and scale. These keys carry most of the format's rules
// (which ramp goes with which range, scale and centre), and the messages that explain them, so they are
// read here, apart from the sections of scene.cpp that only place the attributes (layout, background,
// continuity bands).
#include "render/scene_reader.h"

#include "geometry/model/attribute_catalogue.h"
#include "kernels/gpu_layout.h"

#include <glm/geometric.hpp>

#include <cctype>
#include <cmath>
#include <initializer_list>
#include <set>

namespace ab::scene_parse {

namespace {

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

// Every name an entry may give, from the catalogue.
std::string knownAttributes() {
  return catalogueNames(AttributeFamily::Surface) + " " + catalogueNames(AttributeFamily::Highlight) + " " +
         catalogueNames(AttributeFamily::Line);
}

}  // namespace

std::string lineAttributeNames() { return catalogueNames(AttributeFamily::Line); }

LineAttribute lineAttributeFromName(const std::string& name) {
  const AttributeRow* row = catalogueRow(name);
  if (!row || row->family != AttributeFamily::Line) return LineAttribute::None;
  return static_cast<LineAttribute>(row->code - shared::kAttrC1Jump + 1);
}

// The catalogue row of a.kind and its defaults: parameters, ramp. Continuity attributes take theirs over the
// sampled range (minmax). Highlights default to hard black/white stripes over their fixed range [0, 1]
// (black below 0.5, white above), which an explicit ramp, steps or range overrides.
void resolveAttributeName(const SceneReader& r, AttributeSpec& a, const std::string& p) {
  const AttributeRow* row = catalogueRow(a.kind);
  if (!row) r.fail(p, "unknown attribute '" + a.kind + "' (known: " + knownAttributes() + ")");
  a.code = row->code;
  a.params = defaultParameters(row->code);
  a.ramp = std::string(row->ramp.name);
  a.diverging = row->ramp.diverging;
  a.attribute = Attribute::N;  // the stand-in of highlights and continuity attributes (fills the per-vertex slot)
  switch (row->family) {
    case AttributeFamily::Highlight: {
      a.highlight = row->code == shared::kAttrZebra ? Highlight::Zebra : Highlight::Isophotes;
      const glm::vec3 black(0.0f), white(1.0f);
      a.stops = {{0.0, black}, {0.499, black}, {0.501, white}, {1.0, white}};
      a.range = {RangeKind::Explicit, 0.0, 1.0};
      return;
    }
    case AttributeFamily::Line:
      a.line = lineAttributeFromName(a.kind);
      a.range.kind = RangeKind::Minmax;
      return;
    case AttributeFamily::Surface:
      a.attribute = static_cast<Attribute>(row->code);
      return;
    case AttributeFamily::Field:
      break;
  }
  r.fail(p, "unknown attribute '" + a.kind + "' (known: " + knownAttributes() + ")");
}

namespace {

// The parameters of an entry (the catalogue row's keys): a direction of finite, nonzero length, or a limit.
void readParameters(const SceneReader& r, const Json& j, const std::string& p, AttributeSpec& a) {
  for (const AttributeParameter& param : catalogueRow(a.code)->params()) {
    const std::string key(param.key);
    if (!j.contains(key)) continue;
    const std::string q = p + "/" + key;
    if (param.offset == kLimitParameter) {
      a.below = r.number(j[key], q);
      a.limited = true;
      continue;
    }
    const glm::dvec3 d = r.triple(j[key], q);
    if (!(std::isfinite(glm::length(d)) && glm::length(d) > 0.0))
      r.fail(q, "'" + key + "' must be a direction of finite, nonzero length");
    for (int i = 0; i < 3; ++i) a.params[param.offset + i] = d[i];
  }
}

// A field's name or an entry's label becomes a key of probe/pick records, a CSV column and a PLY/VTU property.
void checkRecordKey(const SceneReader& r, const std::string& key, const std::string& p, const std::string& what) {
  const bool plain = !key.empty() && std::isalpha(static_cast<unsigned char>(key[0])) &&
                     std::all_of(key.begin(), key.end(),
                                 [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-' || c == '.'; });
  if (!plain) r.fail(p, what + " '" + key + "' must be a letter followed by letters, digits, _ - .");
  for (const char* reserved :
       {"face",     "u",      "v",     "point", "normal",    "x",     "y",     "z",    "nx",      "ny",    "nz",
        "distance", "inside", "pixel", "hit",   "attribute", "shown", "color", "span", "refined", "zebra", "isophotes"})
    if (key == reserved) r.fail(p, what + " '" + key + "' is a reserved record key");
}

// The label of an entry (default: its kind's name).
std::string readLabel(const SceneReader& r, const Json& j, const std::string& p, const std::string& kind) {
  if (!j.contains("label")) return kind;
  const std::string label = r.string(j["label"], p + "/label");
  if (label == kind) return label;
  checkRecordKey(r, label, p + "/label", "label");
  if (catalogueRow(label))
    r.fail(p + "/label", "label '" + label + "' is the name of another attribute (choose one of its own)");
  return label;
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
    a.name = a.kind = j.get<std::string>();
    resolveAttributeName(r, a, p);
    return a;
  }
  std::vector<std::string_view> keys = keysWith({"name", "scale", "label"});
  if (j.is_object() && j.contains("name")) {
    a.kind = r.string(j["name"], p + "/name");
    resolveAttributeName(r, a, p + "/name");
    for (const AttributeParameter& param : catalogueRow(a.code)->params()) keys.push_back(param.key);
  }
  r.allowKeys(j, p, keys);
  if (!j.contains("name")) r.fail(p, "attribute needs a 'name'");
  a.name = readLabel(r, j, p, a.kind);
  readParameters(r, j, p, a);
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
  checkRecordKey(r, f.name, p + "/name", "attribute name");
  if (j.contains("samples")) {
    r.allowKeys(j, p, keysWith({"name", "samples", "column", "power", "neighbours", "space", "scale"}));
    f.samples = r.string(j["samples"], p + "/samples");
    f.column = j.contains("column") ? r.string(j["column"], p + "/column") : f.name;
    if (j.contains("power")) {
      f.power = r.number(j["power"], p + "/power");
      // Weights d^-power: beyond 64 they underflow to 0 for every sample (NaN values, [nan, nan] ranges).
      if (!(f.power > 0.0 && f.power <= 64.0)) r.fail(p + "/power", "'power' must be in (0, 64]");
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
    // The renderers hold values in single precision: a scale of 1e50 drew a "[0, 0] (flat)" range.
    if (!(std::abs(f.scale) <= 1e30)) r.fail(p + "/scale", "'scale' must be at most 1e30 in magnitude");
  }
  a.name = f.name;
  a.code = shared::kAttrField;
  a.attribute = Attribute::N;
  readRamp(r, j, p, a, f.samples.empty() ? nullptr : "scale");
  return f;
}

}  // namespace

void readAttributes(const SceneReader& r, const Json& j, Scene& s) {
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
      r.fail(p, "attribute '" + s.attributes.back().name + "' is listed twice (give one of them a 'label')");
  }
}

}  // namespace ab::scene_parse
