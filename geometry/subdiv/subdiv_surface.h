#pragma once
// Subdivision limit surfaces of polygon control meshes, evaluated exactly with OpenSubdiv in double precision. A
// control mesh becomes a SurfaceModel with one SubdivFace per base face; all share one Far patch table and patch
// map built once per model (internal/subdiv_limit.h), through which every point is evaluated.
//
// Face-local parameters (s,t) in [0,1]^2, per base face with vertices c0..c(n-1) in file order:
// - quad (Catmark, Bilinear): Bfr's own quad parameterization: c0 at (0,0), c1 at (1,0), c2 at (1,1),
//   c3 at (0,1); Su runs along edge c0->c1, Sv along edge c0->c3.
// - triangle under Loop: c0 at (0,0), c1 at (1,0), c2 at (0,1); only s + t <= 1 is on the surface,
//   (s,t) beyond that diagonal evaluates to NaN.
// - any other n-gon (and triangles under Catmark/Bilinear): Bfr splits the face into n quad sub-faces,
//   sub-face k spanning corner ck, the midpoint of edge k (ck->ck+1), the face centre and the midpoint of
//   edge k-1. We lay these out as tiles of the unit square: a U x V grid with U = 2 for n = 3, U = 3 for
//   n = 5..9, U = 1 + floor(sqrt(n-1)) beyond (Bfr's choice), and V = ceil(n / U); tile k = j*U + i covers
//   [i/U, (i+1)/U] x [j/V, (j+1)/V]. Inside a tile the local (a,b) in [0,1]^2 has ck at (0,0), the
//   midpoint of edge k at (1,0), the centre at (1,1) and the midpoint of edge k-1 at (0,1) (Bfr's
//   normalized sub-face coordinates, as in Ptex). Tiles k >= n are not on the surface and evaluate to NaN.
//   The surface is continuous across sub-faces, its parameterization is not (tile k's edge a = 1 meets
//   tile k+1's edge b = 1); a tile edge inside the unit square belongs to the tile above or right of it.
// Faces OpenSubdiv gives no limit surface (holes) evaluate to NaN everywhere.
// Accuracy: regular regions are exact polynomial patches (to rounding). The patch table (as Bfr, the tests'
// reference, subdiv_bfr.h) uses Gregory patches next to extraordinary vertices and sharp features; we refine
// to level 6, so that only corners of 1/64 of the face's parameter extent are approximate.
#include "geometry/model/gpu_encoding.h"
#include "geometry/model/surface_model.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace ab {

enum class SubdivScheme { Catmark, Loop, Bilinear };

// How boundary vertices are treated (Sdc's VTX_BOUNDARY_*): None leaves faces on the boundary without a
// limit surface, EdgeOnly makes boundary edges infinitely sharp, EdgeAndCorner also makes valence-2
// boundary vertices sharp corners.
enum class BoundaryInterpolation { None, EdgeOnly, EdgeAndCorner };

// A polygon mesh as plain arrays: faceVertices holds the vertex indices of all faces, faceSizes[i] of them
// for face i, counter-clockwise seen from outside.
struct ControlMesh {
  std::vector<glm::dvec3> points;
  std::vector<int> faceSizes;
  std::vector<int> faceVertices;
  // Optional semi-sharp creases: pairs of vertex indices (2 per edge) and one sharpness per edge.
  std::vector<int> creaseEdges;
  std::vector<float> creaseSharpness;
  // Optional sharp vertices (corners): vertex indices and one sharpness each.
  std::vector<int> cornerVertices;
  std::vector<float> cornerSharpness;
  // Faces that are holes (no limit surface; they still shape their neighbours).
  std::vector<int> holeFaces;
  BoundaryInterpolation boundary = BoundaryInterpolation::EdgeAndCorner;
};

// Loop for all-triangle meshes, Catmull-Clark otherwise.
SubdivScheme defaultScheme(const ControlMesh& mesh);

// Builds the limit surface model. Throws GeometryError on bad topology (index out of range,
// faces with fewer than 3 vertices, Loop on a non-triangle mesh, non-manifold input OpenSubdiv rejects,
// creases on non-edges, corners or holes out of range, negative sharpness). Creases, corners, holes and
// boundary interpolation go to OpenSubdiv as given in the mesh (uniform creasing, Catmark triangles).
SurfaceModel buildSubdivModel(const ControlMesh& mesh, SubdivScheme scheme);

const char* schemeName(SubdivScheme s);

// One patch of OpenSubdiv's adaptive patch table of a control mesh (Far::PatchTable: feature-adaptive
// refinement to the level the faces are evaluated at (kApproxLevel in internal/subdiv_limit.h, Bfr's approximation
// level), infinitely sharp patches, Gregory-basis end caps, double precision), as the fragment stage
// evaluates it through OpenSubdiv's GLSL patch basis (kernels/patch_eval.h): copies of the patches of the
// table SubdivFace::evaluate uses, so both evaluate the same surface.
struct LimitPatch {
  int type = 0;     // Far::PatchDescriptor::Type: 5 LOOP, 6 REGULAR (B-spline), 9 GREGORY_BASIS, 10 GREGORY_TRIANGLE
  int subFace = 0;  // the base face's sub-face (ptex face) it lies in: 0 for quads and Loop triangles, k for
                    // sub-face k of an n-gon (the tile of SubdivFace's parameterization)
  std::uint32_t field0 = 0, field1 = 0;  // Far::PatchParam: ptex face, transition, depth, (u,v), boundary bits
  std::vector<glm::dvec3> points;        // control points (refined vertices and end-cap local points)
};

// The patches of one face for the fragment stage's exact evaluation through OpenSubdiv's patch basis: the
// base face's size and its sub-face tiling columns (SubdivFace's parameterization) and its patches (held by
// the GpuEncodingCache the query was given).
struct LimitPatchFace {
  int faceSize = 0, columns = 1;
  const std::vector<LimitPatch>* patches = nullptr;
};

// The limit surfaces of all faces of one control mesh, prepared once (defined in subdiv_surface.cpp).
struct SubdivLimit;

// SubdivFace: the limit surface over one base face of a control mesh, parameterized as described above.
// Cheap to copy around: it holds the shared prepared mesh and its face index. evaluate() is const,
// allocation-free for regular faces and safe to call from many threads.
class SubdivFace final : public Surface {
 public:
  // Made by buildSubdivModel, whose array of the mesh's faces owns `limit` (every model face shares that array).
  SubdivFace(const SubdivLimit& limit, int face);

  ParamDomain domain() const override { return {}; }
  SurfaceSample evaluate(double s, double t) const override;
  glm::dvec3 position(double s, double t) const override;  // evaluate(s, t).p bit for bit
  // 3 for a regular Catmull-Clark face (one bicubic B-spline patch), 0 otherwise.
  int polynomialPatchDegree() const override;
  // Regular faces without a boundary: the box of their one B-spline (Catmark) or box-spline (Loop) patch's
  // control points. Others (Gregory end caps, boundary masks with phantom points): false.
  bool controlHullBox(glm::dvec3& lo, glm::dvec3& hi) const override;
  // Bit for bit evaluate() per point; regular Catmull-Clark faces find their patch once and share each
  // column's basis and rows along s between the grid's points.
  void evaluateGrid(std::span<const double> us, std::span<const double> vs,
                    std::span<SurfaceSample> out) const override;
  std::string kind() const override;
  // The base face's edges in (s,t): the unit square's sides for quads, the triangle's three sides under
  // Loop, and for other n-gons the two boundary edges of every sub-face tile (ck to the midpoint of edge k,
  // the midpoint of edge k-1 to ck); none for faces without a limit surface.
  std::vector<ParamSegment> boundarySegments(const ParamDomain& inUse) const override;
  // Quads: one span. n-gons: Bfr's sub-face tiles (seams between them). Loop triangles: one span.
  SpanLayout spanLayout() const override;
  bool isTriangular() const override { return isTriangle(); }
  ControlFace controlFace() const override;

  int baseFace() const { return face_; }
  // Number of corners of the base face.
  int faceSize() const;
  // Whether the face is parameterized over the triangle s, t >= 0, s + t <= 1 (Loop triangles), not [0,1]^2.
  bool isTriangle() const;
  // Base-mesh vertex index of corner k (0 <= k < faceSize()), so neighbours can be found by shared edges.
  int cornerVertex(int k) const;
  // Identifies the control mesh the face belongs to (faces of one mesh share it).
  const void* meshId() const;
  // Whether OpenSubdiv gave this face a limit surface (false: every evaluation is NaN).
  bool hasLimitSurface() const;
  // Whether (s,t) is on the face's parameter tiles: false in the tiles k >= n of an n-gon and, for Loop
  // triangles, beyond s + t = 1 (evaluation gives NaN there).
  bool coversParameter(double s, double t) const override;
  // Whether the face is one regular B-spline (Catmark) or box-spline (Loop) patch.
  bool isRegular() const;
  // Bfr's sub-face tiling of an n-gon: U (columns; 0 for quads and Loop triangles).
  int subFaceColumns() const;
  // The patches of every base face of this face's control mesh (index: base face; empty: no limit surface).
  // Copies them out of the mesh's shared patch table on each call: call once per mesh (limitPatchFace caches).
  std::vector<std::vector<LimitPatch>> meshLimitPatches() const;
  // The face's patches, its mesh's built once per cache (none: no limit surface, no patches).
  std::optional<LimitPatchFace> limitPatchFace(GpuEncodingCache& cache) const;
  // A polynomial face (regular Catmull-Clark) as one bicubic Bezier patch, others as their OpenSubdiv
  // patches (subdiv_gpu.cpp).
  int encodeForGpu(const ParamDomain& inUse, GpuFaceEncoder& out) const override;
  // Attributes of many (s,t) at once, evaluate() + computeAttributes bit for bit, the face's patch lookup
  // shared between the points of a batch (subdiv_batch.cpp). Valid while the face's model lives.
  std::unique_ptr<BatchAttributeEvaluator> batchEvaluator() const override;
  bool evaluateBatch(std::span<const double> u, std::span<const double> v,
                     std::span<GeometricAttributes> out) const override;  // subdiv_batch.cpp
  void prefetch(int stage, double u, double v) const override;            // subdiv_batch.cpp

 private:
  const int* regularCvs() const;  // the regular patch's control vertex indices, or null

  const SubdivLimit* limit_;
  std::int32_t face_;
  // A regular Catmull-Clark face's one B-spline patch (depth 0: the patch Far::PatchMap finds for every (s,t)
  // of the face), kept here so that a point of it costs neither the quadtree's descent nor a read of the
  // mesh's per-face arrays: its first control vertex in its chunk's (-1: not such a face) and its
  // Far::PatchParam's two words (32 bytes a face).
  std::int32_t regularCv_ = -1;
  std::uint32_t regularParam_[2] = {0, 0};
};

}  // namespace ab
