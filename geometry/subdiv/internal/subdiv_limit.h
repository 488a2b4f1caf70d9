#pragma once
// Internal to geometry/subdiv: the one OpenSubdiv structure of a control mesh that every SubdivFace of it
// shares (Far::PatchTable, Far::PatchMap and the patch points, built once per model), and the helpers the
// room's files share. Not a public header: OpenSubdiv types stay inside the room.
#include "geometry/subdiv/subdiv_surface.h"

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace ab {

// Everything evaluation needs, prepared once for all faces. Per base face only a few integers (no heap
// object per face): the patches live in adaptive Far::PatchTables (feature-adaptive refinement to
// kApproxLevel, Gregory-basis end caps, double precision), found per (ptex face, u, v) by a Far::PatchMap,
// their control points in one flat array. The faces are split into chunks of chunkFaces consecutive faces,
// one patch table and patch map each, built one after the other from the same base refiner (refined for the
// chunk's faces only, then unrefined): Far's refined topology of a whole mesh of irregular vertices takes
// about 10 KB per face while it is built, a chunk's only for the chunk. The chunks' patches are the same
// patches one table of all faces would hold (a face's patches depend on its neighbourhood only).
// Bilinear meshes (no adaptive patch tables in OpenSubdiv) keep only the control points: their limit surface
// is the bilinear quad of each face or sub-face.
struct SubdivLimit {
  enum Flag : std::uint8_t { kHasLimit = 1, kRegular = 2 };
  // At least kChunkFaces faces a chunk, and at most kMaxChunks chunks: each chunk's refinement and table
  // also walk every base face (Far::PtexIndices, the selection), which 123 chunks of a 1M-face mesh paid 123
  // times.
  static constexpr int kChunkFaces = 8192, kMaxChunks = 32;
  // One chunk's patches: the table (its own control vertex indices refer to the chunk's refinement),
  // its patch map and the control vertex indices into `points`, parallel to the table's.
  struct Chunk {
    std::unique_ptr<const OpenSubdiv::Far::PatchTable> table;
    std::unique_ptr<const OpenSubdiv::Far::PatchMap> map;
    std::vector<int> cvs;
    // Per patch array: its first control vertex in cvs and its patches' control vertex count (a patch
    // handle's vertIndex counts from its array's first).
    std::vector<int> arrayFirstCv, arrayCvCount;
    std::vector<std::uint8_t> arrayRegular;  // the array's patches are regular B-spline patches
  };
  SubdivScheme scheme = SubdivScheme::Catmark;
  std::vector<int> faceSizes;
  std::vector<size_t> faceVertexOffset;      // first entry of face f in faceVertices
  std::vector<int> faceVertices;             // base-mesh vertex indices, as in ControlMesh
  std::vector<int> faceEdges;                // base-level edge of each entry of faceVertices (to the next corner)
  std::vector<std::uint8_t> subFaceColumns;  // U of the sub-face tiling (0 for faces without sub-faces)
  std::vector<std::uint8_t> flags;           // Flag bits per face
  std::vector<int> firstPtex;                // the ptex face of the face's first sub-face
  std::vector<Chunk> chunks;
  int chunkFaces = kChunkFaces;  // faces per chunk (the last one may hold fewer)
  const Chunk& chunkOf(int face) const {
    return chunks[static_cast<size_t>(face / chunkFaces)];
  }  // face f's patches are in chunkOf(f); none for Bilinear
  // Patch control points: the mesh's points, then the refined and end-cap points the chunks use.
  std::vector<glm::dvec3> points;
};

// Feature-adaptive refinement level of the patch table (and of Bfr's reference patch trees): Gregory end
// caps (an approximation) only in corners of 1/64 of a face's parameter extent.
inline constexpr int kApproxLevel = 6;
// Slack for (s,t) printed with %.17g on a domain edge or triangle diagonal.
inline constexpr double kParamTol = 1e-12;

// "control mesh: " + what, as a GeometryError.
[[noreturn]] void badControlMesh(const std::string& what);

// Far's topology of a validated mesh (creases, corners, holes, boundary interpolation as given).
std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> createRefiner(const ControlMesh& mesh, SubdivScheme scheme);

// Fills everything of `limit` but faceSizes/faceVertices/offsets (which it reads): flags, tiling, patch
// table, patch map and points (subdiv_limit.cpp). Consumes the refiner's refinement.
void buildLimit(const ControlMesh& mesh, OpenSubdiv::Far::TopologyRefiner& refiner, SubdivLimit& limit);

// The face's sub-face (tile) of (s,t), its local (a,b) in [0,1]^2 and da/ds, db/dt; false off the tiles.
struct SubFacePoint {
  int subFace = 0;
  double a = 0, b = 0, da = 1, db = 1;
};
bool locateSubFace(int faceSize, int columns, double s, double t, SubFacePoint& out);

// A Far::PatchParam from its two words (SubdivFace keeps them so that its public header needs no OpenSubdiv type).
inline OpenSubdiv::Far::PatchParam patchParam(const std::uint32_t (&words)[2]) {
  OpenSubdiv::Far::PatchParam param;
  param.field0 = words[0];
  param.field1 = words[1];
  return param;
}

// locateLimit's sub-face point on a regular Catmull-Clark face (one quad, no sub-faces, a limit surface)
// without its reads of the per-face arrays: (s,t) itself where finite.
inline bool locateRegularFace(double s, double t, SubFacePoint& at) {
  at = {0, s, t, 1.0, 1.0};
  return std::isfinite(s) && std::isfinite(t);
}

// Where (s,t) of face f lies on the limit surface: its sub-face point and ptex face; false off the surface
// (no limit surface, non-finite parameters, n-gon tiles k >= n, beyond a Loop triangle's diagonal).
struct LimitLocation {
  SubFacePoint at;
  int ptex = 0;
  bool triangle = false;  // a Loop triangle (parameterized over s + t <= 1)
  bool subFaces = false;  // an n-gon split into sub-face tiles
};
bool locateLimit(const SubdivLimit& limit, int face, double s, double t, LimitLocation& out);

// Every component NaN: what a point off the surface evaluates to.
SurfaceSample nanSample();
// Bilinear limit (meshes without patch tables): the face's quad (c0 (0,0), c1 (1,0), c2 (1,1), c3 (0,1)) or,
// for sub-face k of an n-gon, the quad of ck, the midpoint of edge k, the centre and the midpoint of edge k-1.
SurfaceSample evaluateBilinear(const SubdivLimit& limit, int face, const SubFacePoint& at, bool subFaces);
// P and derivatives of a regular B-spline patch (16 control vertices cvs, row by row, indices into
// limit.points) at the sub-face point `at` of its ptex face.
SurfaceSample evaluateBSplinePatch(const SubdivLimit& limit, const int* cvs, const OpenSubdiv::Far::PatchParam& param,
                                   const SubFacePoint& at);
// Its position alone, bit for bit evaluateBSplinePatch(...).p.
glm::dvec3 bsplinePatchPosition(const SubdivLimit& limit, const int* cvs, const OpenSubdiv::Far::PatchParam& param,
                                const SubFacePoint& at);
// evaluateLimit at (s,t) of a regular Catmull-Clark face, given its one patch (SubdivFace keeps it): the same
// patch, the same bits, without the descent or the per-face reads.
inline SurfaceSample evaluateRegularFace(const SubdivLimit& limit, const int* cvs,
                                         const OpenSubdiv::Far::PatchParam& param, double s, double t) {
  SubFacePoint at;
  return locateRegularFace(s, t, at) ? evaluateBSplinePatch(limit, cvs, param, at) : nanSample();
}
// P and derivatives at `where` of the chunk's patch `handle` (the patch Far::PatchMap finds for it).
SurfaceSample evaluatePatch(const SubdivLimit& limit, const SubdivLimit::Chunk& chunk,
                            const OpenSubdiv::Far::PatchTable::PatchHandle& handle, const LimitLocation& where);

// P and derivatives at (s,t) of face f through the patch table (or the bilinear quads); NaN off the surface.
SurfaceSample evaluateLimit(const SubdivLimit& limit, int face, double s, double t);
// evaluateLimit(...).p bit for bit, without the derivatives where the patch is a regular one.
glm::dvec3 limitPosition(const SubdivLimit& limit, int face, double s, double t);

// The one patch of a regular face (SubdivLimit::kRegular: a B-spline patch under Catmark, a box-spline patch
// under Loop, at depth 0, covering the face): its PatchParam, type and control vertices (indices into
// limit.points, row by row); false for other faces.
struct RegularPatch {
  OpenSubdiv::Far::PatchParam param;
  OpenSubdiv::Far::PatchDescriptor::Type type = OpenSubdiv::Far::PatchDescriptor::NON_PATCH;
  const int* cvs = nullptr;
  int count = 0;
};
bool regularFacePatch(const SubdivLimit& limit, int face, RegularPatch& out);
// The box of the control points of a regular face's one patch (B-spline or Loop box-spline: non-negative
// basis functions summing to one, so the face lies in it); false for other faces and boundary patches (whose
// masks give some points negative weights).
bool regularPatchHull(const SubdivLimit& limit, int face, glm::dvec3& lo, glm::dvec3& hi);
// evaluateLimit on the tensor grid us x vs (out[a + b * us.size()]) of a regular Catmull-Clark face, bit for
// bit, with the patch found once and each us[a]'s rows along u computed once; false (nothing written) for
// other faces and parameters outside [0,1].
bool evaluateRegularGrid(const SubdivLimit& limit, int face, std::span<const double> us, std::span<const double> vs,
                         std::span<SurfaceSample> out);

}  // namespace ab
