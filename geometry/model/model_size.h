#pragma once
// sampledModelSize: the length scale of a model without tessellating it, the bounding-box diagonal of a
// 9 x 9 grid of points over each face's domain (trim holes included). Sample placement measures "far from
// the surface" with it and scenes with fields derive their tessellation's edge limit from it.
#include "geometry/model/surface_model.h"

namespace ab {

// 0 when no sampled point is finite.
double sampledModelSize(const SurfaceModel& model);

}  // namespace ab
