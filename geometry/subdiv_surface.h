#pragma once
// Subdivision limit surfaces of polygon control meshes, evaluated exactly with OpenSubdiv (Bfr) in double
// precision. A control mesh becomes a SurfaceModel with one SubdivFace per base face; all faces share one
// prepared OpenSubdiv topology. OpenSubdiv types stay in subdiv_surface.cpp.
#include "geometry/surface_model.h"

#include <glm/vec3.hpp>

#include <vector>

namespace ab {

enum class SubdivScheme { Catmark, Loop, Bilinear };

// A polygon mesh as plain arrays: faceVertices holds the vertex indices of all faces, faceSizes[i] of them
// for face i, counter-clockwise seen from outside.
struct ControlMesh {
  std::vector<glm::dvec3> points;
  std::vector<int> faceSizes;
  std::vector<int> faceVertices;
  // Optional semi-sharp creases: pairs of vertex indices (2 per edge) and one sharpness per edge.
  std::vector<int> creaseEdges;
  std::vector<float> creaseSharpness;
};

// Loop for all-triangle meshes, Catmull-Clark otherwise.
SubdivScheme defaultScheme(const ControlMesh& mesh);

// Builds the limit surface model. Throws std::invalid_argument on bad topology (index out of range,
// faces with fewer than 3 vertices, Loop on a non-triangle mesh, non-manifold input OpenSubdiv rejects).
SurfaceModel buildSubdivModel(const ControlMesh& mesh, SubdivScheme scheme);

const char* schemeName(SubdivScheme s);

}  // namespace ab
