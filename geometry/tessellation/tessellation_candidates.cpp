// Steps 1 to 3 of the tessellation: which vertices the mesh takes (the grid points that kept triangles
// use, trimmed faces' outside ones moved onto their loops, and the B-rep faces' own vertices), what is
// evaluated there, and the triangles over them. Kept apart from the OpenMesh side (tessellation_mesh.cpp):
// everything here is plain arrays indexed by candidate, decided before any mesh exists.
#include "geometry/tessellation/internal/tessellation_candidates.h"

#include "base/parallel_for.h"
#include "base/progress.h"
#include "geometry/brep/trim_region.h"
#include "geometry/tessellation/internal/tessellation_density.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <span>

namespace ab {
namespace tessellation_detail {
namespace {

// Which of the two triangles of each cell (cell (a,b) at a + b*(NU-1), triangle t at 2*cell+t) is kept:
// none in the zero-width cells of seams; elsewhere all on untrimmed faces, and on trimmed ones those with
// a corner or the (u,v) centroid inside the trimmed region. The outside corners of kept triangles are
// then snapped onto the loops, and as a dropped triangle has all corners outside, every boundary edge the
// trim creates ends on the loops.
std::vector<char> keptTriangles(const ModelFace& face, const FaceGrid& g, int threads) {
  const size_t nu = g.u.size(), cu = nu - 1, cv = g.v.size() - 1;
  std::vector<char> keep(2 * cu * cv, 1), inside;
  const bool trimmed = !face.trims.empty();
  // Threads only for the point-in-loops tests of a trimmed face with rows enough: an untrimmed face's cells need
  // a comparison each, which a thread start per face (52k of them on a 124k-face mesh, 2 s) far outweighs.
  constexpr size_t kRowsPerThread = 8;
  if (!trimmed || cv < 2 * kRowsPerThread) threads = 1;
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

// The B-rep faces' part, sized once (grid faces add theirs as they come).
void reserveBrepCandidates(CandidateSet& out, const std::vector<BrepFaceMesh>& brep) {
  size_t vertices = 0, knotEdges = 0;
  for (const BrepFaceMesh& mesh : brep)
    if (mesh.ok) vertices += mesh.vertices.size(), knotEdges += mesh.knotEdges.size();
  out.candidates.reserve(vertices);
  out.brepPoints.reserve(vertices);
  out.edgePositions.reserve(vertices);
  out.knotPairs.reserve(knotEdges);
}

// Grid points outside the trimmed region that kept triangles use move onto the nearest trim point, so
// the mesh boundary follows the loop instead of the grid's staircase. `cu`, `cv`: the grid's cell counts.
void snapOntoTrims(const ModelFace& face, size_t cu, size_t cv, std::span<Candidate> candidates) {
  if (face.trims.empty()) return;
  const glm::dvec2 cell((face.domain.u1 - face.domain.u0) / cu, (face.domain.v1 - face.domain.v0) / cv);
  for (Candidate& c : candidates) {
    if (insideTrimmedRegion(face, c.u, c.v)) continue;
    const glm::dvec2 p = closestTrimPoint(face, {c.u, c.v}, cell);
    c.u = std::clamp(p.x, face.domain.u0, face.domain.u1);
    c.v = std::clamp(p.y, face.domain.v0, face.domain.v1);
  }
}

// A face meshed on its grid: its kept triangles, and the grid vertices they use as candidates, in grid order.
void addGridCandidates(CandidateSet& out, const ModelFace& face, const FaceGrid& g, size_t f, int threads) {
  const size_t nu = g.u.size(), cu = nu - 1, cv = g.v.size() - 1;
  std::vector<char>& keep = out.keep[f];
  std::vector<Candidate>& candidates = out.candidates;
  keep = keptTriangles(face, g, threads);
  std::vector<char> used(nu * (cv + 1), 0);
  for (size_t b = 0; b < cv; ++b)
    for (size_t a = 0; a < cu; ++a)
      for (int t = 0; t < 2; ++t)
        if (keep[2 * (a + b * cu) + t])
          for (const auto& c : kCorner[t]) used[(a + c[0]) + (b + c[1]) * nu] = 1;
  out.candidateOf[f].assign(used.size(), -1);
  const size_t firstCandidate = candidates.size();
  for (size_t k = 0; k < used.size(); ++k)
    if (used[k]) {
      out.candidateOf[f][k] = static_cast<std::int64_t>(candidates.size());
      const std::uint32_t a = static_cast<std::uint32_t>(k % nu), b = static_cast<std::uint32_t>(k / nu);
      candidates.push_back({static_cast<std::int32_t>(f), a, b, g.u[a], g.v[b]});
    }
  out.brepPoints.resize(candidates.size(), glm::dvec3(std::numeric_limits<double>::quiet_NaN()));
  snapOntoTrims(face, cu, cv, std::span<Candidate>(candidates).subspan(firstCandidate));
}

// collectTriangles' output as it grows, over the candidates' evaluated positions.
class TriangleCollector {
 public:
  TriangleCollector(const std::vector<Candidate>& candidates, const std::vector<glm::dvec3>& position, double eps,
                    std::vector<std::uint32_t>& tri, std::vector<char>& referenced)
      : candidates_(candidates), position_(position), eps_(eps), tri_(tri), referenced_(referenced) {}

  // The kept triangles of a grid face's cells (`cand`: its grid vertices' candidates).
  void addGridFace(const FaceGrid& g, const std::vector<std::int64_t>& cand, const std::vector<char>& keep,
                   bool trimmed) {
    const size_t nu = g.u.size(), cu = nu - 1, cv = g.v.size() - 1;
    for (size_t b = 0; b < cv; ++b)
      for (size_t a = 0; a < cu; ++a) {
        const size_t cell = a + b * cu;
        // Corners 00, 10, 11, 01 (counter-clockwise).
        const std::int64_t c[4] = {cand[a + b * nu], cand[a + 1 + b * nu], cand[a + 1 + (b + 1) * nu],
                                   cand[a + (b + 1) * nu]};
        addCell(c, keep[2 * cell], keep[2 * cell + 1], trimmed);
      }
  }

  // A triangle unless it collapses to a segment or, `snapped`, folds over in (u,v).
  void emit(const std::int64_t (&idx)[3], bool snapped) {
    auto same = [&](int i, int j) { return glm::length(position_[idx[i]] - position_[idx[j]]) <= eps_; };
    if (same(0, 1) || same(1, 2) || same(0, 2)) return;
    if (snapped) {  // snapping may fold a triangle over in (u,v): leave those out
      const Candidate &p = candidates_[idx[0]], &q = candidates_[idx[1]], &r = candidates_[idx[2]];
      if (!((q.u - p.u) * (r.v - p.v) - (r.u - p.u) * (q.v - p.v) > 0)) return;
    }
    for (std::int64_t i : idx) {
      tri_.push_back(static_cast<std::uint32_t>(i));
      referenced_[static_cast<size_t>(i)] = 1;
    }
  }

 private:
  bool defined(std::int64_t k) const {
    const glm::dvec3& p = position_[static_cast<size_t>(k)];
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  }

  // One cell, corners `c`, its two triangles kept or not.
  void addCell(const std::int64_t (&c)[4], bool keepFirst, bool keepSecond, bool trimmed) {
    int undefinedCorner = -1, undefinedCount = 0;
    for (int k = 0; k < 4; ++k)
      if (c[k] >= 0 && !defined(c[k])) {
        undefinedCorner = k;
        ++undefinedCount;
      }
    if (undefinedCount == 0) {
      if (keepFirst) emit({c[0], c[1], c[2]}, trimmed);
      if (keepSecond) emit({c[0], c[2], c[3]}, trimmed);
    } else if (undefinedCount == 1 && keepFirst && keepSecond) {
      const int k = undefinedCorner;
      emit({c[(k + 1) % 4], c[(k + 2) % 4], c[(k + 3) % 4]}, trimmed);
    }
  }

  const std::vector<Candidate>& candidates_;
  const std::vector<glm::dvec3>& position_;
  const double eps_;
  std::vector<std::uint32_t>& tri_;
  std::vector<char>& referenced_;
};

}  // namespace

CandidateSet gatherCandidates(const SurfaceModel& model, const std::vector<FaceGrid>& grids, int threads,
                              const std::vector<BrepFaceMesh>& brep) {
  CandidateSet out;
  out.keep.resize(model.faces.size());
  out.candidateOf.resize(model.faces.size());
  out.brepTriangles.resize(model.faces.size());
  reserveBrepCandidates(out, brep);
  for (size_t f = 0; f < model.faces.size(); ++f) {
    if (brep[f].ok) {  // no grid triangles (collectTriangles takes the face's own)
      addBrepCandidates(out, brep[f], static_cast<std::int32_t>(f));
      continue;
    }
    out.allBrep = false;
    addGridCandidates(out, model.faces[f], grids[f], f, threads);
  }
  if (out.candidates.size() >= std::numeric_limits<std::uint32_t>::max())
    throw TessellationLimitError(TessellationLimitError::Limit::Triangles,
                                 "too many vertices for 32-bit indices: lower the triangle cap");
  return out;
}

void evaluateCandidates(const SurfaceModel& model, const std::vector<Candidate>& candidates,
                        const std::vector<Attribute>& attributes, const std::vector<glm::dvec4>& params,
                        const TessellationOptions& options, Evaluated& ev) {
  const size_t nattr = attributes.size();
  ev.position.resize(candidates.size());
  ev.normal.resize(candidates.size());
  ev.values.resize(candidates.size() * nattr);
  std::vector<SurfaceLocation> where(candidates.size());
  for (size_t k = 0; k < candidates.size(); ++k) where[k] = {candidates[k].face, candidates[k].u, candidates[k].v};
  const ProgressPhase progress(options.progress, "tessellating: vertices", candidates.size());
  evaluateAttributes(
      model, where, options.threads,
      [&](size_t first, std::span<const GeometricAttributes> values) {
        progress.tick(values.size());
        for (size_t j = 0; j < values.size(); ++j) {
          const size_t k = first + j;
          const GeometricAttributes& a = values[j];
          ev.position[k] = a.point;
          ev.normal[k] = a.normal;
          for (size_t i = 0; i < nattr; ++i)
            ev.values[k * nattr + i] = static_cast<float>(a.value(attributes[i], params[i]));
        }
      },
      options.evaluation);
}

std::vector<std::uint32_t> collectTriangles(const SurfaceModel& model, const std::vector<FaceGrid>& grids,
                                            const CandidateSet& set, const std::vector<glm::dvec3>& position,
                                            double bboxDiagonal, std::vector<char>& referenced) {
  // A cell with one undefined corner (outside a Loop triangle's s + t <= 1, or a NaN from
  // any surface whose domain is not a rectangle) keeps the triangle of its other three corners; triangles
  // collapsed to a segment (cells at poles and collapsed edges) are left out.
  const double eps = 1e-12 * std::max(bboxDiagonal, 1e-300);
  std::vector<std::uint32_t> tri;
  referenced.assign(set.candidates.size(), 0);
  TriangleCollector out(set.candidates, position, eps, tri, referenced);
  for (size_t f = 0; f < model.faces.size(); ++f) {
    if (!set.keep[f].empty()) out.addGridFace(grids[f], set.candidateOf[f], set.keep[f], !model.faces[f].trims.empty());
    const std::vector<std::uint32_t>& brep = set.brepTriangles[f];
    for (size_t t = 0; t + 2 < brep.size(); t += 3) out.emit({brep[t], brep[t + 1], brep[t + 2]}, false);
  }
  return tri;
}

}  // namespace tessellation_detail
}  // namespace ab
