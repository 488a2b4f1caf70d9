#pragma once
// ClosestPointFinder: projects points in space onto a SurfaceModel: the closest point of the trimmed faces
// (over all faces, or over one face). The model is tessellated once (chordal tolerance tau) and indexed in
// an Embree BVH (TriangleIndex); a query asks rtcPointQuery for the nearest triangle (distance d) and every
// triangle within d + 2 tau (4 tau on models with trimmed faces, whose snapped triangles may be 1.9 tau
// off): a surface point at distance D* lies within tau of the mesh and the mesh within tau of the surface,
// so every triangle near a global minimum is in that set. Nearest first, each candidate seeds an exact
// Newton refinement at its barycentric (face, u, v) (refineClosestPoint: domain edges and trims handled)
// unless its nearest point lies within three of its longest edges of a result already found on the same
// face (then it is in that result's basin); the nearest result wins. Thread-safe after construction.
#include "geometry/analysis/surface_newton.h"
#include "geometry/model/surface_model.h"

#include <cstddef>
#include <memory>
#include <optional>

namespace ab {

struct ClosestPointOptions {
  // Chordal tolerance of the seed tessellation; <= 0: 1e-3 of the model's bounding-box diagonal.
  double tolerance = 0.0;
  std::size_t maxTriangles = 2'000'000;
  // Most refinements per query (nearest first); more than one only where separate places are about equally
  // near, e.g. on a torus's axis.
  int maxRefinements = 16;
  int threads = 0;  // for the tessellation
};

class ClosestPointFinder {
 public:
  // onlyFace >= 0 restricts the search to that face. Throws GeometryError for a model without faces.
  explicit ClosestPointFinder(const SurfaceModel& model, int onlyFace = -1, const ClosestPointOptions& options = {});
  ~ClosestPointFinder();
  ClosestPointFinder(const ClosestPointFinder&) = delete;
  ClosestPointFinder& operator=(const ClosestPointFinder&) = delete;

  // Empty only when the tessellation has no triangle (no usable face).
  std::optional<ClosestPoint> find(const glm::dvec3& x) const;

  // Bounding-box diagonal of the tessellation (the unit of the stopping tolerance) and its chordal tolerance.
  double modelSize() const;
  double tolerance() const;

 private:
  struct Index;
  const SurfaceModel& model_;
  std::unique_ptr<Index> index_;
};

}  // namespace ab
