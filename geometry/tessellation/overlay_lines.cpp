#include "geometry/tessellation/overlay_lines.h"

#include "geometry/brep/trim_region.h"

#include <cmath>

namespace ab {
namespace {

// More lines than this per face and direction are a spacing typo, not an overlay anyone can see.
constexpr double kMaxLinesPerFace = 1e5;

// Samples the line u = t (constantU) or v = t of a face at the given values of the other parameter and
// appends the pieces that lie in the used region (split where they leave it or evaluate to NaN).
void appendLine(const ModelFace& face, int faceIndex, bool constantU, double t, const std::vector<double>& along,
                std::vector<Polyline>& out) {
  Polyline current;
  current.constantU = constantU;
  auto flush = [&] {
    if (current.points.size() >= 2) out.push_back(current);
    current.points.clear();
  };
  for (double s : along) {
    const double u = constantU ? t : s, v = constantU ? s : t;
    const glm::dvec3 p = face.surface->evaluate(u, v).p;
    if (!insideTrimmedRegion(face, u, v) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      flush();
      continue;
    }
    current.points.push_back({{faceIndex, u, v}, p});
  }
  flush();
}

}  // namespace

std::vector<Polyline> spanBoundaryLines(const SurfaceModel& model, const Tessellation& tessellation) {
  std::vector<Polyline> out;
  for (int f = 0; f < static_cast<int>(model.faces.size()); ++f) {
    const ModelFace& face = model.faces[static_cast<size_t>(f)];
    const FaceGrid& g = tessellation.faceGrid(f);
    for (size_t a = 1; a + 1 < g.u.size(); ++a)
      if (g.uIsBreak[a]) appendLine(face, f, true, g.u[a], g.v, out);
    for (size_t b = 1; b + 1 < g.v.size(); ++b)
      if (g.vIsBreak[b]) appendLine(face, f, false, g.v[b], g.u, out);
  }
  return out;
}

std::vector<Polyline> isoParameterLines(const SurfaceModel& model, const Tessellation& tessellation, double spacingU,
                                        double spacingV) {
  std::vector<Polyline> out;
  auto lines = [&](const ModelFace& face, int f, bool constantU, double spacing, double t0, double t1,
                   const std::vector<double>& along) {
    if (!(spacing > 0) || !std::isfinite(spacing) || (t1 - t0) / spacing > kMaxLinesPerFace) return;
    // k * spacing rather than an accumulated sum, so line values are reproducible.
    for (double k = std::floor(t0 / spacing); k * spacing < t1; k += 1) {
      const double t = k * spacing;
      if (t > t0 && t < t1) appendLine(face, f, constantU, t, along, out);
    }
  };
  for (int f = 0; f < static_cast<int>(model.faces.size()); ++f) {
    const ModelFace& face = model.faces[static_cast<size_t>(f)];
    const FaceGrid& g = tessellation.faceGrid(f);
    lines(face, f, true, spacingU, face.domain.u0, face.domain.u1, g.v);
    lines(face, f, false, spacingV, face.domain.v0, face.domain.v1, g.u);
  }
  return out;
}

}  // namespace ab
