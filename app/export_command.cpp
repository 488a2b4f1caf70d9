// `attrblocks export FILE|SCENE -o OUT.ply|OUT.vtu|OUT.csv`: the tessellation with attribute values as
// vertex data (PLY, VTU), or regular uv grids per face with attributes (CSV, --grid NU,NV). A scene file
// (.json) stands for its surfaces (all faces) and its attributes, tolerance and triangle cap; options on
// the command line win. Every option is checked before any work, and the output is written atomically,
// so bad input exits with status 2 and leaves no file.
#include "app/cli_values.h"
#include "app/commands.h"
#include "app/progress_line.h"
#include "app/scene_model.h"
#include "base/input_error.h"
#include "geometry/analysis/chordal_error.h"
#include "geometry/model/attribute_catalogue.h"
#include "geometry/tessellation/tessellation.h"
#include "io/atomic_file.h"
#include "io/export_formats.h"
#include "io/model_loader.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <sys/statvfs.h>
#include <unistd.h>

namespace ab {
namespace {

struct ExportOptions {
  std::string file, output, attributes, grid, scheme;
  double tolerance = 0, maxEdge = 0;
  long long maxTriangles = 0;
  int threads = 0;
  bool quiet = false;
};

constexpr int kMaxGridPoints = 100000;

std::vector<std::string> fieldNamesOf(const Scene& scene) {
  std::vector<std::string> names;
  for (const AttributeSpec& a : scene.attributes)
    if (a.field >= 0 || isLabelledEntry(a)) names.push_back(a.name);
  return names;
}

void parseGrid(const std::string& text, int& nu, int& nv) {
  const std::vector<double> x = parseNumberList(text, 2, "--grid");
  for (double n : x)
    if (n != std::floor(n) || n < 2 || n > kMaxGridPoints)
      throw InputError("", 0,
                       "--grid '" + text + "': expected two integers NU,NV in 2.." + std::to_string(kMaxGridPoints));
  nu = static_cast<int>(x[0]);
  nv = static_cast<int>(x[1]);
}

// What the command line asks for, checked before the input is read (step 1 of runExport).
struct ExportRequest {
  ExportFormat format = ExportFormat::Ply;
  bool csv = false;
  bool given[3] = {};  // --tolerance, --max-edge, --max-triangles on the command line
  int nu = 0, nv = 0;  // --grid
  bool sceneInput = false;
  AttributeChoice attributes;
};

// The input and what the work needs of it (step 2 of runExport).
struct ExportInput {
  TessellationOptions topt;
  SurfaceModel model;
  SceneModel scene;  // fields of a scene input (they refer to `scene.model`'s faces by index only)
  std::vector<NamedField> fields;
};

// 1. Everything that can be checked without reading the input.
ExportRequest checkRequest(const ExportOptions& o, const CLI::App& sub) {
  ExportRequest r;
  r.format = exportFormatFromPath(o.output);
  r.csv = r.format == ExportFormat::Csv;
  r.given[0] = sub.count("--tolerance") > 0;
  r.given[1] = sub.count("--max-edge") > 0;
  r.given[2] = sub.count("--max-triangles") > 0;
  if (r.csv && o.grid.empty()) throw InputError(o.output, 0, "CSV export samples regular grids: give --grid NU,NV");
  if (!r.csv && !o.grid.empty()) throw InputError(o.output, 0, "--grid applies to .csv output only");
  if (r.csv && (r.given[0] || r.given[1] || r.given[2]))
    throw InputError(o.output, 0, "--tolerance, --max-edge and --max-triangles apply to .ply and .vtu output only");
  if (r.csv) parseGrid(o.grid, r.nu, r.nv);
  // As the scene's tolerance: a subnormal one would only make the triangle cap do all the work.
  if (r.given[0] && !(o.tolerance >= 1e-300 && std::isfinite(o.tolerance)))
    throw InputError("", 0, "--tolerance must be a positive number >= 1e-300");
  if (r.given[1] && !(o.maxEdge >= 0 && std::isfinite(o.maxEdge)))
    throw InputError("", 0, "--max-edge must be a non-negative number (0: no limit)");
  if (r.given[2] && o.maxTriangles < 2) throw InputError("", 0, "--max-triangles must be at least 2");
  if (o.threads < 0) throw InputError("", 0, "--threads must be >= 0 (0: all cores)");
  r.sceneInput = isSceneFile(o.file);
  if (sub.count("--attributes") > 0)  // given, even as "": an empty list is refused, not read as all
    r.attributes =
        parseAttributeList(o.attributes, r.sceneInput ? fieldNamesOf(loadScene(o.file)) : std::vector<std::string>{});
  checkOutputLocation(o.output);
  return r;
}

// 2. The input: a surface file, or a scene standing for its surfaces (its attributes unless --attributes
// names others, its tolerance and triangle cap).
ExportInput loadInput(const ExportOptions& o, ExportRequest& r, Progress* progress) {
  LoadOptions load;
  load.scheme = parseScheme(o.scheme);
  load.progress = progress;
  ExportInput in;
  if (r.sceneInput) {
    in.scene = loadSceneModel(o.file, load);
    in.model = in.scene.model;
    if (o.attributes.empty()) {
      r.attributes.geometric = in.scene.attributes;
      for (const SceneField& f : in.scene.fields) r.attributes.fields.push_back(f.name);
    }
    in.topt.chordalTolerance = in.scene.tolerance;
    if (in.scene.maxTriangles > 0) in.topt.maxTriangles = static_cast<std::size_t>(in.scene.maxTriangles);
  } else {
    in.model = loadModel(o.file, load);
  }
  return in;
}

// The attributes (all geometric ones when nothing chose any), the scene's fields among them and the
// command line's tessellation options over the scene's.
void finishOptions(const ExportOptions& o, ExportRequest& r, ExportInput& in) {
  if (r.attributes.empty()) r.attributes.geometric.assign(kAllAttributes.begin(), kAllAttributes.end());
  for (const std::string& name : r.attributes.fields)
    for (const SceneField& f : in.scene.fields)
      if (f.name == name) in.fields.push_back({f.name, f.field.get()});
  if (r.given[0]) in.topt.chordalTolerance = o.tolerance;
  if (r.given[1]) in.topt.maxEdgeLength = o.maxEdge;
  if (r.given[2]) in.topt.maxTriangles = static_cast<std::size_t>(o.maxTriangles);
  in.topt.threads = o.threads;
}

// Refuses grids whose CSV cannot fit the disk (--grid 100000,100000 is 1e10 rows per face, terabytes),
// before the first row: at least 12 bytes per number is a lower bound of formatNumber's text with its comma.
void checkGridSize(const ExportOptions& o, const ExportRequest& r, const ExportInput& in) {
  const double rows = static_cast<double>(in.model.faces.size()) * r.nu * r.nv;
  const double numbers = 7.0 + static_cast<double>(r.attributes.geometric.size() + in.fields.size());
  const double need = rows * numbers * 12.0;
  const std::filesystem::path dir = std::filesystem::path(o.output).has_parent_path()
                                        ? std::filesystem::path(o.output).parent_path()
                                        : std::filesystem::path(".");
  struct statvfs fs {};
  if (::statvfs(dir.c_str(), &fs) != 0) return;
  const double space = static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
  if (need > space) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "--grid %d,%d: %.3g rows would need at least %.3g GB of CSV, more than the %.3g GB",
                  r.nu, r.nv, rows, need / 1e9, space / 1e9);
    throw InputError(o.output, 0, std::string(buf) + " free in '" + dir.string() + "' (choose a coarser grid)");
  }
}

std::string threeDigits(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

// The words of the summary line, made only when it is printed (measuring the mesh costs evaluations).
using SummaryWords = std::function<std::string()>;

// The CSV grids.
SummaryWords writeGrids(const ExportOptions& o, const ExportRequest& r, const ExportInput& in) {
  checkGridSize(o, r, in);
  writeGridCsvFile(in.model, r.attributes.geometric, r.nu, r.nv, o.output, o.threads, in.fields, in.topt.progress);
  const std::string words = countOf(static_cast<long long>(in.model.faces.size()), "face") + " x " +
                            std::to_string(r.nu) + " x " + std::to_string(r.nv) + " grid points";
  return [words] { return words; };
}

// The tessellation as PLY or VTU; the summary gives the chordal error measured on the mesh written
// (geometry/analysis/chordal_error.h) beside the tolerance it aimed at.
SummaryWords writeMesh(const ExportOptions& o, const ExportRequest& r, const ExportInput& in) {
  const auto& given = r.given;
  std::shared_ptr<Tessellation> tessellation;
  try {
    tessellation = std::make_shared<Tessellation>(in.model, r.attributes.geometric, in.topt);
  } catch (const GeometryError& e) {
    throw InputError(o.file, 0, tessellationRefusal(e, given[2] ? "--max-triangles: " : "tessellation: "));
  }
  for (const NamedField& f : in.fields) tessellation->addField(f.name, *f.field, {}, o.threads);
  {
    const ProgressPhase writing(in.topt.progress, "writing " + o.output, 0);
    if (r.format == ExportFormat::Ply)
      writePlyFile(*tessellation, o.output);
    else
      writeVtuFile(*tessellation, o.output);
  }
  return [tessellation, &in, threads = o.threads] {
    const Tessellation& t = *tessellation;
    return std::to_string(t.vertexCount()) + " vertices, " + std::to_string(t.triangleCount()) +
           " triangles, chordal error " + threeDigits(measuredChordalError(in.model, t, threads)) + " (tolerance " +
           formatNumber(t.effectiveTolerance()) + (t.capped() ? ", coarsened to --max-triangles)" : ")");
  };
}

// 3. The work; a line on stderr when someone watches or it took a while.
void writeExport(const ExportOptions& o, const ExportRequest& r, const ExportInput& in, ProgressLine& progress) {
  const auto start = std::chrono::steady_clock::now();
  const SummaryWords summary = r.csv ? writeGrids(o, r, in) : writeMesh(o, r, in);
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (::isatty(STDERR_FILENO) || seconds > 1.0)
    std::cerr << "export: " << o.output << ": " << summary() << " (" << formatNumber(std::round(seconds * 100) / 100)
              << " s)\n";
}

void runExport(const ExportOptions& o, const CLI::App& sub) {
  ExportRequest request = checkRequest(o, sub);
  WarningsOnSuccess warnings;
  ProgressLine progress(o.quiet);  // after `warnings`: the line is gone before they print
  ExportInput input = loadInput(o, request, progress.progress());
  warnings.add(input.model);
  finishOptions(o, request, input);
  input.topt.progress = progress.progress();
  writeExport(o, request, input, progress);
}

}  // namespace

void addExportCommand(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* sub =
      app.add_subcommand("export", "Tessellation with attributes as vertex data (PLY, VTU for ParaView, CSV grids)");
  sub->footer(
      "Tessellation with attributes as vertex data, for ParaView, mesh tools and scripts.\n"
      ".ply: binary little-endian PLY, vertex x y z nx ny nz (float), face (int), u v (double), one float per\n"
      "attribute. .vtu: VTK XML UnstructuredGrid with point arrays Normals, face, u, v and one per attribute.\n"
      ".csv: with --grid NU,NV, a regular uv grid per face (domain ends included, NU x NV rows per face),\n"
      "columns face,u,v,x,y,z, one per attribute and inside (1; 0 where a trimmed face's loops cut the point\n"
      "away: it is still evaluated on the untrimmed surface). Knot lines of NURBS faces are mesh lines;\n"
      "density follows --tolerance, and --max-triangles is a hard cap (an error when even one cell per knot\n"
      "span exceeds it). Normals are exact (nan where undefined, e.g. at poles). A scene file (.json) stands\n"
      "for its surfaces, attributes, tolerance and triangle cap; its non-geometric attributes (samples by IDW,\n"
      "distance to a reference) are columns/arrays named by the scene, evaluated at every vertex or grid point.");
  sub->add_option("file", o->file, "Surface file (as for probe) or scene file (.json)")->required();
  sub->add_option("-o,--output", o->output, "Output file: .ply, .vtu or .csv")->required();
  sub->add_option("--attributes", o->attributes,
                  "Comma-separated attribute keys (" + catalogueNames(AttributeFamily::Surface) +
                      ", or a scene's field names and labels); default: su .. k2 (or the scene's)");
  sub->add_option("--tolerance", o->tolerance,
                  "Chordal tolerance in model units (default: 1e-3 of the bounding-box diagonal)");
  sub->add_option("--max-edge", o->maxEdge, "Longest edge in model units (default 0: no limit)");
  sub->add_option("--max-triangles", o->maxTriangles,
                  "Cap on the triangle count: faces are coarsened to stay at or below it; an error when one cell\n"
                  "per knot span needs more (default " +
                      std::to_string(TessellationOptions{}.maxTriangles) + ")");
  sub->add_option("--grid", o->grid, "NU,NV: grid points per face along u and v (.csv output)");
  sub->add_option("--threads", o->threads, "Worker threads (default 0: all cores)");
  addSchemeOption(*sub, o->scheme);
  addQuietFlag(*sub, o->quiet);
  sub->callback([o, sub] { runExport(*o, *sub); });
}

}  // namespace ab
