#include "geometry/analysis/closest_point.h"

#include "geometry/analysis/triangle_index.h"
#include "geometry/tessellation/tessellation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ab {

struct ClosestPointFinder::Index {
  std::vector<SurfaceLocation> locations;  // per tessellation vertex, model face indices
  std::unique_ptr<TriangleIndex> triangles;
  double size = 1.0, tolerance = 0.0;
  double slack = 2.0;  // candidates within d + slack * tolerance
  int maxRefinements = 16;
};

ClosestPointFinder::ClosestPointFinder(const SurfaceModel& model, int onlyFace, const ClosestPointOptions& options)
    : model_(model), index_(std::make_unique<Index>()) {
  SurfaceModel one;
  if (onlyFace >= 0) one.faces.push_back(model.faces.at(static_cast<std::size_t>(onlyFace)));
  TessellationOptions to;
  to.chordalTolerance = options.tolerance;
  to.maxTriangles = options.maxTriangles;
  to.threads = options.threads;
  const Tessellation tess(onlyFace >= 0 ? one : model, {}, to);
  Index& m = *index_;
  m.maxRefinements = std::max(options.maxRefinements, 1);
  m.tolerance = tess.effectiveTolerance();
  // Mesh and surface lie within tau of each other (measured 0.4-0.55 tau), so every triangle near a global
  // minimum is within d + 2 tau; snapped triangles of trimmed faces reach 1.9 tau (docs/architecture.md).
  const SurfaceModel& used = onlyFace >= 0 ? one : model;
  m.slack = std::any_of(used.faces.begin(), used.faces.end(), [](const ModelFace& f) { return !f.trims.empty(); })
                ? 4.0
                : 2.0;
  m.locations.resize(tess.vertexCount());
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < tess.vertexCount(); ++i) {
    m.locations[i] = tess.location(i);
    if (onlyFace >= 0) m.locations[i].face = onlyFace;
    lo = glm::min(lo, tess.positions()[i]);
    hi = glm::max(hi, tess.positions()[i]);
  }
  if (tess.vertexCount() > 0) m.size = std::max(glm::length(hi - lo), 1e-300);
  // Triangles with an undefined corner (NaN position) cannot seed anything.
  std::vector<std::uint32_t> tris;
  const std::vector<std::uint32_t>& all = tess.triangles();
  const std::vector<glm::dvec3>& p = tess.positions();
  auto finite = [](const glm::dvec3& q) { return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z); };
  for (std::size_t t = 0; t + 2 < all.size(); t += 3)
    if (finite(p[all[t]]) && finite(p[all[t + 1]]) && finite(p[all[t + 2]]))
      tris.insert(tris.end(), all.begin() + static_cast<std::ptrdiff_t>(t),
                  all.begin() + static_cast<std::ptrdiff_t>(t) + 3);
  if (!tris.empty()) m.triangles = std::make_unique<TriangleIndex>(p, std::move(tris));
}

ClosestPointFinder::~ClosestPointFinder() = default;

double ClosestPointFinder::modelSize() const { return index_->size; }
double ClosestPointFinder::tolerance() const { return index_->tolerance; }

std::optional<ClosestPoint> ClosestPointFinder::find(const glm::dvec3& x) const {
  const Index& m = *index_;
  if (!m.triangles) return std::nullopt;
  const std::vector<TriangleNear> near = m.triangles->nearest(x, m.slack * m.tolerance);
  // A candidate whose nearest point lies within the cap radius sqrt((d + slack)^2 - d^2) of a refined result
  // on the same face is in that result's basin; any other starts a refinement of its own (nearest first).
  std::optional<ClosestPoint> best;
  std::vector<ClosestPoint> results;
  for (const TriangleNear& c : near) {
    if (static_cast<int>(results.size()) >= m.maxRefinements) break;
    const std::uint32_t* t = m.triangles->triangle(c.triangle);
    const glm::dvec3 q = c.bary.x * m.triangles->position(t[0]) + c.bary.y * m.triangles->position(t[1]) +
                         c.bary.z * m.triangles->position(t[2]);
    // The cap of the surface within d + slack of x around one foot point has this radius (on a plane).
    const double far = c.distance + m.slack * m.tolerance, reach2 = far * far - c.distance * c.distance;
    const SurfaceLocation &a = m.locations[t[0]], &b = m.locations[t[1]], &e = m.locations[t[2]];
    const glm::dvec3& w = c.bary;
    const double u = w.x * a.u + w.y * b.u + w.z * e.u, v = w.x * a.v + w.y * b.v + w.z * e.v;
    // Near in space is not enough: across a periodic seam (or a pole) one place has two parameter regions,
    // and a result held at one domain edge says nothing about the minimum just inside the other edge.
    const ParamDomain& dom = model_.faces[static_cast<std::size_t>(a.face)].domain;
    const double nearU = 0.25 * (dom.u1 - dom.u0), nearV = 0.25 * (dom.v1 - dom.v0);
    if (std::any_of(results.begin(), results.end(), [&](const ClosestPoint& r) {
          return r.location.face == a.face && glm::dot(r.point - q, r.point - q) < reach2 &&
                 std::abs(r.location.u - u) < nearU && std::abs(r.location.v - v) < nearV;
        }))
      continue;
    results.push_back(refineClosestPoint(model_.faces[static_cast<std::size_t>(a.face)], a.face, u, v, x, m.size));
    if (!best || results.back().distance < best->distance) best = results.back();
  }
  return best;
}

}  // namespace ab
