// Tessellation::Tessellation, its steps in order, and the accessors. The steps themselves live with what
// they work on: the candidates and triangles in tessellation_candidates.cpp, the OpenMesh mesh in
// tessellation_mesh.cpp, the B-rep faces in brep_edges.cpp and brep_face_mesh.cpp; here stays only the
// order, which differs when every face is a B-rep face (connectivity built while the attributes evaluate).
#include "geometry/tessellation/tessellation.h"

#include "base/input_error.h"
#include "base/parallel_for.h"
#include "base/progress.h"
#include "geometry/model/attribute_catalogue.h"
#include "geometry/tessellation/internal/brep_face_mesh.h"
#include "geometry/tessellation/internal/tessellation_candidates.h"
#include "geometry/tessellation/internal/tessellation_density.h"
#include "geometry/tessellation/internal/tessellation_mesh.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

namespace ab {

using tessellation_detail::CandidateSet;
using tessellation_detail::Evaluated;
using tessellation_detail::MeshData;

struct Tessellation::Impl : MeshData {};

namespace {

// Bytes per grid vertex (positions, normals, shading normals, face, u, v, OpenMesh vertex and its
// properties, candidate bookkeeping) and per triangle (indices, OpenMesh face and three half-edges);
// measured orders of magnitude, not exact sizes.
constexpr double kBytesPerVertex = 260.0, kBytesPerAttribute = 8.0, kBytesPerTriangle = 120.0;

void checkMemoryBudget(const GridPlan& plan, std::size_t attributes, const TessellationOptions& options) {
  double vertices = 0.0, triangles = 0.0;
  for (const FaceGrid& g : plan.grids) {
    vertices += static_cast<double>(g.u.size()) * static_cast<double>(g.v.size());
    triangles += 2.0 * static_cast<double>(g.u.size() - 1) * static_cast<double>(g.v.size() - 1);
  }
  double budget = static_cast<double>(options.maxBytes);
  if (budget <= 0) {  // half of the physical memory, or of the address-space limit where that is lower
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
    budget = pages > 0 && pageSize > 0 ? 0.5 * static_cast<double>(pages) * static_cast<double>(pageSize) : 4e9;
    rlimit as{};
    if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY)
      budget = std::min(budget, 0.5 * static_cast<double>(as.rlim_cur));
  }
  const double need = vertices * (kBytesPerVertex + kBytesPerAttribute * static_cast<double>(attributes)) +
                      triangles * kBytesPerTriangle;
  if (need > budget) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "tessellation would need about %.3g GB for %.3g triangles (budget %.3g GB): raise the tolerance "
                  "or lower the triangle limit",
                  need / 1e9, triangles, budget / 1e9);
    throw TessellationLimitError(TessellationLimitError::Limit::Memory, buf);
  }
}

// Below this count a second thread costs more to start than it saves (B-rep faces of a few triangles).
constexpr size_t kFacesPerThread = 16;

// Step 0 for faces with B-rep topology: shared edge discretisation, then each face's constrained
// triangulation (geometry/tessellation/internal/brep_face_mesh.h).
std::vector<BrepFaceMesh> meshBrepFaces(const SurfaceModel& model, const std::vector<FaceGrid>& grids, double tolerance,
                                        const TessellationOptions& options) {
  std::vector<BrepFaceMesh> out(model.faces.size());
  if (model.edges.empty()) return out;
  if (!(tolerance > 0.0)) {  // reused grids without a tolerance: the default, 1e-3 of the edges' extent
    glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
    for (const ModelEdge& e : model.edges)
      for (const glm::dvec3& p : e.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    tolerance = lo.x <= hi.x ? 1e-3 * glm::length(hi - lo) : 1e-3;
  }
  // Knot lines end on the boundary at edge points shared with the neighbours (brep_face_mesh.h).
  DiscretisedEdges discretised = discretiseEdges(model, grids, tolerance, options.maxEdgeLength, options.threads);
  const KnotClippedEdges& edges = discretised.edges;
  std::vector<std::vector<std::uint32_t>>& edgePoints = discretised.points;
  std::vector<char> redo(model.faces.size(), 1);
  std::vector<std::size_t> todo;
  // Boundary segments of one face that cross (coarse polylines of two loops close together) are split
  // at the middle sample of their edge, for every face using it, until no segment crosses (or no sample
  // is left between the two points).
  for (int round = 0; round < 8; ++round) {
    // Faces are few triangles each (about 8 on as1_pe_203) and uneven: shared with stealing
    // (parallelForShared), and a second thread only for enough of them to pay its start.
    todo.clear();
    for (size_t f = 0; f < model.faces.size(); ++f)
      if (redo[f] && !model.faces[f].boundary.empty()) todo.push_back(f);
    parallelForShared(todo.size(), options.threads, kFacesPerThread, [&](size_t k) {
      const size_t f = todo[k];
      out[f] = meshBrepFace(model, edges, static_cast<int>(f), grids[f], edgePoints, tolerance);
    });
    std::fill(redo.begin(), redo.end(), 0);
    std::set<std::pair<int, std::uint32_t>> crossed;
    for (const BrepFaceMesh& m : out) crossed.insert(m.crossedSegments.begin(), m.crossedSegments.end());
    bool refined = false;
    for (auto it = crossed.rbegin(); it != crossed.rend(); ++it) {  // from the back: indices stay valid
      std::vector<std::uint32_t>& pick = edgePoints[static_cast<size_t>(it->first)];
      const std::uint32_t q = it->second;
      if (q + 1 >= pick.size() || pick[q + 1] - pick[q] < 2) continue;
      pick.insert(pick.begin() + q + 1, (pick[q] + pick[q + 1]) / 2);
      for (const EdgeUse& use : model.edges[static_cast<size_t>(it->first)].uses)
        redo[static_cast<size_t>(use.face)] = 1;
      refined = true;
    }
    if (!refined) break;
  }
  return out;
}

// The faces' grids and the tolerance, reused (options.grids) or planned; returns the planning samples'
// bounding-box diagonal, or -1 with reused grids (the caller takes the vertices').
double setUpGrids(MeshData& m, const SurfaceModel& model, const TessellationOptions& options) {
  if (options.grids) {
    if (options.grids->size() != model.faces.size())
      throw GeometryError("tessellation: " + std::to_string(options.grids->size()) + " grids for " +
                          std::to_string(model.faces.size()) + " faces");
    m.grids = *options.grids;
    m.tolerance = options.chordalTolerance;
    return -1.0;
  }
  GridPlan plan = planFaceGrids(model, options);
  checkMemoryBudget(plan, m.attributes.size(), options);
  m.tolerance = plan.tolerance;
  m.capped = plan.capped;
  const double bboxDiagonal = plan.bboxDiagonal;
  m.grids = std::move(plan.grids);
  return bboxDiagonal;
}

// What the construction steps after the candidates share.
struct BuildInput {
  const SurfaceModel& model;
  const TessellationOptions& options;
  const CandidateSet& set;
};

// Step 2 on `threads` threads. Points of B-rep edges take the edge's position, the same on every face
// along it (watertight).
void evaluateVertices(const BuildInput& in, const MeshData& m, int threads, Evaluated& ev) {
  TessellationOptions o = in.options;
  o.threads = threads;
  tessellation_detail::evaluateCandidates(in.model, in.set.candidates, m.attributes, m.attributeParams, o, ev);
  for (const auto& [k, p] : in.set.edgePositions) ev.position[k] = p;
}

// Runs `connect` on this thread and `evaluate` on a helper. This thread builds the connectivity (the mesh it
// allocates stays in the result, and is freed by whoever frees the result, not handed between threads).
// Bodies of parallelInvoke must not throw: an exception (allocation) comes back to this thread.
template <class Connect, class Evaluate>
void connectWhileEvaluating(int threads, const Connect& connect, const Evaluate& evaluate) {
  std::exception_ptr failed[2];
  auto guarded = [&failed](int k, auto&& body) {
    try {
      body();
    } catch (...) {
      failed[k] = std::current_exception();
    }
  };
  parallelInvoke(
      threads, [&] { guarded(0, connect); }, [&] { guarded(1, evaluate); });
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
}

// Every face meshed by meshBrepFace, with the planning's bounding box: every vertex position is known from
// the faces' meshes, so the triangles and the OpenMesh connectivity (serial) need no evaluation: on two
// threads or more one builds them while the others evaluate the attributes. The same positions pick the
// triangles on any thread count (deterministic).
void buildFromBrepMeshes(MeshData& m, const BuildInput& in, double bboxDiagonal) {
  const CandidateSet& set = in.set;
  Evaluated ev;
  std::vector<char> referenced;
  std::vector<std::uint32_t> candidateOfVertex;
  auto connect = [&] {
    const std::vector<std::uint32_t> tri =
        tessellation_detail::collectTriangles(in.model, m.grids, set, set.brepPoints, bboxDiagonal, referenced);
    candidateOfVertex = tessellation_detail::buildConnectivity(m, set.candidates, tri, referenced, in.options.edges);
    tessellation_detail::tagEdges(m, in.model, set, candidateOfVertex);
  };
  const int threads = in.options.threads > 0 ? in.options.threads : static_cast<int>(hardwareThreads());
  if (threads < 2) {
    evaluateVertices(in, m, 1, ev);
    connect();
  } else {
    // The helper evaluates into arrays sized here.
    ev.position.resize(set.candidates.size());
    ev.normal.resize(set.candidates.size());
    ev.values.resize(set.candidates.size() * m.attributes.size());
    connectWhileEvaluating(threads, connect, [&] { evaluateVertices(in, m, threads - 1, ev); });
  }
  tessellation_detail::fillVertexData(m, set.candidates, ev, candidateOfVertex);
  tessellation_detail::computeShadingNormals(m, in.options.threads);
}

// The diagonal of the bounding box of the finite points; 0 when there are none.
double finiteBoxDiagonal(const std::vector<glm::dvec3>& points) {
  glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
  for (const glm::dvec3& p : points)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  return lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
}

// Any other case: every vertex evaluated first, its position then picking the triangles. With reused grids
// (bboxDiagonal < 0), the bounding box is the vertices'.
void buildFromEvaluation(MeshData& m, const BuildInput& in, double bboxDiagonal) {
  const CandidateSet& set = in.set;
  std::vector<std::uint32_t> candidateOfVertex;
  {
    // The evaluations (about 50 bytes a candidate) and the chosen triangles are gone before the edges and
    // normals are computed.
    Evaluated ev;
    evaluateVertices(in, m, in.options.threads, ev);
    if (bboxDiagonal < 0.0) bboxDiagonal = finiteBoxDiagonal(ev.position);
    std::vector<char> referenced;
    {
      const std::vector<std::uint32_t> tri =
          tessellation_detail::collectTriangles(in.model, m.grids, set, ev.position, bboxDiagonal, referenced);
      candidateOfVertex = tessellation_detail::buildConnectivity(m, set.candidates, tri, referenced, in.options.edges);
    }
    tessellation_detail::fillVertexData(m, set.candidates, ev, candidateOfVertex);
  }
  tessellation_detail::tagEdges(m, in.model, set, candidateOfVertex);
  tessellation_detail::computeShadingNormals(m, in.options.threads);
}

}  // namespace

Tessellation::Tessellation(const SurfaceModel& model, std::vector<Attribute> attributes,
                           const TessellationOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (model.faces.empty()) throw GeometryError("tessellation: the model has no faces");
  for (size_t f = 0; f < model.faces.size(); ++f)
    if (!model.faces[f].surface) throw GeometryError("tessellation: face " + std::to_string(f) + " has no surface");
  Impl& m = *impl_;
  m.attributes = std::move(attributes);
  for (std::size_t i = 0; i < m.attributes.size(); ++i)
    m.attributeParams.push_back(i < options.attributeParams.size() ? options.attributeParams[i]
                                                                   : defaultParameters(attributeCode(m.attributes[i])));
  // Of the planning samples; with reused grids, of the vertices (buildFromEvaluation).
  const double bboxDiagonal = setUpGrids(m, model, options);
  const ProgressPhase meshing(options.progress, "tessellating: meshing", 0);
  const std::vector<BrepFaceMesh> brep = meshBrepFaces(model, m.grids, m.tolerance, options);
  const CandidateSet set = tessellation_detail::gatherCandidates(model, m.grids, options.threads, brep);
  const BuildInput in{model, options, set};
  if (set.allBrep && bboxDiagonal >= 0.0)
    buildFromBrepMeshes(m, in, bboxDiagonal);
  else
    buildFromEvaluation(m, in, bboxDiagonal);
  tessellation_detail::releaseConnectivity(m);
}

Tessellation::~Tessellation() = default;
Tessellation::Tessellation(Tessellation&&) noexcept = default;
Tessellation& Tessellation::operator=(Tessellation&&) noexcept = default;

std::size_t Tessellation::vertexCount() const { return impl_->vertexCount; }
std::size_t Tessellation::triangleCount() const { return impl_->triangles.size() / 3; }
const std::vector<glm::dvec3>& Tessellation::positions() const {
  return impl_->mesh.property(impl_->position).data_vector();
}
const std::vector<glm::dvec3>& Tessellation::normals() const {
  return impl_->mesh.property(impl_->normal).data_vector();
}
const std::vector<glm::vec3>& Tessellation::shadingNormals() const { return impl_->shadingNormals; }
const std::vector<std::int32_t>& Tessellation::faceIds() const {
  return impl_->mesh.property(impl_->face).data_vector();
}
const std::vector<double>& Tessellation::u() const { return impl_->mesh.property(impl_->u).data_vector(); }
const std::vector<double>& Tessellation::v() const { return impl_->mesh.property(impl_->v).data_vector(); }
SurfaceLocation Tessellation::location(std::size_t vertex) const {
  return {faceIds()[vertex], u()[vertex], v()[vertex]};
}
const std::vector<Attribute>& Tessellation::attributes() const { return impl_->attributes; }
const std::vector<float>& Tessellation::attributeValues(std::size_t i) const {
  return impl_->mesh.property(impl_->values.at(i)).data_vector();
}
const glm::dvec4& Tessellation::attributeParams(std::size_t i) const { return impl_->attributeParams.at(i); }
std::optional<std::size_t> Tessellation::attributeIndex(Attribute a) const {
  for (size_t i = 0; i < impl_->attributes.size(); ++i)
    if (impl_->attributes[i] == a) return i;
  return std::nullopt;
}
std::size_t Tessellation::addField(const std::string& name, const ScalarField& field, std::span<const int> modelFaces,
                                   int threads) {
  Impl& m = *impl_;
  std::vector<float> out(m.vertexCount);
  const std::vector<glm::dvec3>& p = positions();
  parallelFor(out.size(), threads, [&](size_t k) {
    SurfaceLocation at = location(k);
    if (!modelFaces.empty()) at.face = modelFaces[static_cast<size_t>(at.face)];
    out[k] = static_cast<float>(field.evaluate(at, p[k]));
  });
  m.fieldValues.push_back(std::move(out));
  m.fieldNames.push_back(name);
  return m.fieldNames.size() - 1;
}
const std::vector<std::string>& Tessellation::fieldNames() const { return impl_->fieldNames; }
const std::vector<float>& Tessellation::fieldValues(std::size_t i) const { return impl_->fieldValues.at(i); }
const std::vector<std::uint32_t>& Tessellation::triangles() const { return impl_->triangles; }
const std::vector<TessellationEdge>& Tessellation::edges() const { return impl_->edges; }
const FaceGrid& Tessellation::faceGrid(int face) const { return impl_->grids.at(static_cast<size_t>(face)); }
int Tessellation::faceCount() const { return static_cast<int>(impl_->grids.size()); }
double Tessellation::effectiveTolerance() const { return impl_->tolerance; }
bool Tessellation::capped() const { return impl_->capped; }

std::string tessellationRefusal(const GeometryError& e, std::string_view capName) {
  const auto* limit = dynamic_cast<const TessellationLimitError*>(&e);
  if (limit && limit->limit() == TessellationLimitError::Limit::Memory) return e.what();
  std::string s(limit ? capName : "tessellation: ");
  return s.append(e.what());
}

}  // namespace ab
