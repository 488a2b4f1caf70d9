#include "io/model_loader.h"

#include "base/file_checks.h"
#include "base/format.h"
#include "base/input_error.h"
#include "base/progress.h"
#include "geometry/model/attributes.h"
#include "io/cad_reader.h"
#include "io/mesh_reader.h"
#include "io/obj_freeform.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace ab {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Nothing to draw, probe or export: every face of the mesh lacks a limit surface (holes; boundary faces under
// boundary interpolation none) or a tangent plane (zero area, collinear corners). One line instead of NaN bounding
// boxes, empty exports and all-null probes. A few points inside each face decide; the first good face ends it.
void refuseNothingToDraw(const std::string& path, const SurfaceModel& model) {
  constexpr double kAt[] = {0.2, 0.45};  // inside Loop triangles (s + t <= 1) too
  bool anyPoint = false;
  for (const ModelFace& f : model.faces)
    for (double a : kAt)
      for (double b : kAt) {
        const double u = f.domain.u0 + a * (f.domain.u1 - f.domain.u0),
                     v = f.domain.v0 + b * (f.domain.v1 - f.domain.v0);
        if (!f.surface->coversParameter(u, v)) continue;
        const GeometricAttributes g = computeAttributes(f.surface->evaluate(u, v));
        if (std::isfinite(g.point.x + g.point.y + g.point.z)) anyPoint = true;
        if (std::isfinite(g.normal.x + g.normal.y + g.normal.z)) return;
      }
  throw InputError(path, 0,
                   anyPoint ? "nothing to draw: every face is degenerate (no tangent plane: zero area or collinear "
                              "corners)"
                            : "nothing to draw: no face has a limit surface (holes, or boundary faces under boundary "
                              "interpolation none)");
}

// A polygon mesh as the limit surface of its subdivision; topology errors OpenSubdiv finds are input errors.
SurfaceModel loadControlMeshModel(const std::string& path, const LoadOptions& options) {
  ObjTagReport tags;
  const ControlMesh mesh = readControlMesh(path, &tags);
  for (const std::string& w : tags.warnings) std::cerr << "warning: " << w << "\n";
  const SubdivScheme scheme = options.scheme.value_or(defaultScheme(mesh));
  const ProgressPhase refining(options.progress, "refining " + path, 0);
  SurfaceModel model = inputErrorsAt(path, 0, [&] { return buildSubdivModel(mesh, scheme); });
  model.source = path;
  refuseNothingToDraw(path, model);
  model.properties.emplace_back("scheme", schemeName(scheme));
  model.properties.emplace_back("control vertices", std::to_string(mesh.points.size()));
  model.properties.emplace_back("control faces", std::to_string(mesh.faceSizes.size()));
  model.properties.emplace_back("creases", countOf(tags.creases, "edge"));
  model.properties.emplace_back("corners", countOf(tags.corners, "vertex", "vertices"));
  if (tags.holes > 0) model.properties.emplace_back("holes", std::to_string(tags.holes));
  model.properties.emplace_back("boundary", boundaryInterpolationName(mesh.boundary));
  return model;
}

}  // namespace

SurfaceModel loadModel(const std::string& path, const LoadOptions& options) {
  const ProgressPhase reading(options.progress, "reading " + path, 0);
  std::error_code ec;
  checkInputFile(path, "not a surface file");
  if (std::filesystem::file_size(path, ec) == 0 && !ec) throw InputError(path, 0, "empty file");
  const std::string ext = lowerExtension(path);
  if (ext == ".obj") {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open for reading");
    if (objHasFreeformSurfaces(in)) {
      in.clear();
      in.seekg(0);
      SurfaceModel model = readObjFreeform(in, path);
      model.source = path;
      return model;
    }
  }
  if (isPolygonMeshExtension(ext)) return loadControlMeshModel(path, options);
  if (isCadExtension(ext)) return readCadFile(path);
  throw InputError(path, 0,
                   "unsupported file type '" + ext + "' (expected .obj, .off, .ply, .stl, .igs, .iges, .stp, .step)");
}

}  // namespace ab
