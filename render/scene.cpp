// The scene file's top level and the sections that place and show the attributes (surface, faces, layout,
// tiling, lens, background, overlays, camera, image, tessellation, highlights, continuity bands). The
// attribute entries themselves are read in scene_attributes.cpp; this half only refers to them by name.
#include "render/scene.h"

#include "base/file_checks.h"
#include "kernels/gpu_layout.h"

#include "render/json_locations.h"
#include "render/scene_reader.h"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <unordered_set>

namespace ab {

namespace {

using scene_parse::Json;
using scene_parse::lineAttributeFromName;
using scene_parse::lineAttributeNames;
using scene_parse::readAttributes;
using scene_parse::resolveAttributeName;
using scene_parse::SceneReader;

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
  // Beyond the 1e30 models may reach, target - eye overflows or rounds away (1e308 read as "'up' is parallel").
  for (const auto& [key, p] : {std::pair{"eye", c.eye}, {"target", c.target}})
    if (!c.autoFrame && !(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) <= 1e30))
      r.fail(std::string("/camera/") + key, std::string("'") + key + "' is beyond the 1e30 that models may reach");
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
    r.fail("/continuity", "'continuity' needs an 'attribute' (" + lineAttributeNames() + ")");
  const std::string name = r.string(c["attribute"], "/continuity/attribute");
  if (lineAttributeFromName(name) == LineAttribute::None)
    r.fail("/continuity/attribute", "'" + name + "' is not a continuity attribute (" + lineAttributeNames() + ")");
  const auto listed = std::find_if(s.attributes.begin(), s.attributes.end(),
                                   [&name](const AttributeSpec& a) { return a.name == name; });
  if (listed == s.attributes.end()) {
    if (s.attributes.size() >= static_cast<std::size_t>(shared::kMaxSlots))
      r.fail("/continuity/attribute",
             "no room for '" + name + "': 'attributes' already has " + std::to_string(shared::kMaxSlots) + " entries");
    AttributeSpec a;
    a.name = a.kind = name;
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

// The JSON document of `text`, or an InputError naming the line of what nlohmann::json refused.
Json parseJson(const std::string& text, const std::string& file) {
  if (const int deep = lineDeeperThanLimit(text))
    throw InputError(file, deep, "bad JSON: nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  try {
    return Json::parse(text, nullptr, true, true);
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
}

// The "surface" key: one file or a list of them.
void readSurfaces(const SceneReader& r, const Json& j, Scene& s) {
  if (!j.contains("surface")) r.fail("", "the scene needs a 'surface'");
  const Json& surf = j["surface"];
  if (surf.is_array()) {
    for (std::size_t i = 0; i < surf.size(); ++i)
      s.surfaces.push_back(r.string(surf[i], "/surface/" + std::to_string(i)));
    if (s.surfaces.empty()) r.fail("/surface", "'surface' needs at least one file");
  } else {
    s.surfaces.push_back(r.string(surf, "/surface"));
  }
}

// The "faces" section.
void readFaces(const SceneReader& r, const Json& j, Scene& s) {
  const Json& f = j["faces"];
  s.facesLine = r.line("/faces");
  if (f.is_string() && f.get<std::string>() == "all") {
  } else if (f.is_array()) {
    // An empty list would draw every face, a repeated index draws it twice (3 million repeats cost
    // gigabytes before any later check): both are refused here, before the model is read.
    if (f.empty()) r.fail("/faces", "'faces' is an empty list: list the faces to draw, or \"all\"");
    std::unordered_set<int> seen;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const std::string pointer = "/faces/" + std::to_string(i);
      s.faces.push_back(r.integer(f[i], pointer, 0, 1 << 30));
      if (!seen.insert(s.faces.back()).second)
        r.fail(pointer, "face " + std::to_string(s.faces.back()) + " is listed twice in 'faces'");
    }
  } else {
    r.fail("/faces", "'faces' must be \"all\" or a list of face indices");
  }
}

// The layout without a "layout" section: one row of every lens attribute.
void setDefaultLayout(Scene& s) {
  // Continuity attributes are drawn on lines, not in the default layout; with only those, no lenses.
  s.cells = {{}};
  for (std::size_t i = 0; i < s.attributes.size(); ++i)
    if (s.attributes[i].line == LineAttribute::None) s.cells[0].push_back(static_cast<int>(i));
  if (s.cells[0].empty()) s.cells[0].push_back(-1);
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& file) {
  const Json j = parseJson(text, file);
  SceneReader r(text, file);
  r.allowKeys(j, "",
              {"surface", "faces", "attributes", "layout", "tiling", "lens", "background", "lighting", "overlays",
               "evaluation", "precision", "camera", "image", "tessellation", "highlights", "continuity"});
  Scene s;
  s.file = file;
  readSurfaces(r, j, s);
  if (j.contains("faces")) readFaces(r, j, s);
  readAttributes(r, j, s);
  if (j.contains("layout")) {
    readLayout(r, j["layout"], s);
  } else {
    setDefaultLayout(s);
  }
  readRest(r, j, s);
  return s;
}

Scene loadScene(const std::string& path) {
  checkInputFile(path, "not a scene file");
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
