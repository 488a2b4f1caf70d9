#include "app/model_info.h"

#include "base/format.h"
#include "base/parallel_for.h"
#include "geometry/nurbs/nurbs_surface.h"

#include <algorithm>
#include <cstdint>
#include <glm/vector_relational.hpp>
#include <limits>
#include <sstream>

namespace ab {
namespace {

using Json = nlohmann::ordered_json;

std::string listNumbers(const Json& xs) {
  std::string s;
  for (std::size_t i = 0; i < xs.size(); ++i) s += (i ? " " : "") + formatNumber(xs[i].get<double>());
  return s;
}

// Bounding box of the surface points on a 17 x 17 grid per face (every face's control hull corners would
// over-estimate; the sampled box is what a user sees, so that is what we report). The same box with fewer
// evaluations: first the grid's corners of every face, then the whole grid of only those faces whose control
// hull (Surface::controlHullBox) reaches beyond the box so far, or that have none. A skipped face's grid
// points lie inside its hull, hence inside the box, and min/max do not depend on the order of the points:
// the result is the full grid's, bit for bit (a million-face mesh: a few thousand faces' grids instead of all).
Json sampledBounds(const SurfaceModel& model) {
  constexpr int kN = 16;
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi = -lo;
  auto add = [&](const glm::dvec3& p) {  // glm::min/max keep lo/hi where p is NaN
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  const std::size_t count = model.faces.size();
  std::vector<glm::dvec3> hullLo(count), hullHi(count);
  std::vector<std::uint8_t> hasHull(count, 0);
  parallelFor(count, 0, [&](std::size_t f) {
    hasHull[f] = model.faces[f].surface->controlHullBox(hullLo[f], hullHi[f]) ? 1 : 0;
  });
  for (const ModelFace& f : model.faces) {
    const ParamDomain& d = f.domain;
    for (int j = 0; j <= kN; j += kN)
      for (int i = 0; i <= kN; i += kN)
        add(f.surface->position(d.u0 + (d.u1 - d.u0) * i / kN, d.v0 + (d.v1 - d.v0) * j / kN));
  }
  for (std::size_t k = 0; k < count; ++k) {
    if (hasHull[k] && glm::all(glm::greaterThanEqual(hullLo[k], lo)) && glm::all(glm::lessThanEqual(hullHi[k], hi)))
      continue;
    const ModelFace& f = model.faces[k];
    const ParamDomain& d = f.domain;
    for (int j = 0; j <= kN; ++j)
      for (int i = 0; i <= kN; ++i)
        add(f.surface->position(d.u0 + (d.u1 - d.u0) * i / kN, d.v0 + (d.v1 - d.v0) * j / kN));
  }
  return Json::array({Json::array({lo.x, lo.y, lo.z}), Json::array({hi.x, hi.y, hi.z})});
}

Json faceInfo(const ModelFace& f, std::size_t index, bool knots) {
  Json j;
  j["face"] = index;
  j["name"] = f.name;
  j["kind"] = f.surface->kind();
  const std::optional<NurbsData> nurbs = f.surface->nurbsData();
  const NurbsSurface* n = nurbs ? nurbs->surface : nullptr;
  if (n) {
    j["degree"] = {n->degreeU(), n->degreeV()};
    j["control_points"] = {n->countU(), n->countV()};
  }
  j["domain"] = {f.domain.u0, f.domain.u1, f.domain.v0, f.domain.v1};
  j["trim_loops"] = f.trims.size();
  if (n && knots) {
    j["knots_u"] = n->knotsU();
    j["knots_v"] = n->knotsV();
  }
  return j;
}

std::string faceLine(const Json& f) {
  std::ostringstream s;
  const std::string name = f["name"].get<std::string>();
  s << "face " << f["face"].get<std::size_t>() << (name.empty() ? "" : " (" + name + ")") << ": "
    << f["kind"].get<std::string>();
  if (f.contains("degree"))
    s << ", degree " << f["degree"][0].get<int>() << " x " << f["degree"][1].get<int>() << ", control points "
      << f["control_points"][0].get<int>() << " x " << f["control_points"][1].get<int>();
  const Json& d = f["domain"];
  s << ", domain u [" << formatNumber(d[0].get<double>()) << ", " << formatNumber(d[1].get<double>()) << "] v ["
    << formatNumber(d[2].get<double>()) << ", " << formatNumber(d[3].get<double>()) << "]";
  const long long loops = f["trim_loops"].get<long long>();
  s << (loops == 0 ? ", untrimmed" : ", trimmed (" + countOf(loops, "loop") + ")") << "\n";
  if (f.contains("knots_u"))
    s << "  knots u: " << listNumbers(f["knots_u"]) << "\n  knots v: " << listNumbers(f["knots_v"]) << "\n";
  return s.str();
}

}  // namespace

Json modelInfo(const std::string& file, const SurfaceModel& model, bool knots) {
  Json j;
  j["file"] = file;
  j["faces"] = model.faces.size();
  j["unit"] = model.lengthUnit.empty() ? "unspecified" : model.lengthUnit;
  j["properties"] = Json::object();
  for (const auto& [key, value] : model.properties) j["properties"][key] = value;
  j["bounding_box"] = sampledBounds(model);
  // Control meshes have thousands of identical faces: list them only when they are few.
  const bool mesh = std::none_of(model.faces.begin(), model.faces.end(),
                                 [](const ModelFace& f) { return f.surface->nurbsData().has_value(); });
  if (mesh && model.faces.size() > 16) {
    j["face_list"] = nullptr;
    j["face_list_note"] = "per-face listing omitted for " + std::to_string(model.faces.size()) +
                          " subdivision faces; face-local (s,t) in [0,1]^2, with s + t <= 1 on Loop triangles";
    return j;
  }
  j["face_list"] = Json::array();
  for (std::size_t i = 0; i < model.faces.size(); ++i) j["face_list"].push_back(faceInfo(model.faces[i], i, knots));
  return j;
}

std::string modelInfoText(const Json& info) {
  std::ostringstream s;
  s << "file: " << info["file"].get<std::string>() << "\n";
  s << "faces: " << info["faces"].get<std::size_t>() << "\n";
  s << "unit: " << info["unit"].get<std::string>() << "\n";
  for (const auto& [key, value] : info["properties"].items()) s << key << ": " << value.get<std::string>() << "\n";
  const Json& b = info["bounding_box"];
  auto corner = [](const Json& c) {
    return "[" + formatNumber(c[0].get<double>()) + ", " + formatNumber(c[1].get<double>()) + ", " +
           formatNumber(c[2].get<double>()) + "]";
  };
  s << "bounding box: " << corner(b[0]) << " .. " << corner(b[1]) << "\n";
  if (info["face_list"].is_null()) return s.str() + "(" + info["face_list_note"].get<std::string>() + ")\n";
  for (const Json& f : info["face_list"]) s << faceLine(f);
  return s.str();
}

}  // namespace ab
