#include "geometry/tessellation.h"

#include "base/parallel_for.h"
#include "geometry/brep_face_mesh.h"
#include "geometry/tessellation_density.h"
#include "geometry/trim_region.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

namespace ab {
namespace tessellation_detail {

struct MeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

}  // namespace tessellation_detail

using tessellation_detail::TriMesh;

namespace tessellation_detail {

// The mesh owns the per-vertex data as OpenMesh vertex properties; the public arrays are views of their
// storage (PropertyT::data_vector), so nothing is copied.
struct MeshData {
  TriMesh mesh;
  OpenMesh::VPropHandleT<glm::dvec3> position, normal;
  OpenMesh::VPropHandleT<std::int32_t> face;
  OpenMesh::VPropHandleT<double> u, v;
  std::vector<OpenMesh::VPropHandleT<float>> values;
  std::vector<OpenMesh::VPropHandleT<float>> fieldValues;  // Tessellation::addField
  std::vector<std::string> fieldNames;
  OpenMesh::EPropHandleT<EdgeTag> tag;
  std::vector<glm::vec3> shadingNormals;
  std::vector<std::uint32_t> triangles;
  std::vector<TessellationEdge> edges;
  std::vector<Attribute> attributes;
  std::vector<FaceGrid> grids;
  double tolerance = 0.0;
  bool capped = false;
};

}  // namespace tessellation_detail

using tessellation_detail::MeshData;

struct Tessellation::Impl : MeshData {};

namespace {

// A grid vertex that some kept triangle uses, with what was evaluated there.
struct Candidate {
  std::int32_t face;
  std::uint32_t a, b;  // grid indices along u and v; kFree for vertices of B-rep faces (brep_face_mesh.h)
  double u, v;         // the grid point, or for trimmed faces its snap onto the trim loop when outside
};
constexpr std::uint32_t kFree = std::numeric_limits<std::uint32_t>::max();

struct Evaluated {
  std::vector<glm::dvec3> position, normal;
  std::vector<float> values;  // candidate-major, attributeCount per candidate
};

// Which of the two triangles of each cell (cell (a,b) at a + b*(NU-1), triangle t at 2*cell+t) is kept:
// none in the zero-width cells of seams; elsewhere all on untrimmed faces, and on trimmed ones those with
// a corner or the (u,v) centroid inside the trimmed region. The outside corners of kept triangles are
// then snapped onto the loops, and as a dropped triangle has all corners outside, every boundary edge the
// trim creates ends on the loops.
std::vector<char> keptTriangles(const ModelFace& face, const FaceGrid& g, int threads) {
  const size_t nu = g.u.size(), cu = nu - 1, cv = g.v.size() - 1;
  std::vector<char> keep(2 * cu * cv, 1), inside;
  const bool trimmed = !face.trims.empty();
  if (trimmed) {
    inside.resize(nu * (cv + 1));
    parallelFor(cv + 1, threads, [&](size_t b) {
      for (size_t a = 0; a < nu; ++a) inside[a + b * nu] = insideTrimmedRegion(face, g.u[a], g.v[b]);
    });
  }
  parallelFor(cv, threads, [&](size_t b) {
    for (size_t a = 0; a < cu; ++a) {
      const double u0 = g.u[a], u1 = g.u[a + 1], v0 = g.v[b], v1 = g.v[b + 1];
      const size_t cell = a + b * cu;
      if (isSeamCell(u0, u1) || isSeamCell(v0, v1)) {
        keep[2 * cell] = keep[2 * cell + 1] = 0;
        continue;
      }
      if (!trimmed) continue;
      const char c00 = inside[a + b * nu], c10 = inside[a + 1 + b * nu], c11 = inside[a + 1 + (b + 1) * nu],
                 c01 = inside[a + (b + 1) * nu];
      keep[2 * cell] = c00 || c10 || c11 || insideTrimmedRegion(face, (u0 + 2 * u1) / 3, (2 * v0 + v1) / 3);
      keep[2 * cell + 1] = c00 || c11 || c01 || insideTrimmedRegion(face, (2 * u0 + u1) / 3, (v0 + 2 * v1) / 3);
    }
  });
  return keep;
}

// Corner grid indices (a,b) of triangle t of a cell, counter-clockwise in (u,v): (00,10,11) and (00,11,01).
constexpr int kCorner[2][3][2] = {{{0, 0}, {1, 0}, {1, 1}}, {{0, 0}, {1, 1}, {0, 1}}};

EdgeTag gridEdgeTag(const FaceGrid& g, const Candidate& p, const Candidate& q) {
  auto lineTag = [](const std::vector<bool>& isBreak, size_t line) {
    if (!isBreak[line]) return EdgeTag::Interior;
    return line == 0 || line + 1 == isBreak.size() ? EdgeTag::PatchBoundary : EdgeTag::SpanBoundary;
  };
  if (p.b == q.b) return lineTag(g.vIsBreak, p.b);  // along u on the line v = g.v[b]
  if (p.a == q.a) return lineTag(g.uIsBreak, p.a);
  return EdgeTag::Interior;  // cell diagonal
}

glm::vec3 averagedNormal(const TriMesh& mesh, TriMesh::VertexHandle vh, const std::vector<glm::dvec3>& normal,
                         const std::vector<glm::dvec3>& position) {
  glm::dvec3 sum(0.0);
  for (TriMesh::VertexHandle nb : mesh.vv_range(vh)) {
    const glm::dvec3& n = normal[static_cast<size_t>(nb.idx())];
    if (std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z)) sum += n;
  }
  if (!(glm::length(sum) > 0)) {
    // No neighbour with a defined normal: the area-weighted normal of the adjacent triangles.
    for (TriMesh::FaceHandle fh : mesh.vf_range(vh)) {
      glm::dvec3 p[3];
      int k = 0;
      for (TriMesh::VertexHandle fv : mesh.fv_range(fh)) p[k++] = position[static_cast<size_t>(fv.idx())];
      sum += glm::cross(p[1] - p[0], p[2] - p[0]);
    }
  }
  const double len = glm::length(sum);
  return len > 0 && std::isfinite(len) ? glm::vec3(sum / len) : glm::vec3(0.0f, 0.0f, 1.0f);
}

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
    throw TessellationLimitError(buf);
  }
}

// Step 1: the kept triangles of every face and the grid vertices they use, face by face, in grid order.
// Faces meshed by meshBrepFace keep no grid triangles; their vertices follow as free candidates.
struct CandidateSet {
  std::vector<std::vector<char>> keep;                 // per face, keptTriangles
  std::vector<std::vector<std::int64_t>> candidateOf;  // per face: grid vertex -> candidate or -1
  std::vector<Candidate> candidates;
  std::vector<std::vector<std::uint32_t>> brepTriangles;            // per face, candidate indices
  std::vector<std::pair<std::uint32_t, std::uint32_t>> knotPairs;   // B-rep faces' knot-line edges, sorted
  std::vector<std::pair<std::uint32_t, glm::dvec3>> edgePositions;  // candidates on B-rep edges
  // Per candidate, B-rep faces' vertex positions as meshBrepFace computed them (NaN for grid candidates).
  std::vector<glm::dvec3> brepPoints;
  bool allBrep = true;  // every face meshed by meshBrepFace
};

void addBrepCandidates(CandidateSet& out, const BrepFaceMesh& mesh, std::int32_t face) {
  const std::uint32_t first = static_cast<std::uint32_t>(out.candidates.size());
  for (const BrepFaceMesh::Vertex& v : mesh.vertices) {
    if (v.onEdge) out.edgePositions.emplace_back(static_cast<std::uint32_t>(out.candidates.size()), v.point);
    out.candidates.push_back({face, kFree, kFree, v.u, v.v});
    out.brepPoints.push_back(v.point);
  }
  std::vector<std::uint32_t>& tri = out.brepTriangles[static_cast<size_t>(face)];
  tri.reserve(mesh.triangles.size());
  for (std::uint32_t k : mesh.triangles) tri.push_back(first + k);
  // In increasing order: faces come in order, and each face's knot edges are sorted (meshBrepFace).
  for (const auto& [a, b] : mesh.knotEdges) out.knotPairs.emplace_back(std::min(a, b) + first, std::max(a, b) + first);
}

CandidateSet gatherCandidates(const SurfaceModel& model, const std::vector<FaceGrid>& grids, int threads,
                              const std::vector<BrepFaceMesh>& brep) {
  CandidateSet out;
  std::vector<std::vector<char>>& keep = out.keep;
  std::vector<std::vector<std::int64_t>>& candidateOf = out.candidateOf;
  std::vector<Candidate>& candidates = out.candidates;
  keep.resize(model.faces.size());
  candidateOf.resize(model.faces.size());
  out.brepTriangles.resize(model.faces.size());
  {  // the B-rep faces' part, sized once (grid faces add theirs below)
    size_t vertices = 0, knotEdges = 0;
    for (const BrepFaceMesh& mesh : brep)
      if (mesh.ok) vertices += mesh.vertices.size(), knotEdges += mesh.knotEdges.size();
    candidates.reserve(vertices);
    out.brepPoints.reserve(vertices);
    out.edgePositions.reserve(vertices);
    out.knotPairs.reserve(knotEdges);
  }
  for (size_t f = 0; f < model.faces.size(); ++f) {
    const FaceGrid& g = grids[f];
    const size_t nu = g.u.size(), cu = nu - 1, cv = g.v.size() - 1;
    if (brep[f].ok) {  // no grid triangles (collectTriangles takes the face's own)
      addBrepCandidates(out, brep[f], static_cast<std::int32_t>(f));
      continue;
    }
    out.allBrep = false;
    keep[f] = keptTriangles(model.faces[f], g, threads);
    std::vector<char> used(nu * (cv + 1), 0);
    for (size_t b = 0; b < cv; ++b)
      for (size_t a = 0; a < cu; ++a)
        for (int t = 0; t < 2; ++t)
          if (keep[f][2 * (a + b * cu) + t])
            for (const auto& c : kCorner[t]) used[(a + c[0]) + (b + c[1]) * nu] = 1;
    candidateOf[f].assign(used.size(), -1);
    const size_t firstCandidate = candidates.size();
    for (size_t k = 0; k < used.size(); ++k)
      if (used[k]) {
        candidateOf[f][k] = static_cast<std::int64_t>(candidates.size());
        const std::uint32_t a = static_cast<std::uint32_t>(k % nu), b = static_cast<std::uint32_t>(k / nu);
        candidates.push_back({static_cast<std::int32_t>(f), a, b, g.u[a], g.v[b]});
      }
    out.brepPoints.resize(candidates.size(), glm::dvec3(std::numeric_limits<double>::quiet_NaN()));
    // Grid points outside the trimmed region that kept triangles use move onto the nearest trim point, so
    // the mesh boundary follows the loop instead of the grid's staircase.
    const ModelFace& face = model.faces[f];
    if (!face.trims.empty()) {
      const glm::dvec2 cell((face.domain.u1 - face.domain.u0) / cu, (face.domain.v1 - face.domain.v0) / cv);
      for (size_t k = firstCandidate; k < candidates.size(); ++k) {
        Candidate& c = candidates[k];
        if (insideTrimmedRegion(face, c.u, c.v)) continue;
        const glm::dvec2 p = closestTrimPoint(face, {c.u, c.v}, cell);
        c.u = std::clamp(p.x, face.domain.u0, face.domain.u1);
        c.v = std::clamp(p.y, face.domain.v0, face.domain.v1);
      }
    }
  }
  if (candidates.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("tessellation: too many vertices; lower --max-triangles");
  return out;
}

// Step 2: position, exact normal and attribute values of every candidate, in parallel, each slot written once.
// `ev` is resized (no allocation when the caller sized it).
void evaluateCandidates(const SurfaceModel& model, const std::vector<Candidate>& candidates,
                        const std::vector<Attribute>& attributes, const TessellationOptions& options, Evaluated& ev) {
  const size_t nattr = attributes.size();
  ev.position.resize(candidates.size());
  ev.normal.resize(candidates.size());
  ev.values.resize(candidates.size() * nattr);
  std::vector<SurfaceLocation> where(candidates.size());
  for (size_t k = 0; k < candidates.size(); ++k) where[k] = {candidates[k].face, candidates[k].u, candidates[k].v};
  evaluateAttributes(
      model, where, options.threads,
      [&](size_t first, std::span<const GeometricAttributes> values) {
        for (size_t j = 0; j < values.size(); ++j) {
          const size_t k = first + j;
          const GeometricAttributes& a = values[j];
          ev.position[k] = a.point;
          ev.normal[k] = a.normal;
          for (size_t i = 0; i < nattr; ++i) ev.values[k * nattr + i] = static_cast<float>(a.value(attributes[i]));
        }
      },
      options.evaluation);
}

// Step 3: the triangles (candidate indices) and which candidates they reference.
std::vector<std::uint32_t> collectTriangles(const SurfaceModel& model, const std::vector<FaceGrid>& grids,
                                            const CandidateSet& set, const std::vector<glm::dvec3>& position,
                                            double bboxDiagonal, std::vector<char>& referenced) {
  const std::vector<Candidate>& candidates = set.candidates;
  // A cell with one undefined corner (outside a Loop triangle's s + t <= 1, or a NaN from
  // any surface whose domain is not a rectangle) keeps the triangle of its other three corners; triangles
  // collapsed to a segment (cells at poles and collapsed edges) are left out.
  const double eps = 1e-12 * std::max(bboxDiagonal, 1e-300);
  std::vector<std::uint32_t> tri;
  referenced.assign(candidates.size(), 0);
  auto defined = [&](std::int64_t k) {
    const glm::dvec3& p = position[static_cast<size_t>(k)];
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  };
  auto emit = [&](const std::int64_t(&idx)[3], bool snapped) {
    auto same = [&](int i, int j) { return glm::length(position[idx[i]] - position[idx[j]]) <= eps; };
    if (same(0, 1) || same(1, 2) || same(0, 2)) return;
    if (snapped) {  // snapping may fold a triangle over in (u,v): leave those out
      const Candidate &p = candidates[idx[0]], &q = candidates[idx[1]], &r = candidates[idx[2]];
      if (!((q.u - p.u) * (r.v - p.v) - (r.u - p.u) * (q.v - p.v) > 0)) return;
    }
    for (std::int64_t i : idx) {
      tri.push_back(static_cast<std::uint32_t>(i));
      referenced[static_cast<size_t>(i)] = 1;
    }
  };
  for (size_t f = 0; f < model.faces.size(); ++f) {
    const FaceGrid& g = grids[f];
    const size_t nu = g.u.size(), cu = nu - 1, cv = g.v.size() - 1;
    const std::vector<std::int64_t>& cand = set.candidateOf[f];
    const bool trimmed = !model.faces[f].trims.empty();
    for (size_t b = 0; b < cv && !set.keep[f].empty(); ++b)
      for (size_t a = 0; a < cu; ++a) {
        const size_t cell = a + b * cu;
        // Corners 00, 10, 11, 01 (counter-clockwise).
        const std::int64_t c[4] = {cand[a + b * nu], cand[a + 1 + b * nu], cand[a + 1 + (b + 1) * nu],
                                   cand[a + (b + 1) * nu]};
        int undefinedCorner = -1, undefinedCount = 0;
        for (int k = 0; k < 4; ++k)
          if (c[k] >= 0 && !defined(c[k])) {
            undefinedCorner = k;
            ++undefinedCount;
          }
        if (undefinedCount == 0) {
          if (set.keep[f][2 * cell]) emit({c[0], c[1], c[2]}, trimmed);
          if (set.keep[f][2 * cell + 1]) emit({c[0], c[2], c[3]}, trimmed);
        } else if (undefinedCount == 1 && set.keep[f][2 * cell] && set.keep[f][2 * cell + 1]) {
          const int k = undefinedCorner;
          emit({c[(k + 1) % 4], c[(k + 2) % 4], c[(k + 3) % 4]}, trimmed);
        }
      }
    const std::vector<std::uint32_t>& brep = set.brepTriangles[f];
    for (size_t t = 0; t + 2 < brep.size(); t += 3) emit({brep[t], brep[t + 1], brep[t + 2]}, false);
  }
  return tri;
}

// Step 4: referenced candidates become mesh vertices, in candidate order, and the triangles faces; returns the
// candidate of each vertex. Connectivity only: positions and values come with fillVertexData.
std::vector<std::uint32_t> buildConnectivity(MeshData& m, const std::vector<Candidate>& candidates,
                                             const std::vector<std::uint32_t>& tri,
                                             const std::vector<char>& referenced) {
  TriMesh& mesh = m.mesh;
  size_t referencedCount = 0;
  for (char r : referenced) referencedCount += r ? 1 : 0;
  mesh.reserve(referencedCount, referencedCount + tri.size() / 3 + 1, tri.size() / 3);  // Euler, with slack
  std::vector<std::uint32_t> vertexOf(candidates.size(), 0);
  std::vector<std::uint32_t> candidateOfVertex;
  // Vertices first (their properties are filled below, per property array, once all vertices exist).
  auto addVertex = [&](std::uint32_t k) {
    const TriMesh::VertexHandle vh = mesh.add_vertex(TriMesh::Point(0.0, 0.0, 0.0));
    candidateOfVertex.push_back(k);
    return vh;
  };
  for (size_t k = 0; k < candidates.size(); ++k)
    if (referenced[k]) vertexOf[k] = static_cast<std::uint32_t>(addVertex(static_cast<std::uint32_t>(k)).idx());
  m.triangles.reserve(tri.size());
  for (size_t t = 0; t < tri.size(); t += 3) {
    TriMesh::VertexHandle vh[3];
    for (int k = 0; k < 3; ++k) vh[k] = mesh.vertex_handle(static_cast<unsigned>(vertexOf[tri[t + k]]));
    TriMesh::FaceHandle fh = mesh.add_face(vh[0], vh[1], vh[2]);
    if (!fh.is_valid()) {
      // Trimming can leave cells that touch only at a corner in an order OpenMesh cannot link: give such a
      // triangle its own copies of the vertices (same location and values) rather than lose it.
      for (int k = 0; k < 3; ++k) vh[k] = addVertex(tri[t + k]);
      fh = mesh.add_face(vh[0], vh[1], vh[2]);
    }
    for (int k = 0; k < 3; ++k) m.triangles.push_back(static_cast<std::uint32_t>(vh[k].idx()));
  }
  return candidateOfVertex;
}

// Step 4b: points and vertex properties from the evaluation. The properties come once the mesh is built,
// each sized once (added earlier, every one of them grew with each add_vertex and add_face).
void fillVertexData(MeshData& m, const std::vector<Candidate>& candidates, const Evaluated& ev,
                    const std::vector<std::uint32_t>& candidateOfVertex) {
  const size_t nattr = m.attributes.size();
  TriMesh& mesh = m.mesh;
  mesh.add_property(m.position, "position");
  mesh.add_property(m.normal, "normal");
  mesh.add_property(m.face, "face");
  mesh.add_property(m.u, "u");
  mesh.add_property(m.v, "v");
  m.values.resize(nattr);
  for (size_t i = 0; i < nattr; ++i) mesh.add_property(m.values[i], std::string(attributeName(m.attributes[i])));
  std::vector<glm::dvec3>& position = mesh.property(m.position).data_vector();
  std::vector<glm::dvec3>& normal = mesh.property(m.normal).data_vector();
  std::vector<std::int32_t>& face = mesh.property(m.face).data_vector();
  std::vector<double>& u = mesh.property(m.u).data_vector();
  std::vector<double>& v = mesh.property(m.v).data_vector();
  for (size_t vertex = 0; vertex < candidateOfVertex.size(); ++vertex) {
    const std::uint32_t k = candidateOfVertex[vertex];
    const Candidate& c = candidates[k];
    position[vertex] = ev.position[k];
    mesh.set_point(mesh.vertex_handle(static_cast<unsigned>(vertex)),
                   TriMesh::Point(ev.position[k].x, ev.position[k].y, ev.position[k].z));
    normal[vertex] = ev.normal[k];
    face[vertex] = c.face;
    u[vertex] = c.u;
    v[vertex] = c.v;
  }
  for (size_t i = 0; i < nattr; ++i) {
    std::vector<float>& values = mesh.property(m.values[i]).data_vector();
    for (size_t vertex = 0; vertex < candidateOfVertex.size(); ++vertex)
      values[vertex] = ev.values[candidateOfVertex[vertex] * nattr + i];
  }
}

// Step 5: edges tagged as patch boundary, span boundary or interior.
void tagEdges(MeshData& m, const SurfaceModel& model, const CandidateSet& set,
              const std::vector<std::uint32_t>& candidateOfVertex) {
  const std::vector<Candidate>& candidates = set.candidates;
  TriMesh& mesh = m.mesh;
  mesh.add_property(m.tag, "tag");
  m.edges.reserve(mesh.n_edges());
  for (TriMesh::EdgeHandle eh : mesh.edges()) {
    const TriMesh::HalfedgeHandle he = mesh.halfedge_handle(eh, 0);
    std::uint32_t a = static_cast<std::uint32_t>(mesh.from_vertex_handle(he).idx());
    std::uint32_t b = static_cast<std::uint32_t>(mesh.to_vertex_handle(he).idx());
    const Candidate& ca = candidates[candidateOfVertex[a]];
    const Candidate& cb = candidates[candidateOfVertex[b]];
    const size_t f = static_cast<size_t>(ca.face);
    if (ca.a == kFree || cb.a == kFree) {  // B-rep face: its loops bound it, knot lines were constrained
      const std::uint32_t p = candidateOfVertex[a], q = candidateOfVertex[b];
      const EdgeTag tag =
          mesh.is_boundary(eh) ? EdgeTag::PatchBoundary
          : std::binary_search(set.knotPairs.begin(), set.knotPairs.end(), std::pair{std::min(p, q), std::max(p, q)})
              ? EdgeTag::SpanBoundary
              : EdgeTag::Interior;
      mesh.property(m.tag, eh) = tag;
      if (a > b) std::swap(a, b);
      m.edges.push_back({a, b, tag});
      continue;
    }
    EdgeTag tag = gridEdgeTag(m.grids[f], ca, cb);
    // Trim boundaries, and the cut through cells with an undefined corner (the only anti-diagonals), bound
    // the face too.
    const bool antiDiagonal = ca.a != cb.a && ca.b != cb.b && (ca.a < cb.a) != (ca.b < cb.b);
    if ((antiDiagonal || !model.faces[f].trims.empty()) && mesh.is_boundary(eh)) tag = EdgeTag::PatchBoundary;
    mesh.property(m.tag, eh) = tag;
    if (a > b) std::swap(a, b);
    m.edges.push_back({a, b, tag});
  }
}

// Below these counts a second thread costs more to start than it saves (B-rep faces of a few triangles;
// shading normals, a few operations per vertex).
constexpr size_t kFacesPerThread = 16, kNormalsPerThread = 8192;

// Step 6: shading normals, the exact normal where it exists.
void computeShadingNormals(MeshData& m, int threads) {
  TriMesh& mesh = m.mesh;
  const std::vector<glm::dvec3>& normal = mesh.property(m.normal).data_vector();
  const std::vector<glm::dvec3>& position = mesh.property(m.position).data_vector();
  m.shadingNormals.resize(mesh.n_vertices());
  parallelFor(mesh.n_vertices(), mesh.n_vertices() < 2 * kNormalsPerThread ? 1 : threads, [&](size_t k) {
    const glm::dvec3& n = normal[k];
    m.shadingNormals[k] = std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z)
                              ? glm::vec3(n)
                              : averagedNormal(mesh, mesh.vertex_handle(static_cast<unsigned>(k)), normal, position);
  });
}

// Step 0 for faces with B-rep topology: shared edge discretisation, then each face's constrained
// triangulation (geometry/brep_face_mesh.h).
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

}  // namespace

Tessellation::Tessellation(const SurfaceModel& model, std::vector<Attribute> attributes,
                           const TessellationOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (model.faces.empty()) throw std::invalid_argument("tessellation: the model has no faces");
  for (size_t f = 0; f < model.faces.size(); ++f)
    if (!model.faces[f].surface)
      throw std::invalid_argument("tessellation: face " + std::to_string(f) + " has no surface");
  Impl& m = *impl_;
  m.attributes = std::move(attributes);
  double bboxDiagonal = -1.0;  // of the planning samples; with reused grids, of the vertices (below)
  if (options.grids) {
    if (options.grids->size() != model.faces.size())
      throw std::invalid_argument("tessellation: " + std::to_string(options.grids->size()) + " grids for " +
                                  std::to_string(model.faces.size()) + " faces");
    m.grids = *options.grids;
    m.tolerance = options.chordalTolerance;
  } else {
    GridPlan plan = planFaceGrids(model, options);
    checkMemoryBudget(plan, m.attributes.size(), options);
    m.tolerance = plan.tolerance;
    m.capped = plan.capped;
    bboxDiagonal = plan.bboxDiagonal;
    m.grids = std::move(plan.grids);
  }
  const std::vector<BrepFaceMesh> brep = meshBrepFaces(model, m.grids, m.tolerance, options);
  const CandidateSet set = gatherCandidates(model, m.grids, options.threads, brep);
  Evaluated ev;
  auto evaluate = [&](int threads) {
    TessellationOptions o = options;
    o.threads = threads;
    evaluateCandidates(model, set.candidates, m.attributes, o, ev);
    // Points of B-rep edges take the edge's position, the same on every face along it (watertight).
    for (const auto& [k, p] : set.edgePositions) ev.position[k] = p;
  };
  std::vector<char> referenced;
  std::vector<std::uint32_t> candidateOfVertex;
  if (set.allBrep && bboxDiagonal >= 0.0) {
    // Every vertex position is known from the faces' meshes, so the triangles and the OpenMesh connectivity
    // (serial) need no evaluation: on two threads or more one builds them while the others evaluate the
    // attributes. The same positions pick the triangles on any thread count (deterministic).
    auto connect = [&] {
      const std::vector<std::uint32_t> tri =
          collectTriangles(model, m.grids, set, set.brepPoints, bboxDiagonal, referenced);
      candidateOfVertex = buildConnectivity(m, set.candidates, tri, referenced);
      tagEdges(m, model, set, candidateOfVertex);
    };
    const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
    if (threads < 2) {
      evaluate(1);
      connect();
    } else {
      // This thread builds the connectivity (the mesh it allocates stays in the result, and is freed by whoever
      // frees the result, not handed between threads); a helper evaluates into arrays sized here. Bodies of
      // parallelInvoke must not throw: an exception (allocation) comes back to this thread.
      ev.position.resize(set.candidates.size());
      ev.normal.resize(set.candidates.size());
      ev.values.resize(set.candidates.size() * m.attributes.size());
      std::exception_ptr failed[2];
      auto guarded = [&failed](int k, auto&& body) {
        try {
          body();
        } catch (...) {
          failed[k] = std::current_exception();
        }
      };
      parallelInvoke(
          threads, [&] { guarded(0, connect); }, [&] { guarded(1, [&] { evaluate(threads - 1); }); });
      for (const std::exception_ptr& e : failed)
        if (e) std::rethrow_exception(e);
    }
    fillVertexData(m, set.candidates, ev, candidateOfVertex);
    computeShadingNormals(m, options.threads);
    return;
  }
  evaluate(options.threads);
  if (bboxDiagonal < 0.0) {
    glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
    for (const glm::dvec3& p : ev.position)
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
    bboxDiagonal = lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
  }
  const std::vector<std::uint32_t> tri = collectTriangles(model, m.grids, set, ev.position, bboxDiagonal, referenced);
  candidateOfVertex = buildConnectivity(m, set.candidates, tri, referenced);
  fillVertexData(m, set.candidates, ev, candidateOfVertex);
  tagEdges(m, model, set, candidateOfVertex);
  computeShadingNormals(m, options.threads);
}

Tessellation::~Tessellation() = default;
Tessellation::Tessellation(Tessellation&&) noexcept = default;
Tessellation& Tessellation::operator=(Tessellation&&) noexcept = default;

std::size_t Tessellation::vertexCount() const { return impl_->mesh.n_vertices(); }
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
std::optional<std::size_t> Tessellation::attributeIndex(Attribute a) const {
  for (size_t i = 0; i < impl_->attributes.size(); ++i)
    if (impl_->attributes[i] == a) return i;
  return std::nullopt;
}
std::size_t Tessellation::addField(const std::string& name, const ScalarField& field, std::span<const int> modelFaces,
                                   int threads) {
  Impl& m = *impl_;
  OpenMesh::VPropHandleT<float> handle;
  m.mesh.add_property(handle, "field:" + name);
  std::vector<float>& out = m.mesh.property(handle).data_vector();
  const std::vector<glm::dvec3>& p = positions();
  parallelFor(out.size(), threads, [&](size_t k) {
    SurfaceLocation at = location(k);
    if (!modelFaces.empty()) at.face = modelFaces[static_cast<size_t>(at.face)];
    out[k] = static_cast<float>(field.evaluate(at, p[k]));
  });
  m.fieldValues.push_back(handle);
  m.fieldNames.push_back(name);
  return m.fieldNames.size() - 1;
}
const std::vector<std::string>& Tessellation::fieldNames() const { return impl_->fieldNames; }
const std::vector<float>& Tessellation::fieldValues(std::size_t i) const {
  return impl_->mesh.property(impl_->fieldValues.at(i)).data_vector();
}
const std::vector<std::uint32_t>& Tessellation::triangles() const { return impl_->triangles; }
const std::vector<TessellationEdge>& Tessellation::edges() const { return impl_->edges; }
const FaceGrid& Tessellation::faceGrid(int face) const { return impl_->grids.at(static_cast<size_t>(face)); }
int Tessellation::faceCount() const { return static_cast<int>(impl_->grids.size()); }
double Tessellation::effectiveTolerance() const { return impl_->tolerance; }
bool Tessellation::capped() const { return impl_->capped; }

}  // namespace ab
