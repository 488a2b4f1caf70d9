// SubdivFace's GPU encoding (Surface::encodeForGpu): a face whose limit surface is one bicubic polynomial as
// a Bezier patch in the NURBS buffers, any other face with a limit surface as its patches of OpenSubdiv's
// adaptive patch table for the GLSL patch basis (kernels/patch_eval.h).
#include "geometry/subdiv/subdiv_surface.h"

#include "geometry/subdiv/internal/subdiv_limit.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

namespace ab {
namespace {

// A limit-surface quad whose (s,t) parameterization is one bicubic polynomial (regular Catmull-Clark
// patches are uniform bicubic B-splines) is exactly a degree 3 x 3 Bezier patch: interpolate it at the
// 4 x 4 nodes {0, 1/3, 2/3, 1}^2 through the inverse Bernstein matrix, then confirm at other points.
// Returns false (the face keeps per-vertex values) when the confirmation fails, e.g. near an
// extraordinary vertex where the limit surface is not polynomial.
bool fitBezierPatch(const Surface& surface, std::vector<glm::dvec4>& controlPoints) {
  const glm::dmat4 bernstein = [] {
    glm::dmat4 m(0.0);
    const double binomial[4] = {1.0, 3.0, 3.0, 1.0};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const double x = i / 3.0;
        m[j][i] = binomial[j] * std::pow(x, j) * std::pow(1.0 - x, 3 - j);  // row i (node), column j (basis)
      }
    return m;
  }();
  const glm::dmat4 inv = glm::inverse(bernstein);
  glm::dvec3 samples[4][4];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) samples[i][j] = surface.evaluate(i / 3.0, j / 3.0).p;
  glm::dvec3 c[4][4];
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      c[a][b] = glm::dvec3(0.0);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) c[a][b] += inv[i][a] * inv[j][b] * samples[i][j];
    }
  // Confirm away from the nodes, relative to the patch size.
  double size = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) size = std::max(size, glm::length(samples[i][j] - samples[0][0]));
  for (const glm::dvec2 st : {glm::dvec2(0.17, 0.61), glm::dvec2(0.83, 0.29), glm::dvec2(0.5, 0.05)}) {
    glm::dvec3 p(0.0);
    const double bs[4] = {std::pow(1 - st.x, 3), 3 * st.x * std::pow(1 - st.x, 2), 3 * st.x * st.x * (1 - st.x),
                          std::pow(st.x, 3)};
    const double bt[4] = {std::pow(1 - st.y, 3), 3 * st.y * std::pow(1 - st.y, 2), 3 * st.y * st.y * (1 - st.y),
                          std::pow(st.y, 3)};
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) p += bs[a] * bt[b] * c[a][b];
    const glm::dvec3 q = surface.evaluate(st.x, st.y).p;
    if (!(glm::length(p - q) <= 1e-9 * std::max(size, 1e-300))) return false;
  }
  for (int b = 0; b < 4; ++b)
    for (int a = 0; a < 4; ++a) controlPoints.emplace_back(c[a][b], 1.0);  // u (s) index fastest
  return true;
}

// A regular Catmull-Clark face (one B-spline patch at depth 0, SubdivLimit::kRegular) as its bicubic Bezier
// patch, exactly: OpenSubdiv's phantom points beyond a boundary (2 P1 - P2, the boundary masks of
// bsplinePatch) folded into the 4 x 4 B-spline points, then each row and column converted from the uniform
// B-spline basis to Bernstein's (b0 = (P0 + 4 P1 + P2) / 6, b1 = (2 P1 + P2) / 3, b2 = (P1 + 2 P2) / 3,
// b3 = (P1 + 4 P2 + P3) / 6). No evaluation: about 200 operations instead of fitBezierPatch's 19 points.
bool convertRegularPatch(const SubdivLimit& limit, int face, std::vector<glm::dvec4>& controlPoints) {
  RegularPatch patch;
  if (!regularFacePatch(limit, face, patch) || patch.type != OpenSubdiv::Far::PatchDescriptor::REGULAR) return false;
  const OpenSubdiv::Far::PatchParam& param = patch.param;
  const int* cvs = patch.cvs;
  glm::dvec3 b[4][4];  // b[row (v)][column (u)]
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) b[i][j] = limit.points[static_cast<size_t>(cvs[4 * i + j])];
  const int boundary = param.GetBoundary();  // bit 0: v = 0 edge, 1: u = 1, 2: v = 1, 3: u = 0
  for (int k = 0; k < 4; ++k) {
    if (boundary & 8) b[k][0] = 2.0 * b[k][1] - b[k][2];
    if (boundary & 2) b[k][3] = 2.0 * b[k][2] - b[k][1];
  }
  for (int k = 0; k < 4; ++k) {
    if (boundary & 1) b[0][k] = 2.0 * b[1][k] - b[2][k];
    if (boundary & 4) b[3][k] = 2.0 * b[2][k] - b[1][k];
  }
  auto toBezier = [](glm::dvec3 p0, glm::dvec3 p1, glm::dvec3 p2, glm::dvec3 p3, glm::dvec3* out, int step) {
    out[0] = (p0 + 4.0 * p1 + p2) / 6.0;
    out[step] = (2.0 * p1 + p2) / 3.0;
    out[2 * step] = (p1 + 2.0 * p2) / 3.0;
    out[3 * step] = (p1 + 4.0 * p2 + p3) / 6.0;
  };
  glm::dvec3 rows[4][4], c[4][4];
  for (int i = 0; i < 4; ++i) toBezier(b[i][0], b[i][1], b[i][2], b[i][3], &rows[i][0], 1);
  for (int j = 0; j < 4; ++j) toBezier(rows[0][j], rows[1][j], rows[2][j], rows[3][j], &c[0][j], 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) controlPoints.emplace_back(c[i][j], 1.0);  // u (s) index fastest
  return true;
}

// The Bezier patch's FaceParams: degree 3 x 3, 4 x 4 control points (the last 16 added), two clamped knot
// vectors on [0,1], written once per encoding and shared by all Bezier patches (16 doubles a face otherwise).
void encodeBezierPatch(GpuFaceEncoder& out) {
  static const char kBezierKnots = 0;  // the cache key
  shared::FaceParams& fp = out.face;
  fp.degreeU = fp.degreeV = 3;
  fp.countU = fp.countV = 4;
  fp.firstKnotU = out.cache.get<int>(&kBezierKnots, [&out] {
    const int first = static_cast<int>(out.knots.size());
    for (int k = 0; k < 2; ++k) out.knots.insert(out.knots.end(), {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0});
    return first;
  });
  fp.firstKnotV = fp.firstKnotU + 8;
  fp.firstControlPoint = static_cast<int>(out.controlPoints.size()) - 16;
}

// Where the encoding placed each point of a mesh's patch table (SubdivLimit::points) in the control point buffer:
// each point once, when the first patch that uses it is encoded, so that the patches around a vertex share it
// (a Loop mesh's faces hold 100 to 200 patch points each at the adaptive level: copies took 830 MB on a
// 124k-face mesh, indices 4 bytes each). Mutable behind the cache's const: filled as faces are encoded.
class PlacedPoints {
 public:
  explicit PlacedPoints(std::size_t points) : index_(points, -1) {}
  int at(const std::vector<glm::dvec3>& points, int point, std::vector<glm::dvec4>& controlPoints) const {
    int& slot = index_[static_cast<std::size_t>(point)];
    if (slot < 0) {
      slot = static_cast<int>(controlPoints.size());
      controlPoints.emplace_back(points[static_cast<std::size_t>(point)], 1.0);
    }
    return slot;
  }

 private:
  mutable std::vector<int> index_;
};

// The face's patch quadtree (kernels/gpu_layout.h's kSubPatchNode entries): Far::PatchMap's tree, read back
// from the patch map itself by finding the patch at the centre of every quadrant (a quadrant whose patch is
// deeper than the quadrant becomes a node), so that the fragment stage descends to the patch the CPU finds.
// Quadrants are squares [u0, u0 + size]^2 for quads; for Loop triangles triangles (corners c[0..2], c[0]
// the right angle) split as Far::PatchMap splits them: 0 at c[0], 1 at c[1], 2 at c[2], 3 the middle one.
class PatchQuadtree {
 public:
  using Params = std::vector<std::pair<std::uint32_t, std::uint32_t>>;  // the face's patches' PatchParam bits
  PatchQuadtree(const SubdivLimit::Chunk& chunk, const Params& patches, int ptex, bool triangle,
                std::vector<shared::SubPatch>& out)
      : chunk_(chunk), patches_(patches), ptex_(ptex), triangle_(triangle), out_(out), first_(out.size()) {}

  // Appends the roots of `subFaces` sub-faces, then their inner nodes.
  void build(int subFaces) {
    for (int k = 0; k < subFaces; ++k) out_.push_back({shared::kSubPatchNode, k, -1, -1, -1, -1, 0, 0});
    for (int k = 0; k < subFaces; ++k) {
      const size_t root = first_ + static_cast<size_t>(k);
      rootDepth_ = -1;
      fill(root, ptex_ + k, {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(0, 1)}, 0);
    }
  }

 private:
  using Region = std::array<glm::dvec2, 3>;  // triangles: corners; quads: origin, origin + (size, 0), unused

  Region child(const Region& r, int q) const {
    if (triangle_) {
      const glm::dvec2 m01 = 0.5 * (r[0] + r[1]), m02 = 0.5 * (r[0] + r[2]), m12 = 0.5 * (r[1] + r[2]);
      const Region children[4] = {{r[0], m01, m02}, {m01, r[1], m12}, {m02, m12, r[2]}, {m12, m02, m01}};
      return children[q];
    }
    const double half = 0.5 * (r[1].x - r[0].x);
    const glm::dvec2 o = r[0] + glm::dvec2(q & 1 ? half : 0.0, q & 2 ? half : 0.0);
    return {o, o + glm::dvec2(half, 0.0), o + glm::dvec2(0.0, half)};
  }

  glm::dvec2 centre(const Region& r) const {
    if (triangle_) return (r[0] + r[1] + r[2]) / 3.0;
    const double size = r[1].x - r[0].x;
    return r[0] + glm::dvec2(0.5 * size);
  }

  // The entry (in the face's list) of the patch Far::PatchMap finds at p, its depth below the sub-face.
  std::pair<int, int> patchAt(int ptex, glm::dvec2 p) {
    const OpenSubdiv::Far::PatchTable::PatchHandle* h = chunk_.map->FindPatch(ptex, p.x, p.y);
    if (h == nullptr) return {-1, 0};
    const OpenSubdiv::Far::PatchParam param = chunk_.table->GetPatchParam(*h);
    for (size_t i = 0; i < patches_.size(); ++i)
      if (patches_[i].first == param.field0 && patches_[i].second == param.field1) {
        const int depth = static_cast<int>(param.GetDepth());
        if (rootDepth_ < 0) rootDepth_ = param.NonQuadRoot() ? 1 : 0;
        return {static_cast<int>(i), depth - rootDepth_};
      }
    return {-1, 0};
  }

  void fill(size_t node, int ptex, const Region& r, int level) {
    for (int q = 0; q < 4; ++q) {
      const Region c = child(r, q);
      const auto [entry, depth] = patchAt(ptex, centre(c));
      int value = entry;
      if (entry >= 0 && depth > level + 1) {
        value = static_cast<int>(patches_.size() + (out_.size() - first_));
        out_.push_back({shared::kSubPatchNode, 0, -1, -1, -1, -1, 0, 0});
        fill(out_.size() - 1, ptex, c, level + 1);
      }
      int* slots[4] = {&out_[node].field0, &out_[node].field1, &out_[node].firstControlPoint,
                       &out_[node].controlPointCount};
      *slots[q] = value;
    }
  }

  const SubdivLimit::Chunk& chunk_;
  const Params& patches_;
  int ptex_;
  bool triangle_;
  std::vector<shared::SubPatch>& out_;
  size_t first_;
  int rootDepth_ = -1;
};

// Which patches of the mesh's chunk tables belong to each face (faces in order, (array, patch) pairs), so
// the encoding reads patches and points straight from the tables instead of copies per patch.
struct FacePatchIndex {
  std::vector<size_t> first;                 // face f's pairs: [first[f], first[f + 1])
  std::vector<std::pair<int, int>> patches;  // (patch array, patch in the array) of the face's chunk table
};

FacePatchIndex indexFacePatches(const SubdivLimit& limit) {
  const size_t numFaces = limit.faceSizes.size();
  std::vector<int> faceOfPtex;
  for (size_t f = 0; f < numFaces; ++f) {
    const int count = limit.subFaceColumns[f] > 0 ? limit.faceSizes[f] : 1;
    for (int k = 0; k < count; ++k) faceOfPtex.push_back(static_cast<int>(f));
  }
  FacePatchIndex out;
  out.first.assign(numFaces + 1, 0);
  auto forEachPatch = [&](auto visit) {
    for (const SubdivLimit::Chunk& chunk : limit.chunks)
      for (int array = 0; array < chunk.table->GetNumPatchArrays(); ++array)
        for (int i = 0; i < chunk.table->GetNumPatches(array); ++i)
          visit(static_cast<size_t>(faceOfPtex[static_cast<size_t>(chunk.table->GetPatchParam(array, i).GetFaceId())]),
                array, i);
  };
  forEachPatch([&](size_t f, int, int) { ++out.first[f + 1]; });
  for (size_t f = 0; f < numFaces; ++f) out.first[f + 1] += out.first[f];
  out.patches.resize(out.first[numFaces]);
  std::vector<size_t> next(out.first.begin(), out.first.end() - 1);
  forEachPatch([&](size_t f, int array, int i) { out.patches[next[f]++] = {array, i}; });
  return out;
}

}  // namespace

std::optional<LimitPatchFace> SubdivFace::limitPatchFace(GpuEncodingCache& cache) const {
  if (!hasLimitSurface()) return std::nullopt;
  using MeshPatches = std::vector<std::vector<LimitPatch>>;
  const MeshPatches& mesh = cache.get<MeshPatches>(meshId(), [this] { return meshLimitPatches(); });
  const std::vector<LimitPatch>& patches = mesh[static_cast<std::size_t>(baseFace())];
  if (patches.empty()) return std::nullopt;
  return LimitPatchFace{faceSize(), subFaceColumns(), &patches};
}

std::vector<std::vector<LimitPatch>> SubdivFace::meshLimitPatches() const {
  const SubdivLimit& limit = *limit_;
  const size_t numFaces = limit.faceSizes.size();
  std::vector<std::vector<LimitPatch>> out(numFaces);
  // Bilinear: no patch tables
  // Ptex faces -> (base face, sub-face).
  std::vector<std::pair<int, int>> ptexFace;
  for (size_t f = 0; f < numFaces; ++f) {
    const int count = limit.subFaceColumns[f] > 0 ? limit.faceSizes[f] : 1;
    for (int k = 0; k < count; ++k) ptexFace.emplace_back(static_cast<int>(f), k);
  }
  for (const SubdivLimit::Chunk& chunk : limit.chunks)
    for (int array = 0; array < chunk.table->GetNumPatchArrays(); ++array)
      for (int i = 0; i < chunk.table->GetNumPatches(array); ++i) {
        const OpenSubdiv::Far::PatchParam param = chunk.table->GetPatchParam(array, i);
        const OpenSubdiv::Far::ConstIndexArray tableCvs = chunk.table->GetPatchVertices(array, i);
        const size_t first = static_cast<size_t>(&tableCvs[0] - chunk.table->GetPatchControlVerticesTable().data());
        const auto [face, subFace] = ptexFace[static_cast<size_t>(param.GetFaceId())];
        if (!(limit.flags[static_cast<size_t>(face)] & SubdivLimit::kHasLimit)) continue;
        LimitPatch patch;
        patch.type = static_cast<int>(chunk.table->GetPatchArrayDescriptor(array).GetType());
        patch.subFace = subFace;
        patch.field0 = param.field0;
        patch.field1 = param.field1;
        for (size_t c = 0; c < static_cast<size_t>(tableCvs.size()); ++c)
          patch.points.push_back(limit.points[static_cast<size_t>(chunk.cvs[first + c])]);
        out[static_cast<size_t>(face)].push_back(std::move(patch));
      }
  return out;
}

int SubdivFace::encodeForGpu(const ParamDomain& d, GpuFaceEncoder& out) const {
  const SubdivLimit& mesh = *limit_;
  const bool whole = d.u0 == 0.0 && d.u1 == 1.0 && d.v0 == 0.0 && d.v1 == 1.0;
  // Regular Catmull-Clark faces convert exactly; the others of a patch table have Gregory end caps or
  // several patches (not one polynomial), so only bilinear quads (no tables) are fitted.
  const bool bezier = whole && (mesh.chunks.empty() ? fitBezierPatch(*this, out.controlPoints)
                                                    : mesh.scheme == SubdivScheme::Catmark && isRegular() &&
                                                          convertRegularPatch(mesh, face_, out.controlPoints));
  if (bezier) {
    encodeBezierPatch(out);
    return shared::kFaceNurbs;
  }
  if (!hasLimitSurface() || mesh.chunks.empty()) return shared::kFaceInterpolated;
  const FacePatchIndex& index = out.cache.get<FacePatchIndex>(&mesh.chunks, [&] { return indexFacePatches(mesh); });
  const size_t f = static_cast<size_t>(face_);
  if (index.first[f] == index.first[f + 1]) return shared::kFaceInterpolated;
  const SubdivLimit::Chunk& chunk = mesh.chunkOf(static_cast<int>(f));
  const OpenSubdiv::Far::PatchTable& table = *chunk.table;
  const PlacedPoints& placed =
      out.cache.get<PlacedPoints>(&mesh.points, [&] { return PlacedPoints(mesh.points.size()); });
  PatchQuadtree::Params params;
  for (size_t k = index.first[f]; k < index.first[f + 1]; ++k) {
    const auto [array, i] = index.patches[k];
    const OpenSubdiv::Far::PatchParam param = table.GetPatchParam(array, i);
    const OpenSubdiv::Far::ConstIndexArray cvs = table.GetPatchVertices(array, i);
    const size_t firstCv = static_cast<size_t>(&cvs[0] - table.GetPatchControlVerticesTable().data());
    shared::SubPatch sp{};
    sp.type = static_cast<int>(table.GetPatchArrayDescriptor(array).GetType());
    sp.subFace = param.GetFaceId() - mesh.firstPtex[f];
    sp.field0 = static_cast<int>(param.field0);
    sp.field1 = static_cast<int>(param.field1);
    sp.firstControlPoint = static_cast<int>(out.patchPoints.size());
    sp.controlPointCount = cvs.size();
    for (size_t c = 0; c < static_cast<size_t>(cvs.size()); ++c)
      out.patchPoints.push_back(placed.at(mesh.points, chunk.cvs[firstCv + c], out.controlPoints));
    out.subPatches.push_back(sp);
    params.emplace_back(param.field0, param.field1);
  }
  const int subFaces = subFaceColumns() > 0 ? faceSize() : 1;
  PatchQuadtree(chunk, params, mesh.firstPtex[f], isTriangle(), out.subPatches).build(subFaces);
  out.patches.patchCount = static_cast<int>(params.size());
  out.patches.faceSize = faceSize();
  out.patches.columns = subFaceColumns();
  return shared::kFacePatches;
}

}  // namespace ab
