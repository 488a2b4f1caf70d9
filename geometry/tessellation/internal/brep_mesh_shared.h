#pragma once
// Private to the B-rep mesher's two sources, brep_edges.cpp (the shared edges, clipped at knot lines and
// discretised) and brep_face_mesh.cpp (each face's triangulation): what both must agree on. The edges put a
// point wherever a knot line crosses them and the faces chain their knot lines through those points, so
// both take the knot lines from the one walk below; otherwise a line one side counts and the other does not
// would leave a crack.
#include "geometry/tessellation/tessellation.h"

#include <glm/vec3.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

namespace ab {

inline bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Calls visit(axis, line, value) for every interior span break of the grid, along u (axis 0) then along v,
// each in increasing order: the domain ends bound the loops, and the doubled lines of parameter jumps are
// not knot lines.
template <class Visit>
void forEachInteriorKnot(const FaceGrid& g, const Visit& visit) {
  for (int axis = 0; axis < 2; ++axis) {
    const std::vector<double>& lines = axis == 0 ? g.u : g.v;
    const std::vector<bool>& isBreak = axis == 0 ? g.uIsBreak : g.vIsBreak;
    for (std::size_t c = 1; c + 1 < lines.size(); ++c)
      if (isBreak[c] && lines[c] > lines[c - 1] && lines[c + 1] > lines[c]) visit(axis, c, lines[c]);
  }
}

}  // namespace ab
