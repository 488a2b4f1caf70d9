// Steps 4 to 6 of the tessellation: the OpenMesh mesh built from the candidates and triangles that
// tessellation_candidates.cpp chose, its vertex properties filled from the evaluation, its edges tagged and
// its shading normals computed. Kept apart because this is the only part that needs OpenMesh's
// connectivity (edge boundaries, vertex neighbourhoods), after every vertex and triangle is decided.
#include "geometry/tessellation/internal/tessellation_mesh.h"

#include "base/parallel_for.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace ab {
namespace tessellation_detail {
namespace {

EdgeTag gridEdgeTag(const FaceGrid& g, const Candidate& p, const Candidate& q) {
  auto lineTag = [](const std::vector<bool>& isBreak, size_t line) {
    if (!isBreak[line]) return EdgeTag::Interior;
    return line == 0 || line + 1 == isBreak.size() ? EdgeTag::PatchBoundary : EdgeTag::SpanBoundary;
  };
  if (p.b == q.b) return lineTag(g.vIsBreak, p.b);  // along u on the line v = g.v[b]
  if (p.a == q.a) return lineTag(g.uIsBreak, p.a);
  return EdgeTag::Interior;  // cell diagonal
}

// A usable exact normal: every component finite.
bool finiteNormal(const glm::dvec3& n) { return std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z); }

// `sum` made unit length; +z where it has none (no neighbour, degenerate triangles).
glm::vec3 unitOrUp(const glm::dvec3& sum) {
  const double len = glm::length(sum);
  return len > 0 && std::isfinite(len) ? glm::vec3(sum / len) : glm::vec3(0.0f, 0.0f, 1.0f);
}

glm::vec3 averagedNormal(const TriMesh& mesh, TriMesh::VertexHandle vh, const std::vector<glm::dvec3>& normal,
                         const std::vector<glm::dvec3>& position) {
  glm::dvec3 sum(0.0);
  for (TriMesh::VertexHandle nb : mesh.vv_range(vh)) {
    const glm::dvec3& n = normal[static_cast<size_t>(nb.idx())];
    if (finiteNormal(n)) sum += n;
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
  return unitOrUp(sum);
}

// The tag of mesh edge eh between the vertices of candidates p and q.
EdgeTag edgeTag(const MeshData& m, const SurfaceModel& model, const CandidateSet& set, TriMesh::EdgeHandle eh,
                std::uint32_t p, std::uint32_t q) {
  const Candidate& ca = set.candidates[p];
  const Candidate& cb = set.candidates[q];
  const size_t f = static_cast<size_t>(ca.face);
  if (ca.a == kFree || cb.a == kFree)  // B-rep face: its loops bound it, knot lines were constrained
    return m.mesh.is_boundary(eh) ? EdgeTag::PatchBoundary
           : std::binary_search(set.knotPairs.begin(), set.knotPairs.end(), std::pair{std::min(p, q), std::max(p, q)})
               ? EdgeTag::SpanBoundary
               : EdgeTag::Interior;
  EdgeTag tag = gridEdgeTag(m.grids[f], ca, cb);
  // Trim boundaries, and the cut through cells with an undefined corner (the only anti-diagonals), bound
  // the face too.
  const bool antiDiagonal = ca.a != cb.a && ca.b != cb.b && (ca.a < cb.a) != (ca.b < cb.b);
  if ((antiDiagonal || !model.faces[f].trims.empty()) && m.mesh.is_boundary(eh)) tag = EdgeTag::PatchBoundary;
  return tag;
}

// computeShadingNormals without OpenMesh's connectivity: the exact normal where finite; elsewhere the sum of the
// distinct neighbours' finite normals (neighbours in index order), or of the adjacent triangles' area normals.
std::vector<glm::vec3> triangleListShadingNormals(const std::vector<std::uint32_t>& tri,
                                                  const std::vector<glm::dvec3>& normal,
                                                  const std::vector<glm::dvec3>& position) {
  std::vector<glm::vec3> out(normal.size());
  std::vector<std::uint32_t> undefined;
  for (size_t k = 0; k < normal.size(); ++k)
    if (finiteNormal(normal[k]))
      out[k] = glm::vec3(normal[k]);
    else
      undefined.push_back(static_cast<std::uint32_t>(k));
  if (undefined.empty()) return out;
  std::vector<std::int64_t> slot(normal.size(), -1);
  for (size_t i = 0; i < undefined.size(); ++i) slot[undefined[i]] = static_cast<std::int64_t>(i);
  std::vector<std::vector<std::uint32_t>> triangles(undefined.size());  // each undefined vertex's triangles
  for (size_t t = 0; t + 2 < tri.size(); t += 3)
    for (int k = 0; k < 3; ++k)
      if (slot[tri[t + k]] >= 0)
        triangles[static_cast<size_t>(slot[tri[t + k]])].push_back(static_cast<std::uint32_t>(t));
  for (size_t i = 0; i < undefined.size(); ++i) {
    const std::uint32_t vertex = undefined[i];
    std::vector<std::uint32_t> neighbours;
    for (std::uint32_t t : triangles[i])
      for (int k = 0; k < 3; ++k)
        if (tri[t + k] != vertex) neighbours.push_back(tri[t + k]);
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    glm::dvec3 sum(0.0);
    for (std::uint32_t nb : neighbours)
      if (finiteNormal(normal[nb])) sum += normal[nb];
    if (!(glm::length(sum) > 0))
      for (std::uint32_t t : triangles[i])
        sum += glm::cross(position[tri[t + 1]] - position[tri[t]], position[tri[t + 2]] - position[tri[t]]);
    out[vertex] = unitOrUp(sum);
  }
  return out;
}

// Below this count a second thread costs more to start than it saves (a few operations per vertex).
constexpr size_t kNormalsPerThread = 8192;

}  // namespace

std::vector<std::uint32_t> buildConnectivity(MeshData& m, const std::vector<Candidate>& candidates,
                                             const std::vector<std::uint32_t>& tri, const std::vector<char>& referenced,
                                             bool connect) {
  TriMesh& mesh = m.mesh;
  m.connected = connect;
  // Referenced candidates are the vertices, in candidate order (their properties are filled later, per property
  // array, once all vertices exist).
  std::vector<std::uint32_t> vertexOf(candidates.size(), 0), candidateOfVertex;
  for (size_t k = 0; k < candidates.size(); ++k)
    if (referenced[k]) {
      vertexOf[k] = static_cast<std::uint32_t>(candidateOfVertex.size());
      candidateOfVertex.push_back(static_cast<std::uint32_t>(k));
    }
  if (!connect) {
    // The vertices (the properties' size) and the triangle list; no faces, no half-edges.
    mesh.resize(candidateOfVertex.size(), 0, 0);
    m.triangles.resize(tri.size());
    for (size_t t = 0; t < tri.size(); ++t) m.triangles[t] = vertexOf[tri[t]];
    return candidateOfVertex;
  }
  const size_t referencedCount = candidateOfVertex.size();
  mesh.reserve(referencedCount, referencedCount + tri.size() / 3 + 1, tri.size() / 3);  // Euler, with slack
  for (size_t k = 0; k < referencedCount; ++k) mesh.add_vertex(TriMesh::Point(0.0, 0.0, 0.0));
  auto addVertex = [&](std::uint32_t k) {  // a copy of candidate k for a triangle OpenMesh cannot link
    const TriMesh::VertexHandle vh = mesh.add_vertex(TriMesh::Point(0.0, 0.0, 0.0));
    candidateOfVertex.push_back(k);
    return vh;
  };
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

void fillVertexData(MeshData& m, const std::vector<Candidate>& candidates, Evaluated& ev,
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
  bool identity = candidateOfVertex.size() == ev.position.size() && ev.normal.size() == ev.position.size();
  for (size_t vertex = 0; identity && vertex < candidateOfVertex.size(); ++vertex)
    identity = candidateOfVertex[vertex] == vertex;
  if (identity) {
    position.swap(ev.position);
    normal.swap(ev.normal);
  }
  for (size_t vertex = 0; vertex < candidateOfVertex.size(); ++vertex) {
    const std::uint32_t k = candidateOfVertex[vertex];
    const Candidate& c = candidates[k];
    if (!identity) {
      position[vertex] = ev.position[k];
      normal[vertex] = ev.normal[k];
    }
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

void tagEdges(MeshData& m, const SurfaceModel& model, const CandidateSet& set,
              const std::vector<std::uint32_t>& candidateOfVertex) {
  if (!m.connected) return;  // no edges asked for
  TriMesh& mesh = m.mesh;
  mesh.add_property(m.tag, "tag");
  m.edges.reserve(mesh.n_edges());
  for (TriMesh::EdgeHandle eh : mesh.edges()) {
    const TriMesh::HalfedgeHandle he = mesh.halfedge_handle(eh, 0);
    std::uint32_t a = static_cast<std::uint32_t>(mesh.from_vertex_handle(he).idx());
    std::uint32_t b = static_cast<std::uint32_t>(mesh.to_vertex_handle(he).idx());
    const EdgeTag tag = edgeTag(m, model, set, eh, candidateOfVertex[a], candidateOfVertex[b]);
    mesh.property(m.tag, eh) = tag;
    if (a > b) std::swap(a, b);
    m.edges.push_back({a, b, tag});
  }
}

void computeShadingNormals(MeshData& m, int threads) {
  TriMesh& mesh = m.mesh;
  const std::vector<glm::dvec3>& normal = mesh.property(m.normal).data_vector();
  const std::vector<glm::dvec3>& position = mesh.property(m.position).data_vector();
  if (!m.connected) {
    m.shadingNormals = triangleListShadingNormals(m.triangles, normal, position);
    return;
  }
  m.shadingNormals.resize(mesh.n_vertices());
  parallelFor(mesh.n_vertices(), mesh.n_vertices() < 2 * kNormalsPerThread ? 1 : threads, [&](size_t k) {
    const glm::dvec3& n = normal[k];
    m.shadingNormals[k] = finiteNormal(n)
                              ? glm::vec3(n)
                              : averagedNormal(mesh, mesh.vertex_handle(static_cast<unsigned>(k)), normal, position);
  });
}

void releaseConnectivity(MeshData& m) {
  m.vertexCount = m.mesh.n_vertices();
  m.mesh.remove_property(m.tag);
  std::vector<TriMesh::Point>().swap(m.mesh.property(m.mesh.points_pph()).data_vector());
  m.mesh.clean();
}

}  // namespace tessellation_detail
}  // namespace ab
