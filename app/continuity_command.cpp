// `attrblocks continuity`: derivative jumps and G1/G2 defects across every knot line and every edge that
// two faces share (geometry/analysis/continuity.h), one record per line, then a summary of the worst defects.
#include "app/cli_values.h"
#include "app/commands.h"
#include "app/progress_line.h"
#include "geometry/analysis/continuity.h"
#include "io/model_loader.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

namespace ab {
namespace {

struct ContinuityCliOptions {
  std::string file;
  int face = -1;
  std::string format = "json";
  std::string scheme;
  bool quiet = false;
};

using Json = nlohmann::ordered_json;

Json uvJson(const SurfaceLocation& l) { return Json::array({l.u, l.v}); }

std::string className(const ContinuityRecord& r) { return "C" + std::to_string(r.continuityClass()); }

const char* directionName(const ContinuityRecord& r) { return r.line.direction == 0 ? "u" : "v"; }

// NaN (undefined, e.g. c3jump on a subdivision face) becomes null, as in probe.
Json recordJson(const ContinuityRecord& r) {
  Json j;
  j["face"] = r.face;
  if (r.sharedEdge) {
    j["edge"] = Json::array({r.face, r.otherFace});
    if (r.brepEdge >= 0) j["brep_edge"] = r.brepEdge;
    j["multiplicity"] = nullptr;
    j["class"] = nullptr;
  } else {
    j["direction"] = directionName(r);
    j["knot"] = r.line.value;
    j["multiplicity"] = r.line.multiplicity;
    j["class"] = className(r);
  }
  for (int m = 0; m < kContinuityMeasureCount; ++m) j[continuityMeasureName(m)] = r.measures[m].value;
  const MeasureMaximum& lead = r.measures[r.leadingMeasure()];
  j["where"] = uvJson(lead.where);
  if (r.sharedEdge) {
    j["where_other"] = uvJson(lead.whereOther);
    j["orientation"] = r.sameOrientation ? "same" : "opposite";
  }
  Json at;
  for (int m = 0; m < kContinuityMeasureCount; ++m) at[continuityMeasureName(m)] = uvJson(r.measures[m].where);
  j["at"] = at;
  if (r.degenerate) j["degenerate"] = true;
  return j;
}

// The worst value of each measure: the largest finite one over the records that are not degenerate, with
// where it is; "undefined" counts the records where a measure is not finite, "degenerate" the records left
// out.
Json summaryJson(const std::vector<ContinuityRecord>& records) {
  Json j;
  j["summary"] = true;
  int lines = 0, edges = 0, seams = 0, degenerate = 0;
  for (const ContinuityRecord& r : records)
    (!r.sharedEdge ? lines : r.face == r.otherFace ? seams : edges) += 1, degenerate += r.degenerate;
  j["knot_lines"] = lines;
  // As `info` counts a CAD file's edges (io/cad_topology.h): between two faces, and seams of one face.
  j["shared_edges"] = edges;
  j["seams"] = seams;
  j["degenerate"] = degenerate;
  Json undefined;
  for (int m = 0; m < kContinuityMeasureCount; ++m) {
    undefined[continuityMeasureName(m)] = std::count_if(
        records.begin(), records.end(), [m](const ContinuityRecord& r) { return !std::isfinite(r.measures[m].value); });
    const ContinuityRecord* worst = nullptr;
    for (const ContinuityRecord& r : records)
      if (!r.degenerate && std::isfinite(r.measures[m].value) &&
          (!worst || r.measures[m].value > worst->measures[m].value))
        worst = &r;
    if (!worst) {
      j[continuityMeasureName(m)] = nullptr;
      continue;
    }
    Json w;
    w["value"] = worst->measures[m].value;
    w["face"] = worst->face;
    if (worst->sharedEdge) {
      w["edge"] = Json::array({worst->face, worst->otherFace});
    } else {
      w["direction"] = directionName(*worst);
      w["knot"] = worst->line.value;
    }
    w["where"] = uvJson(worst->measures[m].where);
    j[continuityMeasureName(m)] = w;
  }
  j["undefined"] = undefined;
  return j;
}

void printCsv(const std::vector<ContinuityRecord>& records) {
  std::cout << "face,other_face,direction,knot,multiplicity,class,c1jump,c2jump,c3jump,g1angle,g2jump,where_u,"
               "where_v\n";
  for (const ContinuityRecord& r : records) {
    std::cout << r.face << ',' << r.otherFace << ',';
    if (r.sharedEdge)
      std::cout << "edge,,,,";
    else
      std::cout << directionName(r) << ',' << formatNumber(r.line.value) << ',' << r.line.multiplicity << ','
                << className(r) << ',';
    for (int m = 0; m < kContinuityMeasureCount; ++m) std::cout << formatNumber(r.measures[m].value) << ',';
    const SurfaceLocation& w = r.measures[r.leadingMeasure()].where;
    std::cout << formatNumber(w.u) << ',' << formatNumber(w.v) << '\n';
  }
}

void runContinuity(const ContinuityCliOptions& o) {
  ProgressLine progress(o.quiet);
  LoadOptions load;
  load.scheme = parseScheme(o.scheme);
  load.progress = progress.progress();
  const SurfaceModel model = loadModel(o.file, load);
  if (o.face >= 0) checkFaceIndex(model, o.face, o.file);
  ContinuityOptions options;
  options.face = o.face;
  options.progress = progress.progress();
  const std::vector<ContinuityRecord> records = analyzeContinuity(model, options);
  progress.finish();
  if (o.format == "csv") {
    printCsv(records);
    return;
  }
  for (const ContinuityRecord& r : records) std::cout << recordJson(r).dump() << '\n';
  std::cout << summaryJson(records).dump() << '\n';
}

}  // namespace

void addContinuityCommand(CLI::App& app) {
  auto o = std::make_shared<ContinuityCliOptions>();
  CLI::App* sub = app.add_subcommand("continuity",
                                     "Derivative jumps and G1/G2 defects across knot lines and edges shared by faces");
  sub->footer(
      "One JSON line per interior knot line (keys face, direction, knot, multiplicity, class = C^(degree -\n"
      "multiplicity)) and per edge two faces share (face, edge [A, B], where_other, orientation), each with\n"
      "  c1jump, c2jump, c3jump  |D^k_A - D^k_B| / max(|D^k_A|, |D^k_B|), D^k the k-th parametric derivative\n"
      "                          across the line; exactly 0 where the multiplicity guarantees C^k\n"
      "  g1angle                 angle between the two sides' normals, degrees\n"
      "  g2jump                  jump of the normal curvature across the line (1 / length)\n"
      "Each is the maximum along the line (coarse scan, then Brent's method); 'at' holds each maximum's (u,v)\n"
      "and 'where' that of the leading defect (the lowest-order jump that is not zero). A last line\n"
      "{\"summary\":true,...} names the worst of each. Shared edges of CAD files are the file's B-rep edges\n"
      "(brep_edge: the edge's index; a seam edge joins a face to itself; orientation from the faces' loops);\n"
      "other shared edges are found by 3D position (untrimmed face boundaries whose ends and interior points\n"
      "coincide). Their parametric jumps are null where the two faces' parameterizations differ along the\n"
      "edge (CAD edges: unless the edge is an iso line of both faces), and c3jump is null on subdivision faces.");
  sub->add_option("file", o->file, "Surface file: OBJ (free-form or control mesh), OFF, PLY, STL, IGES, STEP")
      ->required();
  sub->add_option("--face", o->face, "Only this face's knot lines and the edges it shares (0-based)")
      ->check(CLI::NonNegativeNumber);
  addFormatOption(*sub, o->format);
  addSchemeOption(*sub, o->scheme);
  addQuietFlag(*sub, o->quiet);
  sub->callback([o] { runContinuity(*o); });
}

}  // namespace ab
