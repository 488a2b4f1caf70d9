#pragma once
// Which part of a face is in use: its domain rectangle, cut by its trim loops when it has any. Shared by
// the tessellation (which cells to keep), the overlays (where to cut lines) and the CSV grid export.
#include "geometry/model/surface_model.h"

namespace ab {

// True when (u,v) lies in the face's domain and, when the face has trim loops, inside the region they
// bound. The even-odd rule over all loops is used, so holes are excluded whatever their orientation.
bool insideTrimmedRegion(const ModelFace& face, double u, double v);

// The point of the face's trim loops nearest to `uv`, distances measured after dividing u by scale.x and v
// by scale.y (so that anisotropic parameterizations snap sensibly); `uv` itself when there are no loops.
glm::dvec2 closestTrimPoint(const ModelFace& face, const glm::dvec2& uv, const glm::dvec2& scale);

// Bounding rectangle of the trim loops, clipped to the domain; the domain when there are no loops.
ParamDomain trimBounds(const ModelFace& face);

}  // namespace ab
