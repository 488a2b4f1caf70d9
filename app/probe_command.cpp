// `attrblocks probe`: exact geometric attributes at given (face, u, v) locations, one record per query.
#include "app/cli_values.h"
#include "app/commands.h"
#include "geometry/attributes.h"
#include "io/input_error.h"
#include "io/model_loader.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

namespace ab {
namespace {

struct ProbeOptions {
  std::string file;
  std::vector<std::string> uvs;
  std::string uvFile;
  int face = 0;
  std::string format = "json";
  std::string scheme;
};

nlohmann::json vec3Json(const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

void printJson(const SurfaceLocation& loc, const GeometricAttributes& a) {
  // nlohmann::json writes NaN as null and doubles with round-trip precision.
  nlohmann::ordered_json j;
  j["face"] = loc.face;
  j["u"] = loc.u;
  j["v"] = loc.v;
  j["point"] = vec3Json(a.point);
  j["normal"] = vec3Json(a.normal);
  for (Attribute attr : kAllAttributes) j[std::string(attributeName(attr))] = a.value(attr);
  std::cout << j.dump() << '\n';
}

void printCsvHeader() {
  std::cout << "face,u,v,x,y,z,nx,ny,nz";
  for (Attribute attr : kAllAttributes) std::cout << ',' << attributeName(attr);
  std::cout << '\n';
}

void printCsv(const SurfaceLocation& loc, const GeometricAttributes& a) {
  std::cout << loc.face << ',' << formatNumber(loc.u) << ',' << formatNumber(loc.v);
  for (double x : {a.point.x, a.point.y, a.point.z, a.normal.x, a.normal.y, a.normal.z})
    std::cout << ',' << formatNumber(x);
  for (Attribute attr : kAllAttributes) std::cout << ',' << formatNumber(a.value(attr));
  std::cout << '\n';
}

void runProbe(const ProbeOptions& o) {
  std::vector<SurfaceLocation> queries;
  for (const std::string& uv : o.uvs) {
    std::vector<double> x = parseNumberList(uv, 2, "--uv");
    queries.push_back({o.face, x[0], x[1]});
  }
  if (!o.uvFile.empty()) {
    std::vector<SurfaceLocation> more = readUvFile(o.uvFile, o.face);
    queries.insert(queries.end(), more.begin(), more.end());
  }
  LoadOptions load;
  load.scheme = parseScheme(o.scheme);
  const SurfaceModel model = loadModel(o.file, load);
  if (queries.empty()) throw InputError(o.file, 0, "no queries: give --uv U,V or --uv-file F");

  // Check every query before printing anything, so that bad input leaves stdout empty.
  std::vector<const ModelFace*> faces;
  faces.reserve(queries.size());
  for (const SurfaceLocation& q : queries) faces.push_back(&checkedFace(model, q, o.file));

  if (o.format == "csv") printCsvHeader();
  for (size_t i = 0; i < queries.size(); ++i) {
    const SurfaceLocation& q = queries[i];
    const ParamDomain& d = faces[i]->domain;
    const SurfaceSample s = faces[i]->surface->evaluate(std::clamp(q.u, d.u0, d.u1), std::clamp(q.v, d.v0, d.v1));
    const GeometricAttributes a = computeAttributes(s);
    if (o.format == "csv")
      printCsv(q, a);
    else
      printJson(q, a);
  }
}

}  // namespace

void addProbeCommand(CLI::App& app) {
  auto o = std::make_shared<ProbeOptions>();
  CLI::App* sub = app.add_subcommand(
      "probe",
      "Exact attributes at surface locations. One record per query with keys\n"
      "face,u,v,point,normal,su,sv,suv,suu,svv,n,K,H,k1,k2: su..svv are |Su|,|Sv|,|Suv|,|Suu|,|Svv|, n is\n"
      "|Su x Sv|, normal is the unit normal along Su x Sv, K Gaussian and H mean curvature with that normal,\n"
      "k1 >= k2 principal curvatures. Undefined values (e.g. at poles) are null in JSON, nan in CSV.\n"
      "(u,v) are the file's native parameters: knot values for NURBS, face-local (s,t) in [0,1]^2 for\n"
      "subdivision faces.");
  sub->add_option("file", o->file, "Surface file: OBJ (free-form or control mesh), OFF, PLY, STL, IGES, STEP")
      ->required();
  sub->add_option("--uv", o->uvs, "Query parameters U,V (repeatable)");
  sub->add_option("--uv-file", o->uvFile, "File of queries, one per line: 'u v' or 'face u v' (spaces or commas)");
  sub->add_option("--face", o->face, "Face index for --uv and two-column --uv-file lines")->capture_default_str();
  sub->add_option("--format", o->format, "Output format: json (one JSON object per line) or csv")
      ->check(CLI::IsMember({"json", "csv"}))
      ->capture_default_str();
  addSchemeOption(*sub, o->scheme);
  sub->callback([o] { runProbe(*o); });
}

}  // namespace ab
