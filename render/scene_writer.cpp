#include "render/scene_writer.h"

#include "geometry/model/attribute_catalogue.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace ab {

namespace {

using Json = nlohmann::ordered_json;

Json triple(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }
Json pair(const glm::dvec2& v) { return Json::array({v.x, v.y}); }
Json color(const glm::vec3& c) { return Json::array({c.r, c.g, c.b}); }

Json rangeJson(const RangeSpec& r) {
  switch (r.kind) {
    case RangeKind::Explicit:
      return Json::array({r.a, r.b});
    case RangeKind::Percentile:
      return Json{{"percentile", Json::array({r.a, r.b})}};
    case RangeKind::Minmax:
      return "minmax";
    case RangeKind::Auto:
      break;
  }
  return "auto";
}

// The ramp keys of an entry (after its own keys in `j`); `withScale`: also the linear/log scale.
void addRampJson(const AttributeSpec& a, Json& j, bool withScale) {
  if (a.ramp == "colors") {
    j["colors"] = Json::array();
    for (const glm::vec3& c : a.colors) j["colors"].push_back(color(c));
  } else if (a.ramp == "stops") {
    j["stops"] = Json::array();
    for (const ColorStop& s : a.stops) j["stops"].push_back(Json::array({s.value, color(s.color)}));
  } else {
    j["ramp"] = a.ramp;
  }
  if (a.diverging) {
    j["center"] = a.center;
    j["symmetric"] = a.symmetric;
  }
  j["range"] = rangeJson(a.range);
  if (withScale) j["scale"] = a.logScale ? "log" : "linear";
  j["steps"] = a.steps;
}

// The catalogue attribute of an entry: its name, its label where that differs, its parameters.
void addEntryJson(const AttributeSpec& a, Json& j) {
  const std::string kind = a.kind.empty() ? a.name : a.kind;
  j["name"] = kind;
  if (a.name != kind) j["label"] = a.name;
  if (const AttributeRow* row = catalogueRow(a.code))
    for (const AttributeParameter& p : row->params()) {
      if (p.offset != kLimitParameter)
        j[std::string(p.key)] = triple(glm::dvec3(a.params[p.offset], a.params[p.offset + 1], a.params[p.offset + 2]));
      else if (a.limited)
        j[std::string(p.key)] = a.below;
    }
}

// A non-geometric attribute entry, with its file as seen from the written scene's folder.
Json fieldJson(const FieldSpec& f, const std::string& file) {
  Json j;
  j["name"] = f.name;
  if (!f.samples.empty()) {
    j["samples"] = file;
    j["column"] = f.column;
    j["power"] = f.power;
    if (f.neighbours > 0) j["neighbours"] = f.neighbours;
    j["space"] = f.parameterSpace ? "parameter" : "space";
  } else {
    j["reference"] = file;
    j["scale"] = f.scale;
  }
  return j;
}

// A surface path as seen from `folder`: relative where possible.
std::string relativeTo(const std::string& path, const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  const fs::path absolute = fs::absolute(path).lexically_normal();
  const fs::path relative = absolute.lexically_relative(fs::absolute(folder).lexically_normal());
  return relative.empty() ? absolute.string() : relative.string();
}

}  // namespace

std::string sceneToJson(const Scene& s, const std::string& targetFile) {
  Json j;
  // A bare file name ("view.scene.json") lives in the working directory; fs::absolute("") would throw.
  std::filesystem::path folder = std::filesystem::path(targetFile).parent_path();
  if (folder.empty()) folder = ".";
  Json surfaces = Json::array();
  for (std::size_t i = 0; i < s.surfaces.size(); ++i) surfaces.push_back(relativeTo(surfacePath(s, i), folder));
  j["surface"] = surfaces.size() == 1 ? surfaces[0] : surfaces;
  j["faces"] = s.faces.empty() ? Json("all") : Json(s.faces);
  j["attributes"] = Json::array();
  for (const AttributeSpec& a : s.attributes) {
    Json entry;
    if (a.field >= 0) {
      const FieldSpec& f = s.fields.at(static_cast<std::size_t>(a.field));
      entry = fieldJson(f, relativeTo(scenePath(s, f.samples.empty() ? f.reference : f.samples), folder));
      addRampJson(a, entry, !f.samples.empty());  // a reference's "scale" is its spring constant
    } else {
      addEntryJson(a, entry);
      addRampJson(a, entry, true);
    }
    j["attributes"].push_back(entry);
  }
  Json rows = Json::array();
  for (const std::vector<int>& row : s.cells) {
    Json r = Json::array();
    for (int slot : row)
      r.push_back(slot < 0 ? Json(nullptr) : Json(s.attributes.at(static_cast<std::size_t>(slot)).name));
    rows.push_back(r);
  }
  j["layout"] = {{"cells", rows}};
  const bool pixel = s.space == TilingSpace::Pixel;
  j["tiling"] = {{"space", pixel ? "pixel" : "parameter"}, {pixel ? "size" : "blocks", pair(s.blocks)}};
  j["lens"] = {{"size", s.lensSize}, {"phase", pair(s.phase)}, {"crawl", pair(s.crawl)}};
  j["background"] = s.background == BackgroundMode::Shaded ? "shaded"
                    : s.background == BackgroundMode::None
                        ? "none"
                        : s.attributes.at(static_cast<std::size_t>(s.backgroundAttribute)).name;
  j["lighting"] = s.lighting;
  j["overlays"] = {{"edges", s.edges},
                   {"spans", s.spans},
                   {"dashes", s.spanDashes},
                   {"isolines", s.isolines},
                   {"width", s.lineWidth}};
  j["evaluation"] = s.evaluation == Evaluation::Exact ? "exact" : "interpolated";
  j["precision"] = s.precision == Precision::Float ? "float" : s.precision == Precision::Double ? "double" : "auto";
  const CameraSpec& c = s.camera;
  if (c.autoFrame)
    j["camera"] = {
        {"auto", true}, {"azimuth", c.azimuth}, {"elevation", c.elevation}, {"fov", c.fov}, {"zoom", c.zoom}};
  else
    j["camera"] = {
        {"auto", false}, {"eye", triple(c.eye)}, {"target", triple(c.target)}, {"up", triple(c.up)}, {"fov", c.fov}};
  const HighlightSpec& h = s.highlights;
  j["highlights"] = {{"zebra", {{"axis", triple(h.zebraAxis)}, {"stripes", h.zebraStripes}}},
                     {"isophotes", {{"light", triple(h.light)}, {"bands", h.isophoteBands}}}};
  if (const ContinuityBandSpec& b = s.continuity; b.attribute >= 0)
    j["continuity"] = {{"attribute", s.attributes.at(static_cast<std::size_t>(b.attribute)).name},
                       {"width", b.width},
                       {"lines", b.knotLines && b.sharedEdges ? "all"
                                 : b.knotLines                ? "knots"
                                                              : "edges"},
                       {"samples", b.samples}};
  j["image"] = {{"width", s.width}, {"height", s.height}, {"legend", s.legend}};
  j["tessellation"] = {{"tolerance", s.tolerance}, {"max_triangles", s.maxTriangles}, {"max_edge", s.maxEdge}};
  return j.dump(2) + "\n";
}

}  // namespace ab
