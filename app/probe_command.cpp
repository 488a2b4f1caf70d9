// `attrblocks probe`: exact geometric attributes at given (face, u, v) locations, one record per query.
#include "app/attribute_records.h"
#include "app/cli_values.h"
#include "app/commands.h"
#include "app/progress_line.h"
#include "app/scene_fields.h"
#include "app/scene_model.h"
#include "base/input_error.h"
#include "geometry/analysis/closest_point.h"
#include "geometry/brep/trim_region.h"
#include "geometry/model/attributes.h"
#include "io/model_loader.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace ab {
namespace {

struct ProbeOptions {
  std::string file;
  std::vector<std::string> uvs;
  std::string uvFile;
  std::vector<std::string> points;
  std::string pointFile;
  int face = 0;
  bool faceGiven = false;
  std::string format = "json";
  std::string scheme;
  bool quiet = false;
};

// One query: a location to evaluate, and for --point queries the distance from the query point.
// `inside`: the location lies in the face's trimmed region (always for projected points, which are
// found on the trimmed face; false for a --uv query in a trimmed hole).
struct Query {
  SurfaceLocation loc;
  std::optional<double> distance;
  bool inside = true;
};

// Values of the scene's non-geometric attributes at one query, in scene order.
using FieldValues = std::vector<std::pair<std::string, double>>;

void printJson(const Query& q, const GeometricAttributes& a, const FieldValues& fields) {
  nlohmann::ordered_json j;
  addAttributeRecord(j, q.loc, a);
  for (const auto& [name, value] : fields) j[name] = value;  // NaN is written as null
  if (q.distance) j["distance"] = *q.distance;
  j["inside"] = q.inside;
  std::cout << j.dump() << '\n';
}

void printCsv(const Query& q, const GeometricAttributes& a, bool withDistance, const FieldValues& fields) {
  std::cout << attributeCsvFields(q.loc, a);
  for (const auto& f : fields) std::cout << ',' << formatNumber(f.second);
  if (withDistance) std::cout << ',' << (q.distance ? formatNumber(*q.distance) : "");
  std::cout << ',' << (q.inside ? "true" : "false") << '\n';
}

// The model to probe and, for a scene file, its non-geometric attributes (sample warnings are the model's).
SurfaceModel loadProbeModel(const std::string& file, const LoadOptions& load, std::vector<SceneField>& fields) {
  if (!isSceneFile(file)) return loadModel(file, load);
  LoadedScene scene = loadSceneOrSurface(file, load);
  fields = std::move(scene.fields);
  for (SceneField& f : labelledEntryFields(scene.scene, scene.model)) fields.push_back(std::move(f));
  return std::move(scene.model);
}

// A query point beyond the 1e30 that models may reach: its distance to any surface squares past double
// range (1e160 gave "distance": null), so it is refused rather than answered with NaN.
void checkQueryPoint(const glm::dvec3& x, const std::string& file, int line, const std::string& what) {
  constexpr double kFloatSafe = 1e30;
  if (std::max({std::abs(x.x), std::abs(x.y), std::abs(x.z)}) > kFloatSafe)
    throw InputError(file, line,
                     what + " (" + formatNumber(x.x) + ", " + formatNumber(x.y) + ", " + formatNumber(x.z) +
                         ") is beyond the 1e30 that models may reach");
}

// Reads `x y z` lines (spaces or commas; # comments) of a --point-file.
std::vector<glm::dvec3> readPointFile(const std::string& path) {
  std::vector<glm::dvec3> out;
  for (const NumberRow& row : readNumberRows(path, 3, 3)) {
    out.emplace_back(row.values[0], row.values[1], row.values[2]);
    checkQueryPoint(out.back(), path, row.line, "point");
  }
  return out;
}

void runProbe(const ProbeOptions& o) {
  std::vector<SurfaceLocation> uvQueries;
  for (const std::string& uv : o.uvs) {
    std::vector<double> x = parseNumberList(uv, 2, "--uv");
    uvQueries.push_back({o.face, x[0], x[1]});
  }
  if (!o.uvFile.empty()) {
    std::vector<SurfaceLocation> more = readUvFile(o.uvFile, o.face);
    uvQueries.insert(uvQueries.end(), more.begin(), more.end());
  }
  std::vector<glm::dvec3> pointQueries;
  for (const std::string& p : o.points) {
    std::vector<double> x = parseNumberList(p, 3, "--point");
    pointQueries.emplace_back(x[0], x[1], x[2]);
    checkQueryPoint(pointQueries.back(), "", 0, "--point " + p + ":");
  }
  if (!o.pointFile.empty()) {
    std::vector<glm::dvec3> more = readPointFile(o.pointFile);
    pointQueries.insert(pointQueries.end(), more.begin(), more.end());
  }
  WarningsOnSuccess warnings;
  ProgressLine progress(o.quiet);  // after `warnings`: the line is gone before they print
  LoadOptions load;
  load.scheme = parseScheme(o.scheme);
  load.progress = progress.progress();
  std::vector<SceneField> fields;
  const SurfaceModel model = loadProbeModel(o.file, load, fields);
  progress.finish();
  warnings.add(model);
  if (uvQueries.empty() && pointQueries.empty())
    throw InputError(o.file, 0, "no queries: give --uv U,V, --uv-file F, --point X,Y,Z or --point-file F");

  // Check every query before printing anything, so that bad input leaves stdout empty.
  std::vector<Query> queries;
  for (const SurfaceLocation& q : uvQueries) {
    const ModelFace& face = checkedFace(model, q, o.file);
    queries.push_back({q, std::nullopt, insideTrimmedRegion(face, q.u, q.v)});
  }
  if (!pointQueries.empty()) {
    const bool oneFace = o.faceGiven;
    if (oneFace) checkFaceIndex(model, o.face, o.file);
    ClosestPointFinder finder(model, oneFace ? o.face : -1);
    for (const glm::dvec3& x : pointQueries) {
      std::optional<ClosestPoint> c = finder.find(x);
      if (!c) throw InputError(o.file, 0, "no face to project --point onto");
      queries.push_back({c->location, c->distance, true});
    }
  }

  const bool withDistance = !pointQueries.empty();
  if (o.format == "csv") {
    std::cout << attributeCsvHeader();
    for (const SceneField& f : fields) std::cout << ',' << f.name;
    std::cout << (withDistance ? ",distance" : "") << ",inside\n";
  }
  FieldValues values;
  for (const Query& q : queries) {
    const GeometricAttributes a = evaluateAttributes(model, q.loc);
    values.clear();
    for (const SceneField& f : fields) values.emplace_back(f.name, f.field->evaluate(q.loc, a.point));
    if (o.format == "csv")
      printCsv(q, a, withDistance, values);
    else
      printJson(q, a, values);
  }
}

}  // namespace

void addProbeCommand(CLI::App& app) {
  auto o = std::make_shared<ProbeOptions>();
  CLI::App* sub = app.add_subcommand(
      "probe", "Exact attributes (|Su|..|Svv|, |N|, K, H, k1, k2) at (u,v) locations or projected points");
  sub->footer(
      "One record per query with keys\n"
      "face,u,v,point,normal,su,sv,suv,suu,svv,n,K,H,k1,k2: su..svv are |Su|,|Sv|,|Suv|,|Suu|,|Svv|, n is\n"
      "|Su x Sv|, normal is the unit normal along Su x Sv, K Gaussian and H mean curvature with that normal,\n"
      "k1 >= k2 principal curvatures. Undefined values (e.g. at poles) are null in JSON, nan in CSV.\n"
      "(u,v) are the file's native parameters: knot values for NURBS, face-local (s,t) in [0,1]^2 for\n"
      "subdivision faces. \"inside\" (JSON key, last CSV column) is false for a --uv query in a trimmed\n"
      "hole of a CAD face (the attributes are then those of the underlying surface there). --point\n"
      "queries are projected onto the trimmed faces (never into a hole): Embree's point query on the\n"
      "tessellation seeds exact Newton refinements, and the nearest of all candidates wins (global closest\n"
      "point); \"distance\" is added.\n"
      "With a scene file, every non-geometric attribute of the scene (scattered `samples` interpolated by\n"
      "inverse-distance weighting, signed distance to a `reference` surface) adds one key: its name.");
  sub->add_option("file", o->file,
                  "Surface file (OBJ free-form or control mesh, OFF, PLY, STL, IGES, STEP) or scene JSON")
      ->required();
  sub->add_option("--uv", o->uvs, "Query parameters U,V (repeatable)");
  sub->add_option("--uv-file", o->uvFile, "File of queries, one per line: 'u v' or 'face u v' (spaces or commas)");
  sub->add_option("--point", o->points,
                  "Query point X,Y,Z (repeatable): projected onto the closest surface point first (over all\n"
                  "faces, or --face only); the record gains 'distance'");
  sub->add_option("--point-file", o->pointFile, "File of query points, one 'x y z' per line");
  sub->add_option("--face", o->face, "Face index for --uv, two-column --uv-file lines and --point")
      ->capture_default_str()
      ->each([o](const std::string&) { o->faceGiven = true; });
  addFormatOption(*sub, o->format);
  addSchemeOption(*sub, o->scheme);
  addQuietFlag(*sub, o->quiet);
  sub->callback([o] { runProbe(*o); });
}

}  // namespace ab
