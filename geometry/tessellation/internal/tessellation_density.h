#pragma once
// Private to the tessellation: how finely each face is cut. planFaceGrids samples every knot span of every
// face, estimates bounds on |Su|, |Sv|, |Suu|, |Suv|, |Svv| there and picks, per span column and span row,
// the number of grid cells that keeps the chordal error and the edge length under their limits (see
// docs/architecture.md, "Tessellation"). The result is one tensor grid per face whose lines contain all
// span breaks.
#include "geometry/model/surface_model.h"
#include "geometry/tessellation/tessellation.h"

#include <cmath>
#include <vector>

namespace ab {

struct GridPlan {
  std::vector<FaceGrid> grids;  // one per face
  double tolerance = 0.0;       // chordal tolerance aimed at, after the default and the cap
  double bboxDiagonal = 0.0;    // of the sampled points
  bool capped = false;
};

// How a face splits into spans: breaks inside its domain, ends included (the NURBS knot values; the
// sub-face tiles of a subdivision n-gon; just the domain ends otherwise).
struct FaceSpanLayout {
  std::vector<double> breaksU, breaksV;
  // The parameterization jumps at interior breaks (subdivision sub-face tiles): the grid gets two lines
  // there, the break and the largest double below it, so each tile is evaluated from its own side, and
  // the zero-width cells between the two lines are not triangulated.
  bool seams = false;
  // Only s + t <= 1 of [0,1]^2 is on the surface (Loop triangles): same cell count along u and v, so the
  // cut s + t = 1 runs through grid vertices.
  bool triangular = false;
};

FaceSpanLayout faceSpanLayout(const ModelFace& face);

// True for the zero-width cells between the two lines of a seam.
inline bool isSeamCell(double t0, double t1) { return t1 <= std::nextafter(t0, HUGE_VAL); }

GridPlan planFaceGrids(const SurfaceModel& model, const TessellationOptions& options);

}  // namespace ab
