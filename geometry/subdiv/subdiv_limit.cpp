// The one patch table of a control mesh (SubdivLimit, subdiv_limit.h): built once per model from Far's
// feature-adaptive refinement, evaluated per (face, s, t) through Far::PatchMap's quadtree and
// Far::PatchTable::EvaluateBasis (positions, first and second derivatives).
#include "geometry/subdiv/internal/subdiv_limit.h"

#include <opensubdiv/bfr/parameterization.h>
#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/ptexIndices.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ab {

namespace osd = OpenSubdiv;

namespace {

// A point as Far::PrimvarRefiner and the local point stencils combine them.
struct FarPoint {
  glm::dvec3 p{0.0};
  void Clear() { p = glm::dvec3(0.0); }
  void AddWithWeight(const FarPoint& src, double w) { p += w * src.p; }
};

// U of Bfr's sub-face tiling, read back from Bfr's parameterization of an n-gon: vertex k of the face sits
// at tile (k % U, k / U), so U is the first vertex whose tile starts a second row.
int tilingColumns(const osd::Bfr::Parameterization& param) {
  if (!param.HasSubFaces()) return 0;
  for (int k = 1; k < param.GetFaceSize(); ++k) {
    double uv[2];
    param.GetVertexCoord(k, uv);
    if (uv[1] > 0.0) return k;
  }
  return param.GetFaceSize();
}

// Which faces have a limit surface (Bfr's answer: holes and, without boundary interpolation, faces on the
// boundary have none), their sub-face tiling and their first ptex face, all from the base level.
void describeFaces(osd::Far::TopologyRefiner& refiner, SubdivLimit& limit) {
  const int numFaces = static_cast<int>(limit.faceSizes.size());
  const osd::Bfr::RefinerSurfaceFactory<> factory(refiner);
  const osd::Far::PtexIndices ptex(refiner);
  limit.flags.assign(static_cast<size_t>(numFaces), 0);
  limit.subFaceColumns.assign(static_cast<size_t>(numFaces), 0);
  limit.firstPtex.resize(static_cast<size_t>(numFaces));
  const osd::Sdc::SchemeType scheme = refiner.GetSchemeType();
  const osd::Far::TopologyLevel& base = refiner.GetLevel(0);
  limit.faceEdges.resize(limit.faceVertices.size());
  for (int f = 0; f < numFaces; ++f) {
    const osd::Far::ConstIndexArray edges = base.GetFaceEdges(f);  // edge k: vertex k to vertex k + 1
    for (int k = 0; k < edges.size(); ++k)
      limit.faceEdges[limit.faceVertexOffset[static_cast<size_t>(f)] + static_cast<size_t>(k)] = edges[k];
  }
  for (int f = 0; f < numFaces; ++f) {
    if (factory.FaceHasLimitSurface(f)) limit.flags[static_cast<size_t>(f)] = SubdivLimit::kHasLimit;
    const osd::Bfr::Parameterization param(scheme, limit.faceSizes[static_cast<size_t>(f)]);
    limit.subFaceColumns[static_cast<size_t>(f)] = static_cast<std::uint8_t>(tilingColumns(param));
    limit.firstPtex[static_cast<size_t>(f)] = ptex.GetFaceId(f);
  }
}

// The options of Bfr's patch trees (Bfr::SurfaceFactory at approximation level kApproxLevel): sharp features
// isolated like smooth ones, infinitely sharp patches, no legacy sharp corners, Gregory end caps, doubles.
osd::Far::PatchTableFactory::Options patchOptions() {
  using Factory = osd::Far::PatchTableFactory;
  Factory::Options options(kApproxLevel);
  options.SetEndCapType(Factory::Options::ENDCAP_GREGORY_BASIS);
  options.SetPatchPrecision<double>();
  options.useInfSharpPatch = true;
  options.useSingleCreasePatch = false;
  options.generateLegacySharpCornerPatches = false;
  options.generateVaryingTables = false;
  return options;
}

// Buffers addChunkPoints keeps from one chunk to the next: the base points at the front of `local` are
// copied once (a chunk's refinement adds its own vertices after them), and `index` is reset where a chunk set it.
struct ChunkScratch {
  std::vector<FarPoint> local;
  std::vector<int> index;
  std::vector<int> touched;
};

// The chunk's control vertices in limit.points: the table's indices count the refinement's vertices of every
// level, then the end caps' local points; base vertices keep their index, the others the chunk uses are
// appended.
void addChunkPoints(const ControlMesh& mesh, const osd::Far::TopologyRefiner& refiner, SubdivLimit::Chunk& chunk,
                    std::vector<glm::dvec3>& points, ChunkScratch& scratch) {
  const osd::Far::PatchTable& table = *chunk.table;
  const int refined = refiner.GetNumVerticesTotal();
  std::vector<FarPoint>& local = scratch.local;
  const size_t base = mesh.points.size();
  if (local.size() < base) {
    local.resize(base);
    for (size_t i = 0; i < base; ++i) local[i].p = mesh.points[i];
  }
  local.resize(static_cast<size_t>(refined + table.GetNumLocalPoints()));
  osd::Far::PrimvarRefinerReal<double> primvars(refiner);
  FarPoint* src = local.data();
  for (int level = 1; level <= refiner.GetMaxLevel(); ++level) {
    FarPoint* dst = src + refiner.GetLevel(level - 1).GetNumVertices();
    primvars.Interpolate(level, src, dst);
    src = dst;
  }
  // PatchTable::ComputeLocalPointValues reads the stencils as float whatever their precision: apply the
  // double table itself.
  if (table.GetNumLocalPoints() > 0) {
    if (!table.LocalPointStencilPrecisionMatchesType<double>())
      throw std::logic_error("OpenSubdiv built single-precision local point stencils");
    table.GetLocalPointStencilTable<double>()->UpdateValues(local.data(), local.data() + refined);
  }
  std::vector<int>& index = scratch.index;
  if (index.size() < local.size()) index.resize(local.size(), -1);
  chunk.cvs = table.GetPatchControlVerticesTable();
  for (int& cv : chunk.cvs) {
    if (static_cast<size_t>(cv) < base) continue;
    int& at = index[static_cast<size_t>(cv)];
    if (at < 0) {
      at = static_cast<int>(points.size());
      scratch.touched.push_back(cv);
      points.push_back(local[static_cast<size_t>(cv)].p);
    }
    cv = at;
  }
  for (int cv : scratch.touched) index[static_cast<size_t>(cv)] = -1;
  scratch.touched.clear();
  const int* first = table.GetPatchControlVerticesTable().data();
  for (int array = 0; array < table.GetNumPatchArrays(); ++array) {
    const bool any = table.GetNumPatches(array) > 0;
    chunk.arrayFirstCv.push_back(any ? static_cast<int>(&table.GetPatchArrayVertices(array)[0] - first) : 0);
    chunk.arrayCvCount.push_back(table.GetPatchArrayDescriptor(array).GetNumControlVertices());
    chunk.arrayRegular.push_back(table.GetPatchArrayDescriptor(array).GetType() == osd::Far::PatchDescriptor::REGULAR);
  }
}

bool isRegularType(osd::Far::PatchDescriptor::Type t) {
  return t == osd::Far::PatchDescriptor::REGULAR || t == osd::Far::PatchDescriptor::LOOP;
}

// A face is regular (one polynomial patch, as Bfr's Surface::IsRegular) when its only patch is a regular
// one at depth 0 and it has no sub-faces.
void markRegularFaces(SubdivLimit& limit) {
  std::vector<int> faceOfPtex;
  for (size_t f = 0; f < limit.faceSizes.size(); ++f)
    if (limit.subFaceColumns[f] == 0) {
      faceOfPtex.resize(static_cast<size_t>(limit.firstPtex[f]) + 1, -1);
      faceOfPtex[static_cast<size_t>(limit.firstPtex[f])] = static_cast<int>(f);
    }
  std::vector<int> patchCount(limit.faceSizes.size(), 0);
  std::vector<bool> regular(limit.faceSizes.size(), false);
  for (const SubdivLimit::Chunk& chunk : limit.chunks) {
    const osd::Far::PatchTable& table = *chunk.table;
    for (int array = 0; array < table.GetNumPatchArrays(); ++array) {
      const bool regularType = isRegularType(table.GetPatchArrayDescriptor(array).GetType());
      for (int i = 0; i < table.GetNumPatches(array); ++i) {
        const osd::Far::PatchParam param = table.GetPatchParam(array, i);
        const size_t ptex = static_cast<size_t>(param.GetFaceId());
        if (ptex >= faceOfPtex.size() || faceOfPtex[ptex] < 0) continue;
        const size_t f = static_cast<size_t>(faceOfPtex[ptex]);
        ++patchCount[f];
        regular[f] = regularType && param.GetDepth() == 0;
      }
    }
  }
  for (size_t f = 0; f < limit.faceSizes.size(); ++f)
    if ((limit.flags[f] & SubdivLimit::kHasLimit) && patchCount[f] == 1 && regular[f])
      limit.flags[f] |= SubdivLimit::kRegular;
}

}  // namespace

SurfaceSample nanSample() {
  const glm::dvec3 n(std::numeric_limits<double>::quiet_NaN());
  return {n, n, n, n, n, n};
}

SurfaceSample evaluateBilinear(const SubdivLimit& limit, int face, const SubFacePoint& at, bool subFaces) {
  const int n = limit.faceSizes[static_cast<size_t>(face)];
  const int* cv = &limit.faceVertices[limit.faceVertexOffset[static_cast<size_t>(face)]];
  auto corner = [&](int k) { return limit.points[static_cast<size_t>(cv[(k % n + n) % n])]; };
  glm::dvec3 q[4];  // at (0,0), (1,0), (1,1), (0,1)
  if (!subFaces) {
    for (int k = 0; k < 4; ++k) q[k] = corner(k);
  } else {
    const int k = at.subFace;
    glm::dvec3 centre(0.0);
    for (int i = 0; i < n; ++i) centre += corner(i);
    q[0] = corner(k);
    q[1] = 0.5 * (corner(k) + corner(k + 1));
    q[2] = centre / static_cast<double>(n);
    q[3] = 0.5 * (corner(k - 1) + corner(k));
  }
  const double a = at.a, b = at.b;
  SurfaceSample r;
  r.p = (1 - a) * (1 - b) * q[0] + a * (1 - b) * q[1] + a * b * q[2] + (1 - a) * b * q[3];
  r.su = ((1 - b) * (q[1] - q[0]) + b * (q[2] - q[3])) * at.da;
  r.sv = ((1 - a) * (q[3] - q[0]) + a * (q[2] - q[1])) * at.db;
  r.suu = r.svv = glm::dvec3(0.0);
  r.suv = (q[0] - q[1] + q[2] - q[3]) * (at.da * at.db);
  return r;
}

void buildLimit(const ControlMesh& mesh, osd::Far::TopologyRefiner& refiner, SubdivLimit& limit) {
  describeFaces(refiner, limit);
  if (limit.scheme == SubdivScheme::Bilinear) {  // adaptive patch tables are Catmark and Loop only
    limit.points = mesh.points;
    for (size_t f = 0; f < limit.faceSizes.size(); ++f)
      if ((limit.flags[f] & SubdivLimit::kHasLimit) && limit.faceSizes[f] == 4) limit.flags[f] |= SubdivLimit::kRegular;
    return;
  }
  const osd::Far::PatchTableFactory::Options options = patchOptions();
  limit.points = mesh.points;
  const int numFaces = static_cast<int>(limit.faceSizes.size());
  std::vector<int> faces;
  ChunkScratch scratch;
  limit.chunkFaces =
      std::max(SubdivLimit::kChunkFaces, (numFaces + SubdivLimit::kMaxChunks - 1) / SubdivLimit::kMaxChunks);
  for (int first = 0; first < numFaces; first += limit.chunkFaces) {
    faces.clear();
    for (int f = first; f < std::min(numFaces, first + limit.chunkFaces); ++f) faces.push_back(f);
    const osd::Far::ConstIndexArray selected(faces.data(), static_cast<int>(faces.size()));
    refiner.RefineAdaptive(options.GetRefineAdaptiveOptions(), selected);
    SubdivLimit::Chunk chunk;
    chunk.table.reset(osd::Far::PatchTableFactory::Create(refiner, options, selected));
    addChunkPoints(mesh, refiner, chunk, limit.points, scratch);
    chunk.map = std::make_unique<const osd::Far::PatchMap>(*chunk.table);
    limit.chunks.push_back(std::move(chunk));
    refiner.Unrefine();
  }
  limit.points.shrink_to_fit();
  markRegularFaces(limit);
}

bool locateSubFace(int faceSize, int columns, double s, double t, SubFacePoint& out) {
  const int rows = (faceSize + columns - 1) / columns;
  const int i = std::clamp(static_cast<int>(std::floor(s * columns)), 0, columns - 1);
  const int j = std::clamp(static_cast<int>(std::floor(t * rows)), 0, rows - 1);
  out.subFace = j * columns + i;
  out.da = columns;
  out.db = rows;
  out.a = s * columns - i;
  out.b = t * rows - j;
  return out.subFace < faceSize;
}

bool locateLimit(const SubdivLimit& limit, int face, double s, double t, LimitLocation& out) {
  const size_t f = static_cast<size_t>(face);
  if (!(limit.flags[f] & SubdivLimit::kHasLimit) || !std::isfinite(s) || !std::isfinite(t)) return false;
  const int n = limit.faceSizes[f], columns = limit.subFaceColumns[f];
  out.triangle = n == 3 && limit.scheme == SubdivScheme::Loop;
  out.subFaces = columns > 0;
  out.at = {0, s, t, 1.0, 1.0};
  if (out.triangle) {
    if (s < -kParamTol || t < -kParamTol || s + t > 1.0 + kParamTol) return false;
  } else if (columns > 0 && !locateSubFace(n, columns, s, t, out.at)) {
    return false;
  }
  out.ptex = limit.firstPtex[f] + out.at.subFace;
  return true;
}

namespace {

// The uniform cubic B-spline basis at t and, with kDerivatives, its first and second derivatives, w[order][k],
// with the phantom point of a boundary folded in (OpenSubdiv's boundary mask: the point beyond the edge is
// 2 P1 - P2, so its weight goes to its two neighbours: w1 += 2 w0, w2 -= w0, w0 = 0; or the mirror image at
// the far end). w[0] is the same with or without the derivatives.
template <bool kDerivatives>
void bsplineBasis(double t, bool lowBoundary, bool highBoundary, double w[3][4]) {
  constexpr double kSixth = 1.0 / 6.0;
  const double t2 = t * t, t3 = t2 * t, c = 1.0 - t;
  w[0][0] = c * c * c * kSixth;
  w[0][1] = (3.0 * t3 - 6.0 * t2 + 4.0) * kSixth;
  w[0][2] = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) * kSixth;
  w[0][3] = t3 * kSixth;
  if constexpr (kDerivatives) {
    w[1][0] = -0.5 * c * c;
    w[1][1] = 1.5 * t2 - 2.0 * t;
    w[1][2] = -1.5 * t2 + t + 0.5;
    w[1][3] = 0.5 * t2;
    w[2][0] = c;
    w[2][1] = 3.0 * t - 2.0;
    w[2][2] = 1.0 - 3.0 * t;
    w[2][3] = t;
  }
  for (int order = 0; order < (kDerivatives ? 3 : 1); ++order) {
    double* x = w[order];
    if (lowBoundary) x[1] += 2.0 * x[0], x[2] -= x[0], x[0] = 0.0;
    if (highBoundary) x[2] += 2.0 * x[3], x[1] -= x[3], x[3] = 0.0;
  }
}

// A regular (B-spline) patch as a tensor product: each of the 4 control rows combined along u with the basis
// and its two derivatives, then the rows along v, 216 multiply-adds instead of the 96 weights and 288
// multiply-adds of EvaluateBasis and a sum over its weights (the same polynomial, to rounding). Without
// derivatives, P alone by the same operations (so bit for bit the P with them).
template <bool kDerivatives>
SurfaceSample bsplinePatch(const SubdivLimit& limit, const int* cvs, const osd::Far::PatchParam& param,
                           const SubFacePoint& at) {
  // (a,b) in the patch's own [0,1]^2 (PatchParam::Normalize) and the ptex units per patch unit.
  const double fracInv = 1.0 / static_cast<double>(param.GetParamFraction());
  const double u = at.a * fracInv - param.GetU(), v = at.b * fracInv - param.GetV();
  const int boundary = param.GetBoundary();  // bit 0: v = 0 edge, 1: u = 1, 2: v = 1, 3: u = 0
  double su[3][4], sv[3][4];
  bsplineBasis<kDerivatives>(u, boundary & 8, boundary & 2, su);
  bsplineBasis<kDerivatives>(v, boundary & 1, boundary & 4, sv);
  glm::dvec3 row[4][3];
  for (int i = 0; i < 4; ++i) {
    glm::dvec3 r0(0.0), r1(0.0), r2(0.0);
    for (int j = 0; j < 4; ++j) {
      const glm::dvec3& x = limit.points[static_cast<size_t>(cvs[4 * i + j])];
      r0 += su[0][j] * x;
      if constexpr (kDerivatives) r1 += su[1][j] * x, r2 += su[2][j] * x;
    }
    row[i][0] = r0, row[i][1] = r1, row[i][2] = r2;
  }
  glm::dvec3 d[6] = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0),
                     glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
  for (int i = 0; i < 4; ++i) {
    d[0] += sv[0][i] * row[i][0];
    if constexpr (!kDerivatives) continue;
    d[1] += sv[0][i] * row[i][1];
    d[2] += sv[1][i] * row[i][0];
    d[3] += sv[0][i] * row[i][2];
    d[4] += sv[1][i] * row[i][1];
    d[5] += sv[2][i] * row[i][0];
  }
  const double du = fracInv * at.da, dv = fracInv * at.db;
  return {d[0], d[1] * du, d[2] * dv, d[3] * (du * du), d[4] * (du * dv), d[5] * (dv * dv)};
}

// bsplinePatch<true> on the tensor grid us x vs of one patch: the rows along u of each us[a] once (shared by
// every vs[b]), then per point the same sums along v as bsplinePatch, so out[a + b * us.size()] is
// bsplinePatch's value bit for bit.
void bsplinePatchGrid(const SubdivLimit& limit, const int* cvs, const osd::Far::PatchParam& param,
                      std::span<const double> us, std::span<const double> vs, std::span<SurfaceSample> out) {
  const double fracInv = 1.0 / static_cast<double>(param.GetParamFraction());
  const int boundary = param.GetBoundary();
  glm::dvec3 x[16];
  for (int k = 0; k < 16; ++k) x[k] = limit.points[static_cast<size_t>(cvs[k])];
  thread_local std::vector<std::array<glm::dvec3, 12>> rows;  // per us[a]: row[i][order] at 3 i + order
  rows.resize(us.size());
  for (size_t a = 0; a < us.size(); ++a) {
    double su[3][4];
    bsplineBasis<true>(us[a] * fracInv - param.GetU(), boundary & 8, boundary & 2, su);
    for (int i = 0; i < 4; ++i) {
      glm::dvec3 r0(0.0), r1(0.0), r2(0.0);
      for (int j = 0; j < 4; ++j) {
        const glm::dvec3& p = x[4 * i + j];
        r0 += su[0][j] * p;
        r1 += su[1][j] * p, r2 += su[2][j] * p;
      }
      rows[a][3 * i] = r0, rows[a][3 * i + 1] = r1, rows[a][3 * i + 2] = r2;
    }
  }
  const double du = fracInv, dv = fracInv;
  for (size_t b = 0; b < vs.size(); ++b) {
    double sv[3][4];
    bsplineBasis<true>(vs[b] * fracInv - param.GetV(), boundary & 1, boundary & 4, sv);
    for (size_t a = 0; a < us.size(); ++a) {
      const std::array<glm::dvec3, 12>& row = rows[a];
      glm::dvec3 d[6] = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0),
                         glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
      for (int i = 0; i < 4; ++i) {
        d[0] += sv[0][i] * row[3 * i];
        d[1] += sv[0][i] * row[3 * i + 1];
        d[2] += sv[1][i] * row[3 * i];
        d[3] += sv[0][i] * row[3 * i + 2];
        d[4] += sv[1][i] * row[3 * i + 1];
        d[5] += sv[2][i] * row[3 * i];
      }
      out[a + b * us.size()] = {d[0], d[1] * du, d[2] * dv, d[3] * (du * du), d[4] * (du * dv), d[5] * (dv * dv)};
    }
  }
}

// The patch holding (s,t) of face f: false off the surface; chunk null for Bilinear meshes (no patch
// tables), handle null where the patch map has no patch. The patch is found at the point clamped into the
// ptex face (the basis itself extends polynomially a rounding error beyond it).
struct LimitPatchAt {
  LimitLocation where;
  const SubdivLimit::Chunk* chunk = nullptr;
  const osd::Far::PatchTable::PatchHandle* handle = nullptr;
};
bool findLimitPatch(const SubdivLimit& limit, int face, double s, double t, LimitPatchAt& out) {
  if (!locateLimit(limit, face, s, t, out.where)) return false;
  if (limit.chunks.empty()) return true;
  out.chunk = &limit.chunkOf(face);
  out.handle = out.chunk->map->FindPatch(out.where.ptex, std::clamp(out.where.at.a, 0.0, 1.0),
                                         std::clamp(out.where.at.b, 0.0, 1.0));
  return true;
}

}  // namespace

SurfaceSample evaluateBSplinePatch(const SubdivLimit& limit, const int* cvs, const osd::Far::PatchParam& param,
                                   const SubFacePoint& at) {
  return bsplinePatch<true>(limit, cvs, param, at);
}

glm::dvec3 bsplinePatchPosition(const SubdivLimit& limit, const int* cvs, const osd::Far::PatchParam& param,
                                const SubFacePoint& at) {
  return bsplinePatch<false>(limit, cvs, param, at).p;
}

SurfaceSample evaluatePatch(const SubdivLimit& limit, const SubdivLimit::Chunk& chunk,
                            const osd::Far::PatchTable::PatchHandle& handle, const LimitLocation& where) {
  const SubFacePoint& at = where.at;
  // The patch's control vertices (handle.vertIndex: its first in its array's, so in chunk.cvs).
  const size_t array = static_cast<size_t>(handle.arrayIndex);
  const int count = chunk.arrayCvCount[array];
  const int* cvs = &chunk.cvs[static_cast<size_t>(chunk.arrayFirstCv[array] + handle.vertIndex)];
  if (chunk.arrayRegular[array]) return evaluateBSplinePatch(limit, cvs, chunk.table->GetPatchParam(handle), at);
  double w[6][20];
  chunk.table->EvaluateBasis(handle, at.a, at.b, w[0], w[1], w[2], w[3], w[4], w[5]);
  glm::dvec3 d[6] = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0),
                     glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
  for (int c = 0; c < count; ++c) {
    const glm::dvec3& x = limit.points[static_cast<size_t>(cvs[c])];
    for (int k = 0; k < 6; ++k) d[k] += w[k][c] * x;
  }
  // OpenSubdiv 3.5 scales the second derivatives of rotated (middle) sub-triangles of a Loop face by -f^2
  // instead of f^2 (Far::internal::EvaluatePatchBasis applies the rotation sign to d2Scale twice over
  // through d1Scale): P, Du, Dv are right, Duu, Duv, Dvv come back negated.
  // It also scales derivatives by 2^depth, depth counted from the base face: below an n-gon's split the
  // ptex face is half of that, so derivatives per ptex unit take the patch's parameter fraction instead.
  const osd::Far::PatchParam param = chunk.table->GetPatchParam(handle);
  const double first = 1.0 / (param.GetParamFraction() * static_cast<double>(1 << param.GetDepth()));
  const double second = (where.triangle && param.IsTriangleRotated() ? -1.0 : 1.0) * first * first;
  SurfaceSample r;
  r.p = d[0];
  r.su = d[1] * (first * at.da);
  r.sv = d[2] * (first * at.db);
  r.suu = d[3] * (second * at.da * at.da);
  r.suv = d[4] * (second * at.da * at.db);
  r.svv = d[5] * (second * at.db * at.db);
  return r;
}

SurfaceSample evaluateLimit(const SubdivLimit& limit, int face, double s, double t) {
  LimitPatchAt at;
  if (!findLimitPatch(limit, face, s, t, at)) return nanSample();
  if (at.chunk == nullptr) return evaluateBilinear(limit, face, at.where.at, at.where.subFaces);
  return at.handle == nullptr ? nanSample() : evaluatePatch(limit, *at.chunk, *at.handle, at.where);
}

glm::dvec3 limitPosition(const SubdivLimit& limit, int face, double s, double t) {
  LimitPatchAt at;
  if (!findLimitPatch(limit, face, s, t, at) || (at.chunk != nullptr && at.handle == nullptr)) return nanSample().p;
  if (at.chunk == nullptr) return evaluateBilinear(limit, face, at.where.at, at.where.subFaces).p;
  const SubdivLimit::Chunk& chunk = *at.chunk;
  const size_t array = static_cast<size_t>(at.handle->arrayIndex);
  if (!chunk.arrayRegular[array]) return evaluatePatch(limit, chunk, *at.handle, at.where).p;
  const int* cvs = &chunk.cvs[static_cast<size_t>(chunk.arrayFirstCv[array] + at.handle->vertIndex)];
  return bsplinePatch<false>(limit, cvs, chunk.table->GetPatchParam(*at.handle), at.where.at).p;
}

bool regularFacePatch(const SubdivLimit& limit, int face, RegularPatch& out) {
  const size_t f = static_cast<size_t>(face);
  if (limit.chunks.empty() || !(limit.flags[f] & SubdivLimit::kRegular) || limit.subFaceColumns[f] != 0) return false;
  const SubdivLimit::Chunk& chunk = limit.chunkOf(face);
  // A regular face is one patch at depth 0: the one FindPatch gives for every (s,t) in [0,1]^2.
  const osd::Far::PatchTable::PatchHandle* h = chunk.map->FindPatch(limit.firstPtex[f], 0.5, 0.5);
  if (h == nullptr) return false;
  const size_t array = static_cast<size_t>(h->arrayIndex);
  out.param = chunk.table->GetPatchParam(*h);
  out.type = chunk.table->GetPatchArrayDescriptor(h->arrayIndex).GetType();
  out.cvs = &chunk.cvs[static_cast<size_t>(chunk.arrayFirstCv[array] + h->vertIndex)];
  out.count = chunk.arrayCvCount[array];
  return isRegularType(out.type) && out.param.GetDepth() == 0;
}

bool regularPatchHull(const SubdivLimit& limit, int face, glm::dvec3& lo, glm::dvec3& hi) {
  RegularPatch patch;
  if (!regularFacePatch(limit, face, patch) || patch.param.GetBoundary() != 0) return false;
  lo = hi = limit.points[static_cast<size_t>(patch.cvs[0])];
  for (int c = 1; c < patch.count; ++c) {
    lo = glm::min(lo, limit.points[static_cast<size_t>(patch.cvs[c])]);
    hi = glm::max(hi, limit.points[static_cast<size_t>(patch.cvs[c])]);
  }
  return true;
}

bool evaluateRegularGrid(const SubdivLimit& limit, int face, std::span<const double> us, std::span<const double> vs,
                         std::span<SurfaceSample> out) {
  if (limit.scheme != SubdivScheme::Catmark || us.empty() || vs.empty()) return false;
  for (double x : us)
    if (!(x >= 0.0 && x <= 1.0)) return false;
  for (double x : vs)
    if (!(x >= 0.0 && x <= 1.0)) return false;
  RegularPatch patch;
  if (!regularFacePatch(limit, face, patch) || patch.type != osd::Far::PatchDescriptor::REGULAR) return false;
  bsplinePatchGrid(limit, patch.cvs, patch.param, us, vs, out);
  return true;
}

}  // namespace ab
