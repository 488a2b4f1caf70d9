#pragma once
// Private to the tessellation's sources: the OpenMesh mesh that a Tessellation owns (MeshData) and the steps
// 4 to 6 of Tessellation::Tessellation that build it from the candidates (tessellation_candidates.h). Shared
// because Tessellation::Impl (tessellation.cpp) is this data, while tessellation_mesh.cpp builds it; only
// these two sources compile OpenMesh.
#include "geometry/tessellation/internal/tessellation_candidates.h"
#include "geometry/tessellation/tessellation.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace ab {
namespace tessellation_detail {

struct MeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

// The mesh owns the per-vertex data as OpenMesh vertex properties; the public arrays are views of their
// storage (PropertyT::data_vector), so nothing is copied.
struct MeshData {
  TriMesh mesh;
  OpenMesh::VPropHandleT<glm::dvec3> position, normal;
  OpenMesh::VPropHandleT<std::int32_t> face;
  OpenMesh::VPropHandleT<double> u, v;
  std::vector<OpenMesh::VPropHandleT<float>> values;
  // Tessellation::addField's values: plain arrays, since the mesh has no vertices by then (an OpenMesh property
  // added to it would resize every vertex property to none).
  std::vector<std::vector<float>> fieldValues;
  std::vector<std::string> fieldNames;
  OpenMesh::EPropHandleT<EdgeTag> tag;
  std::vector<glm::vec3> shadingNormals;
  std::vector<std::uint32_t> triangles;
  std::vector<TessellationEdge> edges;
  std::vector<Attribute> attributes;
  std::vector<glm::dvec4> attributeParams;  // one per attribute
  std::vector<FaceGrid> grids;
  double tolerance = 0.0;
  bool capped = false;
  std::size_t vertexCount = 0;  // the mesh's, kept when releaseConnectivity empties it
  bool connected = true;        // OpenMesh faces built (TessellationOptions::edges)
};

// Once the tessellation is built nothing walks the mesh again: its connectivity (vertices, half-edges, faces,
// about 100 bytes a triangle), OpenMesh's copy of the points and the edge tags are released; the vertex
// properties stay (ArrayKernel::clean keeps the property vectors), so the public arrays stay valid.
void releaseConnectivity(MeshData& m);

// Step 4: referenced candidates become mesh vertices, in candidate order, and the triangles faces; returns the
// candidate of each vertex. Connectivity only: positions and values come with fillVertexData. `connect` false
// (TessellationOptions::edges): the vertices and the triangle list only, no OpenMesh faces.
std::vector<std::uint32_t> buildConnectivity(MeshData& m, const std::vector<Candidate>& candidates,
                                             const std::vector<std::uint32_t>& tri, const std::vector<char>& referenced,
                                             bool connect = true);

// Step 4b: vertex properties from the evaluation. The properties come once the mesh is built, each sized once
// (added earlier, every one of them grew with each add_vertex and add_face). Where vertex k is candidate k (every
// candidate referenced, none copied: grids without trims), the positions and normals are moved out of `ev`
// instead of copied (a million-face mesh's 200 MB of fresh pages). OpenMesh's own points are not set: nothing
// reads them, and releaseConnectivity drops them.
void fillVertexData(MeshData& m, const std::vector<Candidate>& candidates, Evaluated& ev,
                    const std::vector<std::uint32_t>& candidateOfVertex);

// Step 5: edges tagged as patch boundary, span boundary or interior.
void tagEdges(MeshData& m, const SurfaceModel& model, const CandidateSet& set,
              const std::vector<std::uint32_t>& candidateOfVertex);

// Step 6: shading normals, the exact normal where it exists.
void computeShadingNormals(MeshData& m, int threads);

}  // namespace tessellation_detail
}  // namespace ab
