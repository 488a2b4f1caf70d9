#include "geometry/model/model_size.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace ab {

double sampledModelSize(const SurfaceModel& model) {
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const ModelFace& f : model.faces) {
    if (!f.surface) continue;
    const ParamDomain& d = f.domain;
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; j <= 8; ++j) {
        const glm::dvec3 p = f.surface->evaluate(d.u0 + (d.u1 - d.u0) * i / 8.0, d.v0 + (d.v1 - d.v0) * j / 8.0).p;
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
  }
  const double size = lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
  return std::isfinite(size) ? size : 0.0;
}

}  // namespace ab
