// The B-rep mesher's face half: one face's constrained Delaunay triangulation in (u,v), from the edge points
// that brep_edges.cpp picked (shared with the neighbouring faces), the face's grid points inside its loops
// and its knot lines, refined until the chordal error fits. Each face is meshed on its own, in parallel with
// the others, so its scratch is kept per thread.
#include "geometry/tessellation/internal/brep_face_mesh.h"
#include "geometry/tessellation/internal/brep_mesh_shared.h"

#include "geometry/brep/uv_triangulation.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <span>

namespace ab {
namespace {

using Vertex = BrepFaceMesh::Vertex;

// The refinement's chordal error at the midpoint of each mesh edge (a, b), kept for the face: an inner edge
// belongs to two triangles, and a triangle that is split leaves its neighbours' edges to the new ones, so
// each midpoint is evaluated once rather than once per triangle and round. Open addressing over the sorted
// pair (a face has a few hundred edges; std::unordered_map would allocate per edge).
class EdgeErrors {
 public:
  void reset(std::size_t expected) {
    std::size_t size = 64;
    while (size < 2 * expected) size *= 2;
    keys_.assign(size, kEmpty);
    values_.resize(size);
    count_ = 0;
  }
  // The stored error of edge (a, b), or the one `compute` gives, then stored.
  template <class Compute>
  double get(std::uint32_t a, std::uint32_t b, const Compute& compute) {
    if (2 * (count_ + 1) > keys_.size()) grow();
    const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    std::size_t i = slot(key);
    for (; keys_[i] != kEmpty; i = (i + 1) & (keys_.size() - 1))
      if (keys_[i] == key) return values_[i];
    keys_[i] = key;
    ++count_;
    return values_[i] = compute();
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  std::size_t slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & (keys_.size() - 1);
  }
  void grow() {
    std::vector<std::uint64_t> keys(2 * keys_.size(), kEmpty);
    std::vector<double> values(keys.size());
    keys.swap(keys_), values.swap(values_);
    for (std::size_t k = 0; k < keys.size(); ++k)
      if (keys[k] != kEmpty) {
        std::size_t i = slot(keys[k]);
        while (keys_[i] != kEmpty) i = (i + 1) & (keys_.size() - 1);
        keys_[i] = keys[k], values_[i] = values[k];
      }
  }
  std::vector<std::uint64_t> keys_;
  std::vector<double> values_;
  std::size_t count_ = 0;
};

// The triangulation runs in (u * sx, v * sy) with sx, sy the median |Su|, |Sv| over the grid, so that
// "Delaunay" means well-shaped in 3D rather than in a stretched parameter plane (a cylinder's angle
// against its height).
glm::dvec2 metricScale(const Surface& surface, const FaceGrid& g) {
  // Scratch kept per thread (every face asks): faces after the first allocate nothing here.
  thread_local std::vector<double> su, sv, us, vs;
  thread_local std::vector<SurfaceSample> grid;
  su.clear(), sv.clear(), us.clear(), vs.clear();
  // At most 5 x 5 samples: a median, not an integral, and per face a fixed cost next to faces of a few triangles.
  const std::size_t stepU = std::max<std::size_t>(1, g.u.size() / 4), stepV = std::max<std::size_t>(1, g.v.size() / 4);
  for (std::size_t c = 0; c < g.u.size(); c += stepU) us.push_back(g.u[c]);
  for (std::size_t r = 0; r < g.v.size(); r += stepV) vs.push_back(g.v[r]);
  grid.resize(us.size() * vs.size());
  surface.evaluateGrid(us, vs, grid);
  for (const SurfaceSample& s : grid) {
    const double a = glm::length(s.su), b = glm::length(s.sv);
    if (std::isfinite(a) && a > 0) su.push_back(a);
    if (std::isfinite(b) && b > 0) sv.push_back(b);
  }
  auto median = [](std::vector<double>& x) {
    if (x.empty()) return 1.0;
    std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2), x.end());
    return x[x.size() / 2];
  };
  return {median(su), median(sv)};
}

// The planned grid splits each direction only as its own curvature needs, so a cylinder keeps one cell
// along its straight lines, a sliver in 3D; the triangulation needs interior points there. Cells wider (in
// the metric above) than twice the other direction's median cell are split evenly; new lines are not
// span breaks.
// `out` is overwritten (its storage reused), and returned.
const FaceGrid& roundedCells(const FaceGrid& g, const glm::dvec2& metric, FaceGrid& out) {
  thread_local std::vector<double> w;  // scratch kept per thread (every face asks)
  auto medianCell = [](const std::vector<double>& x, double scale) {
    w.clear();
    for (std::size_t i = 0; i + 1 < x.size(); ++i)
      if (x[i + 1] > x[i]) w.push_back((x[i + 1] - x[i]) * scale);
    if (w.empty()) return HUGE_VAL;
    std::nth_element(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(w.size() / 2), w.end());
    return w[w.size() / 2];
  };
  auto split = [](const std::vector<double>& x, const std::vector<bool>& isBreak, double scale, double target,
                  std::vector<double>& outX, std::vector<bool>& outBreak) {
    constexpr double kMaxLines = 2048;
    outX.clear(), outBreak.clear();
    for (std::size_t i = 0; i < x.size(); ++i) {
      outX.push_back(x[i]);
      outBreak.push_back(isBreak[i]);
      if (i + 1 == x.size() || !(x[i + 1] > x[i])) continue;
      const double pieces = std::min(kMaxLines, std::ceil((x[i + 1] - x[i]) * scale / target));
      for (int k = 1; k < static_cast<int>(pieces); ++k) {
        outX.push_back(x[i] + (x[i + 1] - x[i]) * k / pieces);
        outBreak.push_back(false);
      }
    }
  };
  const double cu = medianCell(g.u, metric.x), cv = medianCell(g.v, metric.y);
  split(g.u, g.uIsBreak, metric.x, std::isfinite(cv) ? 2 * cv : HUGE_VAL, out.u, out.uIsBreak);
  split(g.v, g.vIsBreak, metric.y, std::isfinite(cu) ? 2 * cu : HUGE_VAL, out.v, out.vIsBreak);
  return out;
}

// Grid points that lie inside the loops and farther than kClearance cells from them (closer ones would
// make slivers against the boundary points); their ids in the triangulation or -1.
constexpr double kClearance = 0.35;

// `id` is overwritten (its storage reused).
void insertGridPoints(std::span<const std::vector<Vertex>> loops, const FaceGrid& g, const glm::dvec2& metric,
                      UvTriangulation& cdt, std::vector<Vertex>& vertices, std::vector<std::int64_t>& id) {
  const std::size_t nu = g.u.size(), nv = g.v.size();
  id.assign(nu * nv, -1);
  if (nu < 2 || nv < 2) return;
  auto spacing = [](const std::vector<double>& x, std::size_t i) {
    const double before = i > 0 ? x[i] - x[i - 1] : HUGE_VAL, after = i + 1 < x.size() ? x[i + 1] - x[i] : HUGE_VAL;
    return std::min(before, after);
  };
  // Scratch kept per thread (rows keep their storage from face to face).
  thread_local std::vector<char> near;
  thread_local std::vector<std::vector<double>> crossings;
  near.assign(nu * nv, 0);
  if (crossings.size() < nv) crossings.resize(nv);
  for (std::size_t r = 0; r < nv; ++r) crossings[r].clear();
  for (const std::vector<Vertex>& loop : loops)
    for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
      const glm::dvec2 a(loop[j].u, loop[j].v), b(loop[i].u, loop[i].v);
      // Crossings with each grid row (half-open rule, so a shared vertex counts once).
      const double vlo = std::min(a.y, b.y), vhi = std::max(a.y, b.y);
      for (auto r = std::lower_bound(g.v.begin(), g.v.end(), vlo); r != g.v.end() && *r <= vhi; ++r)
        if ((a.y > *r) != (b.y > *r))
          crossings[static_cast<std::size_t>(r - g.v.begin())].push_back(a.x + (*r - a.y) / (b.y - a.y) * (b.x - a.x));
      // Grid points near the segment: within one line of its bounding box.
      const std::size_t a0 = static_cast<std::size_t>(std::max<std::ptrdiff_t>(
                            0, std::lower_bound(g.u.begin(), g.u.end(), std::min(a.x, b.x)) - g.u.begin() - 1)),
                        a1 = std::min<std::size_t>(
                            nu - 1, static_cast<std::size_t>(
                                        std::upper_bound(g.u.begin(), g.u.end(), std::max(a.x, b.x)) - g.u.begin())),
                        b0 = static_cast<std::size_t>(std::max<std::ptrdiff_t>(
                            0, std::lower_bound(g.v.begin(), g.v.end(), vlo) - g.v.begin() - 1)),
                        b1 = std::min<std::size_t>(
                            nv - 1,
                            static_cast<std::size_t>(std::upper_bound(g.v.begin(), g.v.end(), vhi) - g.v.begin()));
      for (std::size_t r = b0; r <= b1; ++r)
        for (std::size_t c = a0; c <= a1; ++c) {
          if (near[c + r * nu]) continue;  // already near a segment (neighbouring segments' boxes overlap)
          const glm::dvec2 scale(spacing(g.u, c), spacing(g.v, r)), q(g.u[c], g.v[r]);
          const glm::dvec2 pa = (a - q) / scale, pb = (b - q) / scale, ab = pb - pa;
          const double len2 = glm::dot(ab, ab);
          const double t = len2 > 0 ? std::clamp(-glm::dot(pa, ab) / len2, 0.0, 1.0) : 0.0;
          if (glm::length(pa + t * ab) < kClearance) near[c + r * nu] = 1;
        }
    }
  for (std::size_t r = 0; r < nv; ++r) {
    std::vector<double>& xs = crossings[r];
    std::sort(xs.begin(), xs.end());
    if (r > 0 && !(g.v[r] > g.v[r - 1])) continue;  // zero-width seam rows
    for (std::size_t c = 0; c < nu; ++c) {
      if (near[c + r * nu] || (c > 0 && !(g.u[c] > g.u[c - 1]))) continue;
      const std::size_t left = static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), g.u[c]) - xs.begin());
      if (left % 2 == 0) continue;  // even crossings to the left: outside
      const std::uint32_t k = cdt.insertPoint(glm::dvec2(g.u[c], g.v[r]) * metric);
      if (k == vertices.size()) vertices.push_back({g.u[c], g.v[r], false, glm::dvec3(0.0)});
      id[c + r * nu] = k;
    }
  }
}

// A boundary segment: (edge, index into its edge points: the segment from point q to q+1).
using Segment = std::pair<int, std::uint32_t>;

// The face's boundary loops of 3 points or more, as polygons of edge points, and per point the segment it
// starts. In storage kept per thread (meshBrepFace runs once per face, never nested), so that faces after
// the first allocate none of it: the spans hold until the thread's next call.
struct FaceLoops {
  std::span<const std::vector<Vertex>> points;
  std::span<const std::vector<Segment>> owners;
};

// Each edge gives all its points but the last, which is the next edge's first.
void appendLoopEdge(const LoopEdge& le, const KnotClippedEdges& edges,
                    const std::vector<std::vector<std::uint32_t>>& edgePoints, std::vector<Vertex>& pts,
                    std::vector<Segment>& own) {
  const ModelEdge& e = edges[static_cast<std::size_t>(le.edge)];
  const EdgeUse& use = e.uses[static_cast<std::size_t>(le.use)];
  const std::vector<std::uint32_t>& pick = edgePoints[static_cast<std::size_t>(le.edge)];
  for (std::size_t q = 0; q + 1 < pick.size(); ++q) {
    const std::uint32_t k = pick[le.reversed ? pick.size() - 1 - q : q];
    pts.push_back({use.uv[k].x, use.uv[k].y, true, e.points[k]});
    own.emplace_back(le.edge, static_cast<std::uint32_t>(le.reversed ? pick.size() - 2 - q : q));
  }
}

FaceLoops boundaryLoops(const ModelFace& face, const KnotClippedEdges& edges,
                        const std::vector<std::vector<std::uint32_t>>& edgePoints) {
  thread_local std::vector<std::vector<Vertex>> loopStore;
  thread_local std::vector<std::vector<Segment>> ownerStore;
  std::size_t loopCount = 0;
  for (const std::vector<LoopEdge>& loop : face.boundary) {
    if (loopStore.size() == loopCount) loopStore.emplace_back(), ownerStore.emplace_back();
    std::vector<Vertex>& pts = loopStore[loopCount];
    std::vector<Segment>& own = ownerStore[loopCount];
    pts.clear(), own.clear();
    std::size_t count = 0;
    for (const LoopEdge& le : loop) count += edgePoints[static_cast<std::size_t>(le.edge)].size();
    pts.reserve(count);
    own.reserve(count);
    for (const LoopEdge& le : loop) appendLoopEdge(le, edges, edgePoints, pts, own);
    if (pts.size() >= 3) ++loopCount;
  }
  return {{loopStore.data(), loopCount}, {ownerStore.data(), loopCount}};
}

struct Crossing {
  double at;
  std::int64_t id;  // loop point, or -1 where a loop crosses between its points (no chain to it)
};

using Triangle = std::array<std::uint32_t, 3>;

// meshBrepFace's scratch, kept per thread (it runs once per face, never nested): faces after the first
// reuse its storage.
struct FaceScratch {
  FaceGrid grid;  // the planned grid with its wide cells split (roundedCells)
  std::vector<glm::dvec2> uv;
  std::vector<std::int64_t> gridId;
  std::vector<Triangle> tris;
  std::vector<Triangle> fine, fineNow;
  std::vector<glm::dvec3> position, gap;  // gap: how far an edge point lies off this face's surface
  std::vector<std::vector<std::uint32_t>> loopIds;
  std::vector<Crossing> crossings;           // per knot line, storage shared by the lines and faces
  std::array<std::vector<double>, 2> knots;  // interior break values per axis, increasing
  EdgeErrors midpoints;
};

// One face's triangulation, built in the steps meshBrepFace calls in order: the loops, the grid points,
// the knot lines, the first triangulation, the refinement, then the result.
class FaceMesher {
 public:
  FaceMesher(const Surface& surface, const FaceGrid& planned, const FaceLoops& loops, FaceScratch& scratch,
             BrepFaceMesh& out)
      : surface_(surface),
        loops_(loops.points),
        owners_(loops.owners),
        s_(scratch),
        out_(out),
        metric_(metricScale(surface, planned)),
        grid_(roundedCells(planned, metric_, scratch.grid)),
        extent_(grid_.u.back() - grid_.u.front(), grid_.v.back() - grid_.v.front()) {}

  // The boundary loops as constraints; their points are the first vertices.
  void insertLoops() {
    if (s_.loopIds.size() < loops_.size()) s_.loopIds.resize(loops_.size());
    for (std::size_t l = 0; l < loops_.size(); ++l) {
      const std::vector<Vertex>& loop = loops_[l];
      s_.uv.clear();
      for (const Vertex& p : loop) s_.uv.push_back(glm::dvec2(p.u, p.v) * metric_);
      cdt_.insertLoop(s_.uv, s_.loopIds[l]);
      const std::vector<std::uint32_t>& ids = s_.loopIds[l];
      for (std::size_t k = 0; k < ids.size(); ++k)
        if (ids[k] == out_.vertices.size()) out_.vertices.push_back(loop[k]);
    }
  }

  void insertGridPoints() { ab::insertGridPoints(loops_, grid_, metric_, cdt_, out_.vertices, s_.gridId); }

  // Knot lines: along each interior span break, the stretches inside the loops, each a chain of
  // constraints from its entry point on the boundary through the inserted grid points on the line to its
  // exit point.
  void insertKnotLines() {
    s_.knots[0].clear(), s_.knots[1].clear();
    forEachInteriorKnot(grid_, [this](int axis, std::size_t line, double x) {
      knotLine(axis, line, x);
      s_.knots[static_cast<std::size_t>(axis)].push_back(x);
    });
  }

  // The first triangulation. Vertices CGAL made where constraints cross lie on boundary segments that the
  // neighbouring face does not split: name those segments, so that the caller refines their edges and
  // meshes again.
  void triangulate() {
    s_.position.clear(), s_.gap.clear();
    const std::size_t inserted = out_.vertices.size();
    cdt_.insideTriangles(s_.tris);
    sync();
    for (std::size_t k = inserted; k < out_.vertices.size(); ++k) nameCrossedSegments(out_.vertices[k]);
  }

  // Refinement: the chordal error at the centroid and the inner edges' midpoints, measured beyond the gap
  // that the corners' edge points already have (edge tolerance of the file), must stay within tolerance.
  // Triangles (sorted corner ids) found within tolerance, sorted; a round's finds join after the round.
  void refine(double tolerance) {
    s_.fine.clear(), s_.fineNow.clear();
    s_.midpoints.reset(3 * out_.vertices.size());
    const std::size_t budget = 4 * out_.vertices.size() + 64;
    std::size_t added = 0;
    for (int round = 0; round < 16 && added < budget; ++round) {
      if (refineRound(tolerance, budget, added) == 0) break;
      std::sort(s_.fineNow.begin(), s_.fineNow.end());
      const std::size_t before = s_.fine.size();
      s_.fine.insert(s_.fine.end(), s_.fineNow.begin(), s_.fineNow.end());
      std::inplace_merge(s_.fine.begin(), s_.fine.begin() + static_cast<std::ptrdiff_t>(before), s_.fine.end());
      s_.fineNow.clear();
      cdt_.insideTriangles(s_.tris);
      sync();
    }
  }

  // The triangles, and the mesh edges on knot lines: both ends on the same interior break (constraints split
  // by CGAL included), sorted, once each (the tessellation looks them up).
  void finish() {
    out_.triangles.reserve(3 * s_.tris.size());
    for (const Triangle& t : s_.tris) out_.triangles.insert(out_.triangles.end(), t.begin(), t.end());
    std::vector<std::pair<std::uint32_t, std::uint32_t>>& knotEdges = out_.knotEdges;
    for (const Triangle& t : s_.tris)
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = std::min(t[static_cast<std::size_t>(e)], t[static_cast<std::size_t>((e + 1) % 3)]),
                            b = std::max(t[static_cast<std::size_t>(e)], t[static_cast<std::size_t>((e + 1) % 3)]);
        const Vertex &va = out_.vertices[a], &vb = out_.vertices[b];
        if ((va.u == vb.u && std::binary_search(s_.knots[0].begin(), s_.knots[0].end(), va.u)) ||
            (va.v == vb.v && std::binary_search(s_.knots[1].begin(), s_.knots[1].end(), va.v)))
          knotEdges.emplace_back(a, b);
      }
    std::sort(knotEdges.begin(), knotEdges.end());
    knotEdges.erase(std::unique(knotEdges.begin(), knotEdges.end()), knotEdges.end());
    out_.ok = !out_.triangles.empty();
  }

 private:
  void constrain(std::int64_t a, std::int64_t b) {
    if (a < 0 || b < 0 || a == b) return;
    cdt_.insertConstraint(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
  }

  // The loops' crossings with the knot line at x on `axis`, sorted along it (by the half-open rule of
  // clipKnotLines, which put an edge point on every one).
  void findCrossings(int axis, double x) {
    std::vector<Crossing>& crossings = s_.crossings;
    crossings.clear();
    for (std::size_t l = 0; l < loops_.size(); ++l)
      for (std::size_t i = 0; i < loops_[l].size(); ++i) {
        const std::size_t j = (i + 1) % loops_[l].size();
        const glm::dvec2 a(loops_[l][i].u, loops_[l][i].v), b(loops_[l][j].u, loops_[l][j].v);
        const double ax = a[axis], bx = b[axis], aa = a[1 - axis], ba = b[1 - axis];
        if ((ax > x) == (bx > x)) continue;
        if (ax == x)
          crossings.push_back({aa, s_.loopIds[l][i]});
        else if (bx == x)
          crossings.push_back({ba, s_.loopIds[l][j]});
        else
          crossings.push_back({aa + (x - ax) / (bx - ax) * (ba - aa), -1});
      }
    std::sort(crossings.begin(), crossings.end(), [](const Crossing& p, const Crossing& q) { return p.at < q.at; });
  }

  // Grid line `line` (at x) on `axis`, a knot line: its chains from each crossing to the next.
  void knotLine(int axis, std::size_t line, double x) {
    const std::vector<double>& along = axis == 0 ? grid_.v : grid_.u;
    const std::size_t nu = grid_.u.size();
    findCrossings(axis, x);
    const std::vector<Crossing>& crossings = s_.crossings;
    for (std::size_t s = 0; s + 1 < crossings.size(); s += 2) {
      std::int64_t previous = crossings[s].id;
      for (auto it = std::upper_bound(along.begin(), along.end(), crossings[s].at);
           it != along.end() && *it < crossings[s + 1].at; ++it) {
        const std::size_t o = static_cast<std::size_t>(it - along.begin());
        const std::int64_t id = s_.gridId[axis == 0 ? line + o * nu : o + line * nu];
        if (id < 0) continue;
        constrain(previous, id);
        previous = id;
      }
      constrain(previous, crossings[s + 1].id);
    }
  }

  // A point CGAL puts on a knot constraint (a refinement point that rounds onto it splits the edge) comes
  // back through the metric scale a rounding error off the knot value: it gets the value back, so the
  // line's mesh edges stay exactly on it.
  void snapToKnot(double& x, int axis) const {
    const std::vector<double>& k = s_.knots[static_cast<std::size_t>(axis)];
    const auto it = std::lower_bound(k.begin(), k.end(), x);
    for (auto c : {it, it == k.begin() ? it : it - 1})
      if (c != k.end() && std::abs(*c - x) <= 1e-12 * (extent_[axis] + std::abs(*c))) x = *c;
  }

  // The triangulation's new points become vertices, and every new vertex gets its position and gap.
  void sync() {
    const std::vector<glm::dvec2>& uv = cdt_.points();
    for (std::size_t k = out_.vertices.size(); k < uv.size(); ++k) {
      Vertex v{uv[k].x / metric_.x, uv[k].y / metric_.y, false, glm::dvec3(0.0)};
      snapToKnot(v.u, 0);
      snapToKnot(v.v, 1);
      out_.vertices.push_back(v);
    }
    for (std::size_t k = s_.position.size(); k < out_.vertices.size(); ++k) {
      Vertex& v = out_.vertices[k];
      const glm::dvec3 s = surface_.position(v.u, v.v);
      if (!v.onEdge) v.point = s;
      s_.position.push_back(v.point);
      s_.gap.push_back(finite(s) && v.onEdge ? s - v.point : glm::dvec3(0.0));
    }
  }

  // The boundary segments that vertex `p` (made by CGAL) lies on, into out_.crossedSegments.
  void nameCrossedSegments(const Vertex& p) {
    const glm::dvec2 c = glm::dvec2(p.u, p.v) * metric_;
    for (std::size_t l = 0; l < loops_.size(); ++l)
      for (std::size_t i = 0; i < loops_[l].size(); ++i) {
        const Vertex &a = loops_[l][i], &b = loops_[l][(i + 1) % loops_[l].size()];
        const glm::dvec2 pa = glm::dvec2(a.u, a.v) * metric_, pb = glm::dvec2(b.u, b.v) * metric_, ab = pb - pa;
        const double len2 = glm::dot(ab, ab);
        const double t = len2 > 0 ? std::clamp(glm::dot(c - pa, ab) / len2, 0.0, 1.0) : 0.0;
        if (glm::length(pa + t * ab - c) <= 1e-9 * (1.0 + std::sqrt(len2) + glm::length(c)))
          out_.crossedSegments.push_back(owners_[l][i]);
      }
  }

  // One round over the triangles not yet found fine: the centroid of each that is not within tolerance
  // goes into the triangulation (while `added` stays under the budget). Returns how many went in.
  std::size_t refineRound(double tolerance, std::size_t budget, std::size_t& added) {
    std::size_t inserted = 0;
    for (const Triangle& t : s_.tris) {
      Triangle key = t;
      std::sort(key.begin(), key.end());
      if (std::binary_search(s_.fine.begin(), s_.fine.end(), key)) continue;
      double inherent = 0.0;
      for (std::uint32_t i : t) inherent = std::max(inherent, glm::length(s_.gap[i]));
      const double worst = worstError(t);
      if (worst <= tolerance + inherent || added >= budget) {
        s_.fineNow.push_back(key);
        continue;
      }
      const Vertex &va = out_.vertices[t[0]], &vb = out_.vertices[t[1]], &vc = out_.vertices[t[2]];
      cdt_.insertPoint(glm::dvec2((va.u + vb.u + vc.u) / 3, (va.v + vb.v + vc.v) / 3) * metric_);
      ++inserted;
      ++added;
    }
    return inserted;
  }

  // A triangle's chordal error: the worst at its centroid and at the midpoints of its inner edges.
  double worstError(const Triangle& t) {
    double worst = chordalError(t[0], t[1], t[2], 1.0 / 3, 1.0 / 3, 1.0 / 3);
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[static_cast<std::size_t>(e)], b = t[static_cast<std::size_t>((e + 1) % 3)];
      if (out_.vertices[a].onEdge && out_.vertices[b].onEdge && cdt_.isConstrained(a, b)) continue;
      // The same value from either triangle: the sums 0.5 a + 0.5 b commute.
      worst = std::max(worst, s_.midpoints.get(a, b, [&] { return chordalError(a, b, a, 0.5, 0.5, 0.0); }));
    }
    return worst;
  }

  // The surface at the (u,v) point wa a + wb b + wc c of three vertices against the same combination of
  // their positions (0 where either is undefined).
  double chordalError(std::uint32_t a, std::uint32_t b, std::uint32_t c, double wa, double wb, double wc) const {
    const Vertex &va = out_.vertices[a], &vb = out_.vertices[b], &vc = out_.vertices[c];
    const glm::dvec3 s = surface_.position(wa * va.u + wb * vb.u + wc * vc.u, wa * va.v + wb * vb.v + wc * vc.v);
    const glm::dvec3 m = wa * s_.position[a] + wb * s_.position[b] + wc * s_.position[c];
    return finite(s) && finite(m) ? glm::length(s - m) : 0.0;
  }

  const Surface& surface_;
  std::span<const std::vector<Vertex>> loops_;
  std::span<const std::vector<Segment>> owners_;
  FaceScratch& s_;
  BrepFaceMesh& out_;
  const glm::dvec2 metric_;
  const FaceGrid& grid_;
  UvTriangulation cdt_;
  const glm::dvec2 extent_;
};

}  // namespace

BrepFaceMesh meshBrepFace(const SurfaceModel& model, const KnotClippedEdges& edges, int faceIndex,
                          const FaceGrid& planned, const std::vector<std::vector<std::uint32_t>>& edgePoints,
                          double tolerance) {
  BrepFaceMesh out;
  const ModelFace& face = model.faces[static_cast<std::size_t>(faceIndex)];
  const FaceLoops loops = boundaryLoops(face, edges, edgePoints);
  if (loops.points.empty()) return out;
  // The loop points, the grid points inside and the refinement's grow in a buffer kept per thread; the face
  // keeps an exact copy (below): one allocation of its size instead of a large guess per face.
  thread_local std::vector<Vertex> vertexScratch;
  out.vertices.swap(vertexScratch);
  out.vertices.clear();
  try {
    thread_local FaceScratch scratch;
    FaceMesher mesher(*face.surface, planned, loops, scratch, out);
    mesher.insertLoops();
    mesher.insertGridPoints();
    mesher.insertKnotLines();
    mesher.triangulate();
    mesher.refine(tolerance);
    mesher.finish();
    std::vector<Vertex> exact(out.vertices.begin(), out.vertices.end());
    out.vertices.swap(exact);
    vertexScratch.swap(exact);  // the buffer goes back to the thread for the next face
  } catch (const std::exception&) {
    out = {};
  }
  return out;
}

}  // namespace ab
