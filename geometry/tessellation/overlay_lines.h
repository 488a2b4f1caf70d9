#pragma once
// Overlay polylines on a model: knot-span boundaries and iso-parameter lines, as point lists that know
// their (face, u, v). Lines are sampled at the grid values of a Tessellation in the other parameter, so
// span-boundary lines run exactly along tessellation edges and iso lines cross the mesh at its grid
// lines; on trimmed faces lines are cut where they leave the trimmed region.
#include "geometry/model/surface_model.h"
#include "geometry/tessellation/tessellation.h"

#include <glm/vec3.hpp>

#include <vector>

namespace ab {

struct OverlayPoint {
  SurfaceLocation location;
  glm::dvec3 position{0.0};
};

struct Polyline {
  std::vector<OverlayPoint> points;
  bool constantU = true;  // the line is u = const (runs along v); false: v = const
};

// Interior span breaks of every face (u = knot and v = knot lines, domain edges excluded).
std::vector<Polyline> spanBoundaryLines(const SurfaceModel& model, const Tessellation& tessellation);

// Lines u = k * spacingU and v = k * spacingV (k integer; spacing in the face's native parameter units,
// <= 0: no lines in that direction) strictly inside each face's domain; a spacing giving more than 1e5
// lines per face gives none.
std::vector<Polyline> isoParameterLines(const SurfaceModel& model, const Tessellation& tessellation, double spacingU,
                                        double spacingV);

}  // namespace ab
