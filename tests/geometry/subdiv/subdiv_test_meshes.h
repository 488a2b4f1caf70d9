#pragma once
// The control meshes of the subdivision tests, one per face type: regular and boundary Catmull-Clark quads (a
// jittered open grid), irregular quads (a cube), semi-sharp and infinitely sharp creases and corners, n-gon
// sub-faces (triangles, pentagons, a hexagon, a 10-gon), Loop triangles (icosahedron, an open fan with a
// boundary), holes, boundary interpolation modes, bilinear faces, and meshes over several patch chunks.
#include "geometry/subdiv/subdiv_surface.h"

#include <string>
#include <vector>

namespace ab::test {

struct FaceType {
  std::string name;
  ControlMesh mesh;
  SubdivScheme scheme;
  // Rounding in second derivatives grows with |P| / (face size) times 4^depth (weights of the deepest
  // patches): 1e-12 on the small meshes; on the 100-face-wide grids (|P| ~ 100 faces) they differ by
  // up to 4e-12 whether evaluated in one patch table or in chunks (the same with chunking turned off).
  double tolerance = 1e-12;
};

// Every face type above, with its scheme and the tolerance Bfr and the patch table agree to.
std::vector<FaceType> subdivFaceTypes();

}  // namespace ab::test
