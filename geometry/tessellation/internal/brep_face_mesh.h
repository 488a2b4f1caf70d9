#pragma once
// Private to the tessellation: watertight meshes of CAD faces (faces with ModelFace::boundary). Every
// B-rep edge is discretised once, in 3D (discretiseEdges), and every face that uses it takes the same
// points through its pcurve; inside each face a constrained Delaunay triangulation in (u,v)
// (geometry/brep/uv_triangulation.h) of the boundary loops, the face's tensor grid points that lie inside
// them, and its knot lines as chains of segments from boundary to boundary through those points; triangles whose
// chordal error at the centroid or at an inner edge's midpoint exceeds the tolerance get their centroid inserted until
// none does (a few rounds). See docs/architecture.md, "Tessellation of B-rep faces".
#include "geometry/model/surface_model.h"
#include "geometry/tessellation/tessellation.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace ab {

// The model's edges with one more sample wherever a pcurve crosses an interior knot line (span break) of its
// face: between the two neighbouring samples at the crossing's fraction (t, 3D point and every use's (u,v)
// linear there), with that face's coordinate set to the knot value exactly. `onKnot` lists, per edge, the
// samples that lie on a knot line of a face using it (new or already there); the discretisation keeps
// them, so every knot line of a face meets its boundary at a shared edge point (no crack, no snapping).
// Edges that no knot line crosses are the model's own (not copied: the tessellation clips on every call).
struct KnotClippedEdges {
  const std::vector<ModelEdge>* model = nullptr;
  std::vector<ModelEdge> clipped;    // the edges with new samples
  std::vector<std::int32_t> copyOf;  // per model edge: index into clipped, or -1 for the model's edge
  std::vector<std::vector<std::uint32_t>> onKnot;
  std::size_t size() const { return copyOf.size(); }
  const ModelEdge& operator[](std::size_t e) const {
    return copyOf[e] < 0 ? (*model)[e] : clipped[static_cast<std::size_t>(copyOf[e])];
  }
};

// Per edge of `edges`: the indices into ModelEdge::t of the samples that become mesh
// vertices (first and last included, and every onKnot sample). Chosen so that the 3D polyline stays within
// `tolerance` of the edge's samples, and the surface at each pcurve chord's midpoint within `tolerance` of
// the 3D chord's midpoint, on every face using the edge; segments no longer than maxEdgeLength (0: no
// limit). Degenerate edges get as many segments as the face's grid has cells along them.
struct DiscretisedEdges {
  KnotClippedEdges edges;
  std::vector<std::vector<std::uint32_t>> points;  // per edge: the picked samples of edges[e]
};
// The model's edges clipped at the grids' knot lines (KnotClippedEdges), then discretised (DiscretisedEdges),
// each edge in one pass.
DiscretisedEdges discretiseEdges(const SurfaceModel& model, const std::vector<FaceGrid>& grids, double tolerance,
                                 double maxEdgeLength, int threads);

struct BrepFaceMesh {
  struct Vertex {
    double u = 0.0, v = 0.0;
    bool onEdge = false;  // a point of a B-rep edge: its position is the edge's, shared with the neighbours
    glm::dvec3 point{0.0};
  };
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> triangles;                            // 3 per triangle, counter-clockwise in (u,v)
  std::vector<std::pair<std::uint32_t, std::uint32_t>> knotEdges;  // mesh edges on knot lines (a < b), sorted
  // Boundary segments (edge, index into its edge points: the segment from point q to q+1) that crossed
  // another constraint; CGAL split them at a vertex the neighbouring face lacks (a crack). The tessellation
  // refines those edges and meshes their faces again.
  std::vector<std::pair<int, std::uint32_t>> crossedSegments;
  bool ok = false;  // false: the boundary could not be triangulated (the caller uses the grid path)
};

// `edges`: the clipped edges of discretiseEdges, `edgePoints` their picked samples.
BrepFaceMesh meshBrepFace(const SurfaceModel& model, const KnotClippedEdges& edges, int face, const FaceGrid& grid,
                          const std::vector<std::vector<std::uint32_t>>& edgePoints, double tolerance);

}  // namespace ab
