#pragma once
// The chordal error a tessellation achieves: how far its triangles are from the exact surface. The mesher
// aims at a tolerance with estimates (geometry/tessellation/tessellation.h effectiveTolerance); this measures
// what came out, so that `export` can report it.
#include "geometry/model/surface_model.h"
#include "geometry/tessellation/tessellation.h"

namespace ab {

// The largest distance between a triangle's point and the surface at that point's (face, u, v), over the
// centroid, the edge midpoints and three more inner points of every triangle (interpolated linearly in (u,v)
// from its corners).
// Points where the surface is undefined (NaN) are skipped. `threads` as parallelFor (0: all).
double measuredChordalError(const SurfaceModel& model, const Tessellation& tessellation, int threads = 0);

}  // namespace ab
