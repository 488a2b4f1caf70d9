#include "geometry/subdiv/subdiv_surface.h"

#include "base/input_error.h"
#include "geometry/subdiv/control_mesh_edges.h"
#include "geometry/subdiv/internal/subdiv_limit.h"

#include <opensubdiv/far/error.h>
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
#include <vector>

namespace ab {

namespace osd = OpenSubdiv;
namespace {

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

[[noreturn]] void bad(const std::string& what) { badControlMesh(what); }

// The largest face and vertex valence accepted: OpenSubdiv's Gregory end-cap patches around a vertex of
// valence n (an n-gon's centre is one) each hold stencils over the vertex's whole ring, n^2 weights in all
// (1000: about 250 MB and several seconds to build; 4000: out of memory).
constexpr int kMaxValence = 1000;
const char* const kValenceReason = " (OpenSubdiv's patches around a vertex cost the square of its valence)";

// Refuses faces and vertices beyond kMaxValence (vertex valence counted as the faces sharing the vertex).
void checkValences(const ControlMesh& mesh) {
  std::vector<int> faces(mesh.points.size(), 0);
  size_t first = 0;
  for (size_t f = 0; f < mesh.faceSizes.size(); first += static_cast<size_t>(mesh.faceSizes[f++])) {
    const int n = mesh.faceSizes[f];
    if (n > kMaxValence)
      bad("face " + std::to_string(f) + " has " + std::to_string(n) + " corners: at most " +
          std::to_string(kMaxValence) + kValenceReason);
    for (int k = 0; k < n; ++k) ++faces[static_cast<size_t>(mesh.faceVertices[first + static_cast<size_t>(k)])];
  }
  for (size_t v = 0; v < faces.size(); ++v)
    if (faces[v] > kMaxValence)
      bad("vertex " + std::to_string(v) + " is shared by " + std::to_string(faces[v]) + " faces: at most " +
          std::to_string(kMaxValence) + kValenceReason);
}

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
  checkValences(mesh);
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

}  // namespace

void badControlMesh(const std::string& what) { throw GeometryError("control mesh: " + what); }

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
  limit->faceSizes = mesh.faceSizes;
  limit->faceVertices = mesh.faceVertices;
  limit->faceVertexOffset.reserve(mesh.faceSizes.size());
  for (size_t f = 0, offset = 0; f < mesh.faceSizes.size(); offset += static_cast<size_t>(mesh.faceSizes[f++]))
    limit->faceVertexOffset.push_back(offset);
  buildLimit(mesh, *refiner, *limit);
  refiner.reset();  // the patch table and the points hold everything evaluation needs

  // The faces in one array, each model face's pointer sharing the array's ownership (shared_ptr's aliasing
  // constructor): a walk over the faces in order reads consecutive memory instead of a heap object per face (two
  // cache misses per point of a million-face mesh before its patch is found), and no control block per face.
  // The array also owns the limit the faces point to. A face is 32 bytes: at 48 a million-face array no longer
  // fit the heap space the refinement had freed (a fresh mapping: 125 MB more resident, 0.3 s more for `info`).
  struct FaceArray {
    std::shared_ptr<const SubdivLimit> limit;
    std::vector<SubdivFace> faces;
  };
  const int numFaces = static_cast<int>(mesh.faceSizes.size());
  auto faces = std::make_shared<FaceArray>();
  faces->limit = limit;
  faces->faces.reserve(static_cast<size_t>(numFaces));
  for (int f = 0; f < numFaces; ++f) faces->faces.emplace_back(*limit, f);
  SurfaceModel model;
  model.faces.reserve(static_cast<size_t>(numFaces));
  for (SubdivFace& face : faces->faces) model.addFace(std::shared_ptr<const Surface>(faces, &face));
  return model;
}

static_assert(sizeof(SubdivFace) <= 32, "a million faces' array should stay in the heap the refinement freed");

SubdivFace::SubdivFace(const SubdivLimit& limit, int face) : limit_(&limit), face_(face) {
  RegularPatch patch;
  if (!regularFacePatch(limit, face, patch) || patch.type != osd::Far::PatchDescriptor::REGULAR) return;
  regularCv_ = static_cast<std::int32_t>(patch.cvs - limit.chunkOf(face).cvs.data());
  regularParam_[0] = patch.param.field0;
  regularParam_[1] = patch.param.field1;
}

const int* SubdivFace::regularCvs() const {
  return regularCv_ < 0 ? nullptr : limit_->chunkOf(face_).cvs.data() + regularCv_;
}

std::string SubdivFace::kind() const { return schemeName(limit_->scheme); }

int SubdivFace::faceSize() const { return limit_->faceSizes[face_]; }

bool SubdivFace::isTriangle() const { return faceSize() == 3 && limit_->scheme == SubdivScheme::Loop; }

int SubdivFace::cornerVertex(int k) const {
  return limit_->faceVertices[limit_->faceVertexOffset[static_cast<size_t>(face_)] + static_cast<size_t>(k)];
}

const void* SubdivFace::meshId() const { return limit_; }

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
  const int n = faceSize();
  const size_t at = limit_->faceVertexOffset[static_cast<size_t>(face_)];
  const int* corners = &limit_->faceVertices[at];
  const int* edges = &limit_->faceEdges[at];
  return {meshId(), std::vector<int>(corners, corners + n), std::vector<int>(edges, edges + n)};
}

bool SubdivFace::hasLimitSurface() const { return limit_->flags[face_] & SubdivLimit::kHasLimit; }

bool SubdivFace::isRegular() const { return limit_->flags[face_] & SubdivLimit::kRegular; }

bool SubdivFace::coversParameter(double s, double t) const {
  if (!hasLimitSurface()) return true;  // no tiles to miss: the whole face is "no data"
  if (isTriangle()) return s + t <= 1.0 + kParamTol;
  const int cols = subFaceColumns();
  SubFacePoint at;
  return cols <= 0 || locateSubFace(faceSize(), cols, s, t, at);
}

std::vector<ParamSegment> SubdivFace::boundarySegments(const ParamDomain& inUse) const {
  if (!hasLimitSurface()) return {};
  if (isTriangle()) return {{0, 0, 1, 0}, {1, 0, 0, 1}, {0, 1, 0, 0}};
  const int n = faceSize(), cols = subFaceColumns();
  if (cols <= 0) return Surface::boundarySegments(inUse);
  const int rows = (n + cols - 1) / cols;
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

// evaluateLimit and limitPosition, bit for bit: a regular face's patch is the one they find.
SurfaceSample SubdivFace::evaluate(double s, double t) const {
  const int* cvs = regularCvs();
  return cvs == nullptr ? evaluateLimit(*limit_, face_, s, t)
                        : evaluateRegularFace(*limit_, cvs, patchParam(regularParam_), s, t);
}

glm::dvec3 SubdivFace::position(double s, double t) const {
  SubFacePoint at;
  const int* cvs = regularCvs();
  if (cvs == nullptr) return limitPosition(*limit_, face_, s, t);
  return locateRegularFace(s, t, at) ? bsplinePatchPosition(*limit_, cvs, patchParam(regularParam_), at)
                                     : nanSample().p;
}

int SubdivFace::polynomialPatchDegree() const {
  return isRegular() && limit_->scheme == SubdivScheme::Catmark && subFaceColumns() == 0 ? 3 : 0;
}

bool SubdivFace::controlHullBox(glm::dvec3& lo, glm::dvec3& hi) const {
  return regularPatchHull(*limit_, face_, lo, hi);
}

void SubdivFace::evaluateGrid(std::span<const double> us, std::span<const double> vs,
                              std::span<SurfaceSample> out) const {
  if (!evaluateRegularGrid(*limit_, face_, us, vs, out)) Surface::evaluateGrid(us, vs, out);
}

}  // namespace ab
