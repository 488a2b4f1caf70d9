#include "geometry/subdiv/subdiv_surface.h"

#include "base/input_error.h"
#include "geometry/subdiv/control_mesh_edges.h"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/far/error.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace ab {

namespace osd = OpenSubdiv;
using BfrSurface = osd::Bfr::Surface<double>;

// Everything evaluation needs, prepared once for all faces: Bfr surfaces hold topology only (control
// point indices, irregular patch trees); the patch points of each face sit in one flat xyz array.
struct SubdivLimit {
  SubdivScheme scheme = SubdivScheme::Catmark;
  std::vector<BfrSurface> surfaces;  // one per base face; invalid where there is no limit surface
  std::vector<size_t> patchOffset;   // first double of face f's patch points in patchPoints
  std::vector<double> patchPoints;
  std::vector<int> faceSizes;
  std::vector<size_t> faceVertexOffset;  // first entry of face f in faceVertices
  std::vector<int> faceVertices;         // base-mesh vertex indices, as in ControlMesh
  std::vector<int> subFaceColumns;       // U of the sub-face tiling (0 for faces without sub-faces)
  ControlMesh mesh;                      // the input, for OpenSubdiv's patch table (meshLimitPatches)
};

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Slack for (s,t) printed with %.17g on a domain edge or triangle diagonal.
constexpr double kParamTol = 1e-12;
// Bfr represents an irregular face as a tree of regular patches refined towards its irregular features,
// closed by Gregory patches at the deepest level; those are an approximation (at Bfr's default level 2,
// P is off by up to 1e-2 of the face size over a quarter of the face and derivatives disagree with P by
// several percent). Level 6 confines them to corners of 1/64 of the face's parameter extent (elsewhere
// P matches level 10 to 2e-16). Deeper levels cost little here, but they expose the true, unbounded
// second derivatives next to extraordinary vertices, which makes curvature-driven tessellation explode.
constexpr int kApproxLevel = 6;
// Step for the sign check of fixLoopSecondDerivativeSign, in Bfr's (u,v).
constexpr double kSignProbeStep = 1e-5;

SurfaceSample nanSample() {
  const glm::dvec3 n(kNaN);
  return {n, n, n, n, n, n};
}

// OpenSubdiv reports problems through process-wide callbacks whose default prints to stdout (which
// belongs to the CLI's records). Route them into a per-thread buffer that buildSubdivModel turns into
// the exception message.
thread_local std::string tOsdMessages;

void collectOsdError(osd::Far::ErrorType, const char* message) {
  if (!tOsdMessages.empty()) tOsdMessages += "; ";
  tOsdMessages += message;
}

void collectOsdWarning(const char* message) { collectOsdError(osd::Far::FAR_NO_ERROR, message); }

osd::Sdc::SchemeType sdcScheme(SubdivScheme s) {
  switch (s) {
    case SubdivScheme::Loop:
      return osd::Sdc::SCHEME_LOOP;
    case SubdivScheme::Bilinear:
      return osd::Sdc::SCHEME_BILINEAR;
    case SubdivScheme::Catmark:
      break;
  }
  return osd::Sdc::SCHEME_CATMARK;
}

[[noreturn]] void bad(const std::string& what) { throw GeometryError("control mesh: " + what); }

// Checks what OpenSubdiv would either reject with a terse message or accept and then misbehave on.
void validate(const ControlMesh& mesh, SubdivScheme scheme) {
  if (mesh.points.empty()) bad("no vertices");
  if (mesh.faceSizes.empty()) bad("no faces");
  const int nv = static_cast<int>(mesh.points.size());
  for (int i = 0; i < nv; ++i) {
    const glm::dvec3& p = mesh.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      bad("vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  size_t first = 0;
  for (size_t f = 0; f < mesh.faceSizes.size(); ++f) {
    const int n = mesh.faceSizes[f];
    const std::string face = "face " + std::to_string(f);
    if (n < 3) bad(face + " has " + std::to_string(n) + " vertices (at least 3 needed)");
    if (first + n > mesh.faceVertices.size()) bad("face sizes add up to more vertex indices than given");
    if (scheme == SubdivScheme::Loop && n != 3)
      bad(face + " has " + std::to_string(n) + " vertices: the Loop scheme needs an all-triangle mesh");
    for (int k = 0; k < n; ++k) {
      const int v = mesh.faceVertices[first + k];
      if (v < 0 || v >= nv)
        bad(face + " uses vertex index " + std::to_string(v) + ", out of range 0.." + std::to_string(nv - 1));
      if (v == mesh.faceVertices[first + (k + 1) % n]) bad(face + " repeats vertex " + std::to_string(v));
    }
    first += n;
  }
  if (first != mesh.faceVertices.size()) bad("more vertex indices than the face sizes add up to");
  if (mesh.creaseEdges.size() != 2 * mesh.creaseSharpness.size())
    bad("crease edges need two vertex indices and one sharpness each");
  if (mesh.cornerVertices.size() != mesh.cornerSharpness.size()) bad("corners need one sharpness each");
  for (size_t c = 0; c < mesh.cornerVertices.size(); ++c) {
    const int v = mesh.cornerVertices[c];
    if (v < 0 || v >= nv)
      bad("corner " + std::to_string(c) + " uses vertex index " + std::to_string(v) + ", out of range 0.." +
          std::to_string(nv - 1));
    if (!(mesh.cornerSharpness[c] >= 0.0f)) bad("corner " + std::to_string(c) + " has a negative sharpness");
  }
  const int nf = static_cast<int>(mesh.faceSizes.size());
  for (int h : mesh.holeFaces)
    if (h < 0 || h >= nf) bad("hole face index " + std::to_string(h) + " out of range 0.." + std::to_string(nf - 1));
  if (mesh.creaseEdges.empty()) return;
  const std::set<std::pair<int, int>> edges = controlMeshEdges(mesh);
  for (size_t e = 0; e < mesh.creaseSharpness.size(); ++e) {
    int a = mesh.creaseEdges[2 * e], b = mesh.creaseEdges[2 * e + 1];
    if (!edges.count({std::min(a, b), std::max(a, b)}))
      bad("crease " + std::to_string(e) + " (" + std::to_string(a) + ", " + std::to_string(b) +
          ") is not an edge of the mesh");
    if (!(mesh.creaseSharpness[e] >= 0.0f)) bad("crease " + std::to_string(e) + " has a negative sharpness");
  }
}

std::unique_ptr<osd::Far::TopologyRefiner> createRefiner(const ControlMesh& mesh, SubdivScheme scheme) {
  osd::Far::TopologyDescriptor desc;
  desc.numVertices = static_cast<int>(mesh.points.size());
  desc.numFaces = static_cast<int>(mesh.faceSizes.size());
  desc.numVertsPerFace = mesh.faceSizes.data();
  desc.vertIndicesPerFace = mesh.faceVertices.data();
  desc.numCreases = static_cast<int>(mesh.creaseSharpness.size());
  desc.creaseVertexIndexPairs = mesh.creaseEdges.data();
  desc.creaseWeights = mesh.creaseSharpness.data();
  desc.numCorners = static_cast<int>(mesh.cornerVertices.size());
  desc.cornerVertexIndices = mesh.cornerVertices.data();
  desc.cornerWeights = mesh.cornerSharpness.data();
  desc.numHoles = static_cast<int>(mesh.holeFaces.size());
  desc.holeIndices = mesh.holeFaces.data();

  using SdcOptions = osd::Sdc::Options;
  SdcOptions sdcOptions;
  sdcOptions.SetVtxBoundaryInterpolation(mesh.boundary == BoundaryInterpolation::None ? SdcOptions::VTX_BOUNDARY_NONE
                                         : mesh.boundary == BoundaryInterpolation::EdgeOnly
                                             ? SdcOptions::VTX_BOUNDARY_EDGE_ONLY
                                             : SdcOptions::VTX_BOUNDARY_EDGE_AND_CORNER);

  using Factory = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;
  tOsdMessages.clear();
  osd::Far::SetErrorCallback(collectOsdError);
  osd::Far::SetWarningCallback(collectOsdWarning);
  std::unique_ptr<osd::Far::TopologyRefiner> refiner(
      Factory::Create(desc, Factory::Options(sdcScheme(scheme), sdcOptions)));
  if (!refiner) bad("OpenSubdiv rejected the topology" + (tOsdMessages.empty() ? "" : ": " + tOsdMessages));
  return refiner;
}

// U of Bfr's sub-face tiling, read back from Bfr itself: vertex k of the face sits at tile
// (k % U, k / U), so U is the first vertex whose tile starts a second row.
int subFaceColumns(const osd::Bfr::Parameterization& param) {
  if (!param.HasSubFaces()) return 0;
  for (int k = 1; k < param.GetFaceSize(); ++k) {
    double uv[2];
    param.GetVertexCoord(k, uv);
    if (uv[1] > 0.0) return k;
  }
  return param.GetFaceSize();
}

double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// OpenSubdiv 3.5 scales the second derivatives of rotated (middle) sub-triangles in a Loop patch tree by
// -f^2 instead of f^2 (Far::internal::EvaluatePatchBasis applies the rotation sign to d2Scale twice over
// through d1Scale), so inside those sub-patches Duu, Duv, Dvv come back negated while P, Du, Dv are right.
// Which sub-patch holds (u,v) is internal to Bfr, so the sign is decided against central differences of
// the (correct) first derivatives: the surface is C2 there (rotated leaves never touch an extraordinary
// vertex), so the differences agree with the true second derivatives to O(h^2).
void fixLoopSecondDerivativeSign(const BfrSurface& surface, const double uv[2], const double* patch, double duu[3],
                                 double duv[3], double dvv[3]) {
  const BfrSurface::PointDescriptor xyz(3);
  const double h = kSignProbeStep;
  double p[3], du[4][3], dv[4][3];
  const double probes[4][2] = {{uv[0] + h, uv[1]}, {uv[0] - h, uv[1]}, {uv[0], uv[1] + h}, {uv[0], uv[1] - h}};
  for (int k = 0; k < 4; ++k) surface.Evaluate(probes[k], patch, xyz, p, du[k], dv[k]);
  double fuu[3], fuv[3], fvv[3];
  for (int c = 0; c < 3; ++c) {
    fuu[c] = (du[0][c] - du[1][c]) / (2 * h);
    fuv[c] = (dv[0][c] - dv[1][c] + du[2][c] - du[3][c]) / (4 * h);
    fvv[c] = (dv[2][c] - dv[3][c]) / (2 * h);
  }
  if (dot3(duu, fuu) + dot3(duv, fuv) + dot3(dvv, fvv) >= 0) return;
  for (int c = 0; c < 3; ++c) {
    duu[c] = -duu[c];
    duv[c] = -duv[c];
    dvv[c] = -dvv[c];
  }
}

}  // namespace

std::set<std::pair<int, int>> controlMeshEdges(const ControlMesh& mesh) {
  std::set<std::pair<int, int>> edges;
  size_t first = 0;
  for (int n : mesh.faceSizes) {
    for (int k = 0; k < n; ++k) {
      const int a = mesh.faceVertices[first + k], b = mesh.faceVertices[first + (k + 1) % n];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
    first += n;
  }
  return edges;
}

SubdivScheme defaultScheme(const ControlMesh& mesh) {
  const bool allTriangles = !mesh.faceSizes.empty() &&
                            std::all_of(mesh.faceSizes.begin(), mesh.faceSizes.end(), [](int n) { return n == 3; });
  return allTriangles ? SubdivScheme::Loop : SubdivScheme::Catmark;
}

const char* schemeName(SubdivScheme s) {
  switch (s) {
    case SubdivScheme::Loop:
      return "loop";
    case SubdivScheme::Bilinear:
      return "bilinear";
    case SubdivScheme::Catmark:
      break;
  }
  return "catmark";
}

SurfaceModel buildSubdivModel(const ControlMesh& mesh, SubdivScheme scheme) {
  validate(mesh, scheme);
  std::unique_ptr<osd::Far::TopologyRefiner> refiner = createRefiner(mesh, scheme);

  auto limit = std::make_shared<SubdivLimit>();
  limit->scheme = scheme;
  const int numFaces = static_cast<int>(mesh.faceSizes.size());
  limit->surfaces.resize(numFaces);
  limit->patchOffset.assign(numFaces, 0);
  limit->faceSizes = mesh.faceSizes;
  limit->faceVertices = mesh.faceVertices;
  limit->faceVertexOffset.reserve(mesh.faceSizes.size());
  for (size_t f = 0, offset = 0; f < mesh.faceSizes.size(); offset += static_cast<size_t>(mesh.faceSizes[f++]))
    limit->faceVertexOffset.push_back(offset);
  limit->subFaceColumns.assign(numFaces, 0);
  limit->mesh = mesh;

  // Surfaces keep what they need (irregular patches are shared pointers), so the factory and the refiner
  // can go once every face is prepared; that also keeps evaluation free of any lazy, mutable state.
  osd::Bfr::SurfaceFactory::Options factoryOptions;
  factoryOptions.SetApproxLevelSmooth(kApproxLevel).SetApproxLevelSharp(kApproxLevel);
  osd::Bfr::RefinerSurfaceFactory<> factory(*refiner, factoryOptions);
  const BfrSurface::PointDescriptor xyz(3);
  const double* meshPoints = &mesh.points[0].x;
  static_assert(sizeof(glm::dvec3) == 3 * sizeof(double), "points are read as a flat xyz array");
  size_t total = 0;
  for (int f = 0; f < numFaces; ++f) {
    BfrSurface& s = limit->surfaces[f];
    if (!factory.InitVertexSurface(f, &s)) continue;
    limit->patchOffset[f] = total;
    total += 3 * static_cast<size_t>(s.GetNumPatchPoints());
    limit->subFaceColumns[f] = subFaceColumns(s.GetParameterization());
  }
  limit->patchPoints.resize(total);
  for (int f = 0; f < numFaces; ++f) {
    const BfrSurface& s = limit->surfaces[f];
    if (s.IsValid()) s.PreparePatchPoints(meshPoints, xyz, &limit->patchPoints[limit->patchOffset[f]], xyz);
  }

  SurfaceModel model;
  model.faces.reserve(numFaces);
  for (int f = 0; f < numFaces; ++f) model.addFace(std::make_shared<SubdivFace>(limit, f));
  return model;
}

SubdivFace::SubdivFace(std::shared_ptr<const SubdivLimit> limit, int face) : limit_(std::move(limit)), face_(face) {}

std::string SubdivFace::kind() const { return schemeName(limit_->scheme); }

int SubdivFace::faceSize() const { return limit_->faceSizes[face_]; }

bool SubdivFace::isTriangle() const { return faceSize() == 3 && limit_->scheme == SubdivScheme::Loop; }

int SubdivFace::cornerVertex(int k) const {
  return limit_->faceVertices[limit_->faceVertexOffset[static_cast<size_t>(face_)] + static_cast<size_t>(k)];
}

const void* SubdivFace::meshId() const { return limit_.get(); }

SpanLayout SubdivFace::spanLayout() const {
  SpanLayout out{{0.0, 1.0}, {0.0, 1.0}, false};
  // The tiling Bfr reported for this face (subFaceColumns, read back from Bfr when the model was built).
  const int n = faceSize(), cols = limit_->subFaceColumns[face_];
  if (cols <= 0) return out;
  const int rows = (n + cols - 1) / cols;
  out.breaksU.clear();
  out.breaksV.clear();
  for (int i = 0; i <= cols; ++i) out.breaksU.push_back(static_cast<double>(i) / cols);
  for (int j = 0; j <= rows; ++j) out.breaksV.push_back(static_cast<double>(j) / rows);
  out.seams = true;
  return out;
}

ControlFace SubdivFace::controlFace() const {
  ControlFace out{meshId(), {}};
  for (int k = 0; k < faceSize(); ++k) out.corners.push_back(cornerVertex(k));
  return out;
}

bool SubdivFace::hasLimitSurface() const { return limit_->surfaces[face_].IsValid(); }

bool SubdivFace::isRegular() const { return hasLimitSurface() && limit_->surfaces[face_].IsRegular(); }

bool SubdivFace::coversParameter(double s, double t) const {
  const BfrSurface& surface = limit_->surfaces[face_];
  if (!surface.IsValid()) return true;  // no tiles to miss: the whole face is "no data"
  const osd::Bfr::Parameterization param = surface.GetParameterization();
  if (param.GetType() == osd::Bfr::Parameterization::TRI) return s + t <= 1.0 + kParamTol;
  if (!param.HasSubFaces()) return true;
  const int n = param.GetFaceSize(), cols = limit_->subFaceColumns[face_], rows = (n + cols - 1) / cols;
  const int i = std::clamp(static_cast<int>(std::floor(s * cols)), 0, cols - 1);
  const int j = std::clamp(static_cast<int>(std::floor(t * rows)), 0, rows - 1);
  return j * cols + i < n;
}

std::vector<ParamSegment> SubdivFace::boundarySegments(const ParamDomain& inUse) const {
  if (!hasLimitSurface()) return {};
  if (isTriangle()) return {{0, 0, 1, 0}, {1, 0, 0, 1}, {0, 1, 0, 0}};
  const osd::Bfr::Parameterization param = limit_->surfaces[face_].GetParameterization();
  if (!param.HasSubFaces()) return Surface::boundarySegments(inUse);
  const int n = param.GetFaceSize(), cols = limit_->subFaceColumns[face_], rows = (n + cols - 1) / cols;
  std::vector<ParamSegment> out;
  for (int k = 0; k < n; ++k) {
    const double s0 = double(k % cols) / cols, t0 = double(k / cols) / rows;
    const double s1 = double(k % cols + 1) / cols, t1 = double(k / cols + 1) / rows;
    out.push_back({s0, t0, s1, t0});  // ck -> midpoint of edge k (tile edge b = 0)
    out.push_back({s0, t1, s0, t0});  // midpoint of edge k-1 -> ck (tile edge a = 0)
  }
  return out;
}

int SubdivFace::subFaceColumns() const { return limit_->subFaceColumns[face_]; }

namespace {

// A point as Far::PrimvarRefiner and PatchTable::ComputeLocalPointValues combine them.
struct FarPoint {
  glm::dvec3 p{0.0};
  void Clear() { p = glm::dvec3(0.0); }
  void AddWithWeight(const FarPoint& src, double w) { p += w * src.p; }
};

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
  const ControlMesh& mesh = limit_->mesh;
  const int numFaces = static_cast<int>(mesh.faceSizes.size());
  std::vector<std::vector<LimitPatch>> out(static_cast<size_t>(numFaces));
  if (limit_->scheme == SubdivScheme::Bilinear) return out;  // adaptive patch tables are Catmark and Loop only
  std::unique_ptr<osd::Far::TopologyRefiner> refiner = createRefiner(mesh, limit_->scheme);
  // The options of Bfr's patch trees (Bfr::SurfaceFactory at approximation level kApproxLevel): sharp
  // features isolated like smooth ones, infinitely sharp patches, no legacy sharp corners.
  using Factory = osd::Far::PatchTableFactory;
  Factory::Options options(kApproxLevel);
  options.SetEndCapType(Factory::Options::ENDCAP_GREGORY_BASIS);
  options.SetPatchPrecision<double>();
  options.useInfSharpPatch = true;
  options.useSingleCreasePatch = false;
  options.generateLegacySharpCornerPatches = false;
  options.generateVaryingTables = false;
  refiner->RefineAdaptive(options.GetRefineAdaptiveOptions());
  std::unique_ptr<const osd::Far::PatchTable> table(Factory::Create(*refiner, options));

  // Refined vertices of every level, then the end caps' local points.
  const int refined = refiner->GetNumVerticesTotal();
  std::vector<FarPoint> points(static_cast<size_t>(refined + table->GetNumLocalPoints()));
  for (size_t i = 0; i < mesh.points.size(); ++i) points[i].p = mesh.points[i];
  osd::Far::PrimvarRefinerReal<double> primvars(*refiner);
  FarPoint* src = points.data();
  for (int level = 1; level <= refiner->GetMaxLevel(); ++level) {
    FarPoint* dst = src + refiner->GetLevel(level - 1).GetNumVertices();
    primvars.Interpolate(level, src, dst);
    src = dst;
  }
  // PatchTable::ComputeLocalPointValues reads the stencils as float whatever their precision: apply the
  // double table itself.
  if (table->GetNumLocalPoints() > 0) {
    if (!table->LocalPointStencilPrecisionMatchesType<double>())
      throw std::logic_error("OpenSubdiv built single-precision local point stencils");
    table->GetLocalPointStencilTable<double>()->UpdateValues(points.data(), points.data() + refined);
  }

  // Ptex faces -> (base face, sub-face).
  const osd::Far::PtexIndices ptex(*refiner);
  std::vector<std::pair<int, int>> ptexFace;
  for (int f = 0; f < numFaces; ++f) {
    const int first = ptex.GetFaceId(f);
    const int next = f + 1 < numFaces ? ptex.GetFaceId(f + 1) : ptex.GetNumFaces();
    for (int k = first; k < next; ++k) ptexFace.emplace_back(f, k - first);
  }
  for (int array = 0; array < table->GetNumPatchArrays(); ++array) {
    const int type = static_cast<int>(table->GetPatchArrayDescriptor(array).GetType());
    for (int i = 0; i < table->GetNumPatches(array); ++i) {
      const osd::Far::PatchParam param = table->GetPatchParam(array, i);
      const osd::Far::ConstIndexArray cvs = table->GetPatchVertices(array, i);
      const auto [face, subFace] = ptexFace[static_cast<size_t>(param.GetFaceId())];
      if (!limit_->surfaces[static_cast<size_t>(face)].IsValid()) continue;
      LimitPatch patch;
      patch.type = type;
      patch.subFace = subFace;
      patch.field0 = param.field0;
      patch.field1 = param.field1;
      for (int c = 0; c < cvs.size(); ++c) patch.points.push_back(points[static_cast<size_t>(cvs[c])].p);
      out[static_cast<size_t>(face)].push_back(std::move(patch));
    }
  }
  return out;
}

SurfaceSample SubdivFace::evaluate(double s, double t) const {
  const BfrSurface& surface = limit_->surfaces[face_];
  if (!surface.IsValid() || !std::isfinite(s) || !std::isfinite(t)) return nanSample();
  const osd::Bfr::Parameterization param = surface.GetParameterization();

  // (s,t) -> Bfr's (u,v) and the chain-rule factors du/ds, dv/dt (the map is affine per tile).
  double uv[2] = {s, t};
  double du = 1.0, dv = 1.0;
  if (param.GetType() == osd::Bfr::Parameterization::TRI) {
    if (s < -kParamTol || t < -kParamTol || s + t > 1.0 + kParamTol) return nanSample();
  } else if (param.HasSubFaces()) {
    const int n = param.GetFaceSize(), cols = limit_->subFaceColumns[face_], rows = (n + cols - 1) / cols;
    const int i = std::clamp(static_cast<int>(std::floor(s * cols)), 0, cols - 1);
    const int j = std::clamp(static_cast<int>(std::floor(t * rows)), 0, rows - 1);
    const int k = j * cols + i;
    if (k >= n) return nanSample();
    const double local[2] = {s * cols - i, t * rows - j};
    param.ConvertNormalizedSubFaceToCoord(k, local, uv);
    // Normalized sub-face coordinates are twice Bfr's unnormalized ones.
    du = 0.5 * cols;
    dv = 0.5 * rows;
  }

  double p[3], pu[3], pv[3], puu[3], puv[3], pvv[3];
  const double* patch = &limit_->patchPoints[limit_->patchOffset[face_]];
  surface.Evaluate(uv, patch, BfrSurface::PointDescriptor(3), p, pu, pv, puu, puv, pvv);
  if (param.GetType() == osd::Bfr::Parameterization::TRI && !surface.IsRegular())
    fixLoopSecondDerivativeSign(surface, uv, patch, puu, puv, pvv);
  SurfaceSample r;
  r.p = {p[0], p[1], p[2]};
  r.su = glm::dvec3(pu[0], pu[1], pu[2]) * du;
  r.sv = glm::dvec3(pv[0], pv[1], pv[2]) * dv;
  r.suu = glm::dvec3(puu[0], puu[1], puu[2]) * (du * du);
  r.suv = glm::dvec3(puv[0], puv[1], puv[2]) * (du * dv);
  r.svv = glm::dvec3(pvv[0], pvv[1], pvv[2]) * (dv * dv);
  return r;
}

}  // namespace ab
