#pragma once
// ClosestPointFinder: projects points in space onto a SurfaceModel (the closest surface point over all
// faces, or over one face). Seeds come from a kd-tree (nanoflann) of surface samples taken per knot span,
// then a damped Newton iteration on |S(u,v) - x|^2 inside each face's parameter domain refines the best
// seeds. Trimming loops are not applied: the result lies on the face's underlying surface within its UV
// bounds. Thread-safe after construction.
#include "geometry/surface_model.h"

#include <memory>
#include <optional>

namespace ab {

struct ClosestPoint {
  SurfaceLocation location;
  glm::dvec3 point{0.0};
  double distance = 0.0;
};

class ClosestPointFinder {
 public:
  // onlyFace >= 0 restricts the search to that face.
  explicit ClosestPointFinder(const SurfaceModel& model, int onlyFace = -1);
  ~ClosestPointFinder();
  ClosestPointFinder(const ClosestPointFinder&) = delete;
  ClosestPointFinder& operator=(const ClosestPointFinder&) = delete;

  // Empty only when the model has no usable face.
  std::optional<ClosestPoint> find(const glm::dvec3& x) const;

 private:
  struct Index;
  const SurfaceModel& model_;
  std::unique_ptr<Index> index_;
};

// Newton refinement from a start location on one face; returns the local minimum of the distance.
ClosestPoint refineClosestPoint(const ModelFace& face, int faceIndex, double u, double v, const glm::dvec3& x);

}  // namespace ab
