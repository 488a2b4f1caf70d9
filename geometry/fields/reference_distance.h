#pragma once
// ReferenceDistance: a non-geometric attribute given by a reference model (a rest shape): the signed
// distance from a point to the closest point of the reference, positive on the side its normal (along
// Su x Sv) points to, times a scale (a spring constant turns compression into force). The reference model
// is owned by the caller and must outlive this. Thread-safe after construction.
#include "geometry/model/scalar_field.h"
#include "geometry/model/surface_model.h"

#include <memory>

namespace ab {

class ClosestPointFinder;

class ReferenceDistance final : public ScalarField {
 public:
  ReferenceDistance(const SurfaceModel& reference, double scale = 1.0);
  ~ReferenceDistance();
  ReferenceDistance(const ReferenceDistance&) = delete;
  ReferenceDistance& operator=(const ReferenceDistance&) = delete;

  // scale * signed distance of x from the reference; NaN when x is not finite, the reference is empty or
  // its normal at the closest point is undefined (a pole) while x is off the surface.
  double evaluate(const glm::dvec3& x) const;
  double evaluate(const SurfaceLocation&, const glm::dvec3& point) const override { return evaluate(point); }

 private:
  const SurfaceModel& reference_;
  double scale_;
  std::unique_ptr<ClosestPointFinder> finder_;
};

}  // namespace ab
