#include "geometry/fields/reference_distance.h"

#include "geometry/analysis/closest_point.h"

#include <cmath>
#include <limits>
#include <optional>

namespace ab {
namespace {

// The one call into the closest-point query (its implementation is being replaced by an Embree one; only
// this function needs to follow).
std::optional<ClosestPoint> closestOnReference(const ClosestPointFinder& finder, const glm::dvec3& x) {
  return finder.find(x);
}

}  // namespace

ReferenceDistance::ReferenceDistance(const SurfaceModel& reference, double scale)
    : reference_(reference), scale_(scale), finder_(std::make_unique<ClosestPointFinder>(reference)) {}

ReferenceDistance::~ReferenceDistance() = default;

double ReferenceDistance::evaluate(const glm::dvec3& x) const {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z)) return kNaN;
  const std::optional<ClosestPoint> cp = closestOnReference(*finder_, x);
  if (!cp) return kNaN;
  if (cp->distance == 0.0) return 0.0;
  const ModelFace& face = reference_.faces[static_cast<size_t>(cp->location.face)];
  const SurfaceSample s = face.surface->evaluate(cp->location.u, cp->location.v);
  const glm::dvec3 n = glm::cross(s.su, s.sv);
  const double side = glm::dot(x - cp->point, n);
  if (!(std::abs(side) > 0.0)) {
    // Normal undefined (pole) or x along the tangent plane (closest point on a boundary edge): the sign is
    // that of the offset along the normal when there is one, else the distance is unsigned there.
    if (!(glm::length(n) > 0.0)) return kNaN;
    return scale_ * cp->distance;
  }
  return scale_ * std::copysign(cp->distance, side);
}

}  // namespace ab
