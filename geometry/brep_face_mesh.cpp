#include "geometry/brep_face_mesh.h"

#include "base/parallel_for.h"
#include "geometry/uv_triangulation.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <optional>
#include <span>

namespace ab {
namespace {

// The square of p's distance to the segment ab (glm::length takes the root of this same dot product).
double squaredDistanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  const glm::dvec3 d = a + t * ab - p;
  return glm::dot(d, d);
}

// "sqrt(d2) > tolerance" without the root: sqrt is correctly rounded and monotone, so for the largest d2
// whose root is still <= tolerance (found next to tolerance^2), the test is d2 > it, exactly.
struct DistanceAbove {
  double tolerance, limit2;
  explicit DistanceAbove(double tol) : tolerance(tol), limit2(tol * tol) {
    if (!(tol > 0) || !std::isfinite(tol)) return;  // compared with the root below
    while (limit2 > 0 && std::sqrt(limit2) > tol) limit2 = std::nextafter(limit2, 0.0);
    while (std::sqrt(std::nextafter(limit2, HUGE_VAL)) <= tol) limit2 = std::nextafter(limit2, HUGE_VAL);
  }
  bool operator()(double d2) const {
    return tolerance > 0 && std::isfinite(tolerance) ? d2 > limit2 : std::sqrt(d2) > tolerance;
  }
};

bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Grid lines strictly inside (lo, hi), plus one: the cells a collapsed side spans along one direction.
int cellsSpanned(const std::vector<double>& lines, double lo, double hi) {
  const auto a = std::upper_bound(lines.begin(), lines.end(), lo), b = std::lower_bound(lines.begin(), lines.end(), hi);
  return 1 + static_cast<int>(std::max<std::ptrdiff_t>(0, b - a));
}

std::vector<std::uint32_t> discretiseDegenerate(const ModelEdge& edge, const std::vector<FaceGrid>& grids,
                                                const std::vector<std::uint32_t>& keep) {
  int segments = 1;
  for (const EdgeUse& use : edge.uses) {
    if (use.face < 0 || static_cast<std::size_t>(use.face) >= grids.size() || use.uv.empty()) continue;
    const FaceGrid& g = grids[static_cast<std::size_t>(use.face)];
    glm::dvec2 lo = use.uv.front(), hi = lo;
    for (const glm::dvec2& p : use.uv) lo = glm::min(lo, p), hi = glm::max(hi, p);
    segments = std::max({segments, cellsSpanned(g.u, lo.x, hi.x), cellsSpanned(g.v, lo.y, hi.y)});
  }
  const std::size_t last = edge.t.size() - 1;
  segments = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(segments), last));
  std::vector<std::uint32_t> pick;
  for (int i = 0; i <= segments; ++i)
    pick.push_back(static_cast<std::uint32_t>(last * static_cast<std::size_t>(i) / static_cast<std::size_t>(segments)));
  pick.insert(pick.end(), keep.begin(), keep.end());
  std::sort(pick.begin(), pick.end());
  pick.erase(std::unique(pick.begin(), pick.end()), pick.end());
  return pick;
}

// `keep`: sorted sample indices that must be vertices (knot-line crossings).
std::vector<std::uint32_t> discretiseCurve(const SurfaceModel& model, const ModelEdge& edge, double tolerance,
                                           double maxEdgeLength, const std::vector<std::uint32_t>& keep) {
  const std::vector<glm::dvec3>& p = edge.points;
  const std::size_t n = p.size();
  // The samples between i and j within tolerance of the chord (cheap, from the edge's own points)...
  const DistanceAbove tooFar(tolerance);
  auto chordFits = [&](std::size_t i, std::size_t j) {
    if (maxEdgeLength > 0 && glm::length(p[j] - p[i]) > maxEdgeLength) return false;
    for (std::size_t k = i + 1; k < j; ++k)
      if (tooFar(squaredDistanceToSegment(p[k], p[i], p[j]))) return false;
    return true;
  };
  // ...and every face's surface along the pcurve chord within tolerance of the 3D chord (the mesh edge on
  // that face), at its quarter points: the midpoint alone misses a chord that crosses the curve.
  auto surfaceFits = [&](std::size_t i, std::size_t j) {
    for (const EdgeUse& use : edge.uses)
      for (const double l : {0.5, 0.25, 0.75}) {
        const glm::dvec2 uv = (1 - l) * use.uv[i] + l * use.uv[j];
        const glm::dvec3 s = model.faces[static_cast<std::size_t>(use.face)].surface->position(uv.x, uv.y);
        if (finite(s) && glm::length(s - ((1 - l) * p[i] + l * p[j])) > tolerance) return false;
      }
    return true;
  };
  std::vector<std::uint32_t> pick{0};
  pick.reserve(16);  // most edges take a few segments: one allocation instead of a doubling series
  auto nextKeep = keep.begin();
  for (std::size_t i = 0; i + 1 < n;) {
    while (nextKeep != keep.end() && *nextKeep <= i) ++nextKeep;
    const std::size_t stop = nextKeep != keep.end() ? *nextKeep : n - 1;
    // A long chord that the samples allow (found by doubling the step, then bisecting between the last
    // fit and the first misfit: each test costs the samples it spans, so stepping one sample at a time
    // cost their square), then shortened until the surfaces fit as well. The chosen segment passes both
    // tests; the surfaces are evaluated a few times per segment rather than once per sample it spans.
    std::size_t j = i + 1, step = 1;
    while (j < stop && chordFits(i, std::min(stop, j + step))) j = std::min(stop, j + step), step *= 2;
    for (std::size_t bad = std::min(stop, j + step); j < stop && bad > j + 1;) {
      const std::size_t mid = j + (bad - j) / 2;
      (chordFits(i, mid) ? j : bad) = mid;
    }
    while (j > i + 1 && !surfaceFits(i, j)) --j;
    pick.push_back(static_cast<std::uint32_t>(j));
    i = j;
  }
  // At least two segments (three for a closed edge), so that a loop of one or two edges is a polygon.
  const bool closed = glm::length(p.front() - p.back()) <= 1e-12 * (1.0 + glm::length(p.front()));
  const std::size_t minimum = std::min<std::size_t>(closed ? 3 : 2, n - 1);
  while (pick.size() - 1 < minimum) {
    std::size_t widest = 0;
    for (std::size_t s = 1; s + 1 < pick.size(); ++s)
      if (pick[s + 1] - pick[s] > pick[widest + 1] - pick[widest]) widest = s;
    pick.insert(pick.begin() + static_cast<std::ptrdiff_t>(widest) + 1, (pick[widest] + pick[widest + 1]) / 2);
  }
  return pick;
}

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

// Edges per further thread in the edge loops (a few microseconds each; helpers come from a kept pool,
// base/parallel_for.h).
constexpr std::size_t kEdgesPerThread = 32;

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
// `out` is overwritten (its storage reused).
void roundedCells(const FaceGrid& g, const glm::dvec2& metric, FaceGrid& out) {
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

// Per face and axis, the interior span breaks of its grid (increasing): the domain ends bound the loops, and
// the doubled lines of parameter jumps are not knot lines.
using FaceKnots = std::array<std::vector<double>, 2>;
FaceKnots interiorKnots(const FaceGrid& g) {
  FaceKnots out;
  for (int axis = 0; axis < 2; ++axis) {
    const std::vector<double>& lines = axis == 0 ? g.u : g.v;
    const std::vector<bool>& isBreak = axis == 0 ? g.uIsBreak : g.vIsBreak;
    for (std::size_t c = 1; c + 1 < lines.size(); ++c)
      if (isBreak[c] && lines[c] > lines[c - 1] && lines[c + 1] > lines[c])
        out[static_cast<std::size_t>(axis)].push_back(lines[c]);
  }
  return out;
}

// One edge of clipKnotLines: its onKnot samples, and the edge with the new samples where a knot line
// crosses between two of its samples (nothing where none does).
std::optional<ModelEdge> clipKnotLines(const ModelEdge& edge, const std::vector<FaceKnots>& knots,
                                       std::vector<std::uint32_t>& onKnot) {
  struct Cut {
    std::uint32_t k;  // between samples k and k+1
    double lambda;
    std::size_t use;
    int axis;
    double value;
  };
  const std::size_t n = edge.t.size();
  if (n < 2) return std::nullopt;
  // Scratch kept per thread (every edge asks).
  thread_local std::vector<Cut> cuts;
  thread_local std::vector<std::uint32_t> onSample;  // samples already on a knot line (indices before the cuts)
  thread_local std::vector<std::uint32_t> newIndex;
  cuts.clear(), onSample.clear();
  for (std::size_t ui = 0; ui < edge.uses.size(); ++ui) {
    const EdgeUse& use = edge.uses[ui];
    if (use.face < 0 || static_cast<std::size_t>(use.face) >= knots.size() || use.uv.size() != n) continue;
    const FaceKnots& faceKnots = knots[static_cast<std::size_t>(use.face)];
    for (int axis = 0; axis < 2; ++axis) {
      const std::vector<double>& lines = faceKnots[static_cast<std::size_t>(axis)];
      if (lines.empty()) continue;
      for (std::uint32_t k = 0; k + 1 < n; ++k) {
        const double a = use.uv[k][axis], b = use.uv[k + 1][axis];
        const auto first = std::lower_bound(lines.begin(), lines.end(), std::min(a, b));
        for (auto it = first; it != lines.end() && *it <= std::max(a, b); ++it) {
          const double x = *it;
          // Half-open rule (a sample on the line counts as below it), as the face's knot chains use.
          if ((a > x) == (b > x)) continue;
          if (a == x)
            onSample.push_back(k);
          else if (b == x)
            onSample.push_back(k + 1);
          else
            cuts.push_back({k, (x - a) / (b - a), ui, axis, x});
        }
      }
    }
  }
  if (cuts.empty()) {
    onKnot = onSample;
    std::sort(onKnot.begin(), onKnot.end());
    onKnot.erase(std::unique(onKnot.begin(), onKnot.end()), onKnot.end());
    return std::nullopt;
  }
  std::sort(cuts.begin(), cuts.end(),
            [](const Cut& x, const Cut& y) { return x.k != y.k ? x.k < y.k : x.lambda < y.lambda; });
  std::optional<ModelEdge> clipped(std::in_place);
  ModelEdge& to = *clipped;
  to.degenerate = edge.degenerate;
  const std::size_t size = n + cuts.size();
  to.t.reserve(size);
  to.points.reserve(size);
  to.uses.resize(edge.uses.size());
  for (std::size_t ui = 0; ui < edge.uses.size(); ++ui) {
    to.uses[ui].face = edge.uses[ui].face;
    if (!edge.uses[ui].uv.empty()) to.uses[ui].uv.reserve(size);
  }
  newIndex.resize(n);
  // The samples between cuts are copied as runs (most of a clipped edge: a few cuts among dozens of samples).
  std::uint32_t from = 0;  // the next sample of `edge` to copy
  auto copyThrough = [&](std::uint32_t last) {
    if (last + 1 <= from) return;
    const auto first = static_cast<std::ptrdiff_t>(from), end = static_cast<std::ptrdiff_t>(last) + 1;
    for (std::uint32_t k = from; k <= last; ++k) newIndex[k] = static_cast<std::uint32_t>(to.t.size() + (k - from));
    to.t.insert(to.t.end(), edge.t.begin() + first, edge.t.begin() + end);
    to.points.insert(to.points.end(), edge.points.begin() + first, edge.points.begin() + end);
    for (std::size_t ui = 0; ui < edge.uses.size(); ++ui)
      if (!edge.uses[ui].uv.empty())
        to.uses[ui].uv.insert(to.uses[ui].uv.end(), edge.uses[ui].uv.begin() + first, edge.uses[ui].uv.begin() + end);
    from = last + 1;
  };
  for (auto next = cuts.begin(); next != cuts.end();) {
    const std::uint32_t k = next->k;
    copyThrough(k);
    for (; next != cuts.end() && next->k == k; ++next) {
      const double l = next->lambda;
      if (to.t.size() - 1 == newIndex[k] || l != (next - 1)->lambda) {  // a new sample (equal cuts share one)
        to.t.push_back(edge.t[k] + l * (edge.t[k + 1] - edge.t[k]));
        to.points.push_back(edge.points[k] + l * (edge.points[k + 1] - edge.points[k]));
        for (std::size_t ui = 0; ui < edge.uses.size(); ++ui)
          if (!edge.uses[ui].uv.empty())
            to.uses[ui].uv.push_back(edge.uses[ui].uv[k] + l * (edge.uses[ui].uv[k + 1] - edge.uses[ui].uv[k]));
        onKnot.push_back(static_cast<std::uint32_t>(to.t.size() - 1));
      }
      to.uses[next->use].uv.back()[next->axis] = next->value;
    }
  }
  copyThrough(static_cast<std::uint32_t>(n - 1));
  for (std::uint32_t& k : onSample) k = newIndex[k];
  onKnot.insert(onKnot.end(), onSample.begin(), onSample.end());
  std::sort(onKnot.begin(), onKnot.end());
  onKnot.erase(std::unique(onKnot.begin(), onKnot.end()), onKnot.end());
  return clipped;
}

}  // namespace

DiscretisedEdges discretiseEdges(const SurfaceModel& model, const std::vector<FaceGrid>& grids, double tolerance,
                                 double maxEdgeLength, int threads) {
  DiscretisedEdges out;
  KnotClippedEdges& edges = out.edges;
  edges.model = &model.edges;
  edges.copyOf.assign(model.edges.size(), -1);
  edges.onKnot.resize(model.edges.size());
  out.points.resize(model.edges.size());
  std::vector<FaceKnots> knots(grids.size());
  for (std::size_t f = 0; f < grids.size(); ++f) knots[f] = interiorKnots(grids[f]);
  // Each edge on its own (a few microseconds each: clipped, then discretised in the same pass, one wake of
  // the helpers for both), then the clipped ones gathered in edge order.
  std::vector<std::optional<ModelEdge>> clipped(model.edges.size());
  parallelForShared(model.edges.size(), threads, kEdgesPerThread, [&](std::size_t e) {
    clipped[e] = clipKnotLines(model.edges[e], knots, edges.onKnot[e]);
    const ModelEdge& edge = clipped[e] ? *clipped[e] : model.edges[e];
    std::vector<std::uint32_t>& picked = out.points[e];
    if (edge.t.size() < 2) {
      for (std::uint32_t i = 0; i < edge.t.size(); ++i) picked.push_back(i);
      return;
    }
    picked = edge.degenerate ? discretiseDegenerate(edge, grids, edges.onKnot[e])
                             : discretiseCurve(model, edge, tolerance, maxEdgeLength, edges.onKnot[e]);
  });
  for (std::size_t e = 0; e < clipped.size(); ++e)
    if (clipped[e]) {
      edges.copyOf[e] = static_cast<std::int32_t>(edges.clipped.size());
      edges.clipped.push_back(std::move(*clipped[e]));
    }
  return out;
}

BrepFaceMesh meshBrepFace(const SurfaceModel& model, const KnotClippedEdges& edges, int faceIndex,
                          const FaceGrid& planned, const std::vector<std::vector<std::uint32_t>>& edgePoints,
                          double tolerance) {
  BrepFaceMesh out;
  const ModelFace& face = model.faces[static_cast<std::size_t>(faceIndex)];
  // Per loop its points and, per point, the (edge, segment) it starts; in storage kept per thread (meshBrepFace
  // runs once per face, never nested), so that faces after the first allocate none of their scratch.
  thread_local std::vector<std::vector<Vertex>> loopStore;
  thread_local std::vector<std::vector<std::pair<int, std::uint32_t>>> ownerStore;
  std::size_t loopCount = 0;
  for (const std::vector<LoopEdge>& loop : face.boundary) {
    if (loopStore.size() == loopCount) loopStore.emplace_back(), ownerStore.emplace_back();
    std::vector<Vertex>& pts = loopStore[loopCount];
    std::vector<std::pair<int, std::uint32_t>>& own = ownerStore[loopCount];
    pts.clear(), own.clear();
    std::size_t count = 0;
    for (const LoopEdge& le : loop) count += edgePoints[static_cast<std::size_t>(le.edge)].size();
    pts.reserve(count);
    own.reserve(count);
    for (const LoopEdge& le : loop) {
      const ModelEdge& e = edges[static_cast<std::size_t>(le.edge)];
      const EdgeUse& use = e.uses[static_cast<std::size_t>(le.use)];
      const std::vector<std::uint32_t>& pick = edgePoints[static_cast<std::size_t>(le.edge)];
      // Each edge gives all its points but the last, which is the next edge's first.
      for (std::size_t q = 0; q + 1 < pick.size(); ++q) {
        const std::uint32_t k = pick[le.reversed ? pick.size() - 1 - q : q];
        pts.push_back({use.uv[k].x, use.uv[k].y, true, e.points[k]});
        own.emplace_back(le.edge, static_cast<std::uint32_t>(le.reversed ? pick.size() - 2 - q : q));
      }
    }
    if (pts.size() >= 3) ++loopCount;
  }
  const std::span<const std::vector<Vertex>> loops(loopStore.data(), loopCount);
  const std::span<const std::vector<std::pair<int, std::uint32_t>>> owners(ownerStore.data(), loopCount);
  if (loops.empty()) return out;
  // The loop points, the grid points inside and the refinement's grow in a buffer kept per thread; the face
  // keeps an exact copy (below): one allocation of its size instead of a large guess per face.
  thread_local std::vector<Vertex> vertexScratch;
  out.vertices.swap(vertexScratch);
  out.vertices.clear();
  try {
    const Surface& surface = *face.surface;
    const glm::dvec2 metric = metricScale(surface, planned);
    thread_local FaceGrid grid;
    roundedCells(planned, metric, grid);
    UvTriangulation cdt;
    // Scratch kept per thread (meshBrepFace runs once per face, never nested): faces after the first reuse
    // its storage.
    thread_local std::vector<glm::dvec2> uv;
    thread_local std::vector<std::int64_t> gridId;
    thread_local std::vector<std::array<std::uint32_t, 3>> tris;
    thread_local std::vector<std::array<std::uint32_t, 3>> fine, fineNow;
    thread_local std::vector<glm::dvec3> position, gap;  // gap: how far an edge point lies off this face's surface
    thread_local std::vector<std::vector<std::uint32_t>> loopIds;
    if (loopIds.size() < loops.size()) loopIds.resize(loops.size());
    for (std::size_t l = 0; l < loops.size(); ++l) {
      const std::vector<Vertex>& loop = loops[l];
      uv.clear();
      for (const Vertex& p : loop) uv.push_back(glm::dvec2(p.u, p.v) * metric);
      cdt.insertLoop(uv, loopIds[l]);
      const std::vector<std::uint32_t>& ids = loopIds[l];
      for (std::size_t k = 0; k < ids.size(); ++k)
        if (ids[k] == out.vertices.size()) out.vertices.push_back(loop[k]);
    }
    insertGridPoints(loops, grid, metric, cdt, out.vertices, gridId);
    // Knot lines: along each interior span break, the stretches inside the loops (crossings by the
    // half-open rule of clipKnotLines, which put an edge point on every one), each a chain of constraints
    // from its entry point on the boundary through the inserted grid points on the line to its exit point.
    const std::size_t nu = grid.u.size();
    auto constrain = [&](std::int64_t a, std::int64_t b) {
      if (a < 0 || b < 0 || a == b) return;
      cdt.insertConstraint(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
    };
    struct Crossing {
      double at;
      std::int64_t id;  // loop point, or -1 where a loop crosses between its points (no chain to it)
    };
    thread_local std::vector<Crossing> crossings;  // per knot line, storage shared by the lines and faces
    auto knotLine = [&](int axis, std::size_t line) {
      const std::vector<double>&lines = axis == 0 ? grid.u : grid.v, &along = axis == 0 ? grid.v : grid.u;
      const double x = lines[line];
      crossings.clear();
      for (std::size_t l = 0; l < loops.size(); ++l)
        for (std::size_t i = 0; i < loops[l].size(); ++i) {
          const std::size_t j = (i + 1) % loops[l].size();
          const glm::dvec2 a(loops[l][i].u, loops[l][i].v), b(loops[l][j].u, loops[l][j].v);
          const double ax = a[axis], bx = b[axis], aa = a[1 - axis], ba = b[1 - axis];
          if ((ax > x) == (bx > x)) continue;
          if (ax == x)
            crossings.push_back({aa, loopIds[l][i]});
          else if (bx == x)
            crossings.push_back({ba, loopIds[l][j]});
          else
            crossings.push_back({aa + (x - ax) / (bx - ax) * (ba - aa), -1});
        }
      std::sort(crossings.begin(), crossings.end(), [](const Crossing& p, const Crossing& q) { return p.at < q.at; });
      for (std::size_t s = 0; s + 1 < crossings.size(); s += 2) {
        std::int64_t previous = crossings[s].id;
        for (auto it = std::upper_bound(along.begin(), along.end(), crossings[s].at);
             it != along.end() && *it < crossings[s + 1].at; ++it) {
          const std::size_t o = static_cast<std::size_t>(it - along.begin());
          const std::int64_t id = gridId[axis == 0 ? line + o * nu : o + line * nu];
          if (id < 0) continue;
          constrain(previous, id);
          previous = id;
        }
        constrain(previous, crossings[s + 1].id);
      }
    };
    thread_local std::array<std::vector<double>, 2> knots;  // interior break values per axis, increasing
    knots[0].clear(), knots[1].clear();
    for (int axis = 0; axis < 2; ++axis) {
      const std::vector<double>& lines = axis == 0 ? grid.u : grid.v;
      const std::vector<bool>& isBreak = axis == 0 ? grid.uIsBreak : grid.vIsBreak;
      for (std::size_t c = 1; c + 1 < lines.size(); ++c)
        if (isBreak[c] && lines[c] > lines[c - 1] && lines[c + 1] > lines[c]) {
          knotLine(axis, c);
          knots[static_cast<std::size_t>(axis)].push_back(lines[c]);
        }
    }
    // A point CGAL puts on a knot constraint (a refinement point that rounds onto it splits the edge) comes
    // back through the metric scale a rounding error off the knot value: it gets the value back, so the
    // line's mesh edges stay exactly on it.
    const glm::dvec2 extent(grid.u.back() - grid.u.front(), grid.v.back() - grid.v.front());
    auto onKnot = [&](double& x, int axis) {
      const std::vector<double>& k = knots[static_cast<std::size_t>(axis)];
      const auto it = std::lower_bound(k.begin(), k.end(), x);
      for (auto c : {it, it == k.begin() ? it : it - 1})
        if (c != k.end() && std::abs(*c - x) <= 1e-12 * (extent[axis] + std::abs(*c))) x = *c;
    };

    position.clear(), gap.clear();
    auto sync = [&] {
      const std::vector<glm::dvec2>& uv = cdt.points();
      for (std::size_t k = out.vertices.size(); k < uv.size(); ++k) {
        Vertex v{uv[k].x / metric.x, uv[k].y / metric.y, false, glm::dvec3(0.0)};
        onKnot(v.u, 0);
        onKnot(v.v, 1);
        out.vertices.push_back(v);
      }
      for (std::size_t k = position.size(); k < out.vertices.size(); ++k) {
        Vertex& v = out.vertices[k];
        const glm::dvec3 s = surface.position(v.u, v.v);
        if (!v.onEdge) v.point = s;
        position.push_back(v.point);
        gap.push_back(finite(s) && v.onEdge ? s - v.point : glm::dvec3(0.0));
      }
    };
    const std::size_t inserted = out.vertices.size();
    cdt.insideTriangles(tris);
    sync();
    // Vertices CGAL made where constraints cross lie on boundary segments that the neighbouring face does
    // not split: name those segments, so that the caller refines their edges and meshes again.
    for (std::size_t k = inserted; k < out.vertices.size(); ++k) {
      const glm::dvec2 c = glm::dvec2(out.vertices[k].u, out.vertices[k].v) * metric;
      for (std::size_t l = 0; l < loops.size(); ++l)
        for (std::size_t i = 0; i < loops[l].size(); ++i) {
          const Vertex &a = loops[l][i], &b = loops[l][(i + 1) % loops[l].size()];
          const glm::dvec2 pa = glm::dvec2(a.u, a.v) * metric, pb = glm::dvec2(b.u, b.v) * metric, ab = pb - pa;
          const double len2 = glm::dot(ab, ab);
          const double t = len2 > 0 ? std::clamp(glm::dot(c - pa, ab) / len2, 0.0, 1.0) : 0.0;
          if (glm::length(pa + t * ab - c) <= 1e-9 * (1.0 + std::sqrt(len2) + glm::length(c)))
            out.crossedSegments.push_back(owners[l][i]);
        }
    }
    // Refinement: the chordal error at the centroid and the inner edges' midpoints, measured beyond the gap
    // that the corners' edge points already have (edge tolerance of the file), must stay within tolerance.
    // Triangles (sorted corner ids) found within tolerance, sorted; a round's finds join after the round.
    fine.clear(), fineNow.clear();
    thread_local EdgeErrors midpoints;
    midpoints.reset(3 * out.vertices.size());
    const std::size_t budget = 4 * out.vertices.size() + 64;
    std::size_t added = 0;
    for (int round = 0; round < 16 && added < budget; ++round) {
      std::size_t inserted = 0;
      for (const std::array<std::uint32_t, 3>& t : tris) {
        std::array<std::uint32_t, 3> key = t;
        std::sort(key.begin(), key.end());
        if (std::binary_search(fine.begin(), fine.end(), key)) continue;
        double inherent = 0.0;
        for (std::uint32_t i : t) inherent = std::max(inherent, glm::length(gap[i]));
        auto error = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, double wa, double wb, double wc) {
          const Vertex &va = out.vertices[a], &vb = out.vertices[b], &vc = out.vertices[c];
          const glm::dvec3 s = surface.position(wa * va.u + wb * vb.u + wc * vc.u, wa * va.v + wb * vb.v + wc * vc.v);
          const glm::dvec3 m = wa * position[a] + wb * position[b] + wc * position[c];
          return finite(s) && finite(m) ? glm::length(s - m) : 0.0;
        };
        double worst = error(t[0], t[1], t[2], 1.0 / 3, 1.0 / 3, 1.0 / 3);
        for (int e = 0; e < 3; ++e) {
          const std::uint32_t a = t[static_cast<std::size_t>(e)], b = t[static_cast<std::size_t>((e + 1) % 3)];
          if (out.vertices[a].onEdge && out.vertices[b].onEdge && cdt.isConstrained(a, b)) continue;
          // The same value from either triangle: the sums 0.5 a + 0.5 b commute.
          worst = std::max(worst, midpoints.get(a, b, [&] { return error(a, b, a, 0.5, 0.5, 0.0); }));
        }
        if (worst <= tolerance + inherent || added >= budget) {
          fineNow.push_back(key);
          continue;
        }
        const Vertex &va = out.vertices[t[0]], &vb = out.vertices[t[1]], &vc = out.vertices[t[2]];
        cdt.insertPoint(glm::dvec2((va.u + vb.u + vc.u) / 3, (va.v + vb.v + vc.v) / 3) * metric);
        ++inserted;
        ++added;
      }
      if (inserted == 0) break;
      std::sort(fineNow.begin(), fineNow.end());
      const std::size_t before = fine.size();
      fine.insert(fine.end(), fineNow.begin(), fineNow.end());
      std::inplace_merge(fine.begin(), fine.begin() + static_cast<std::ptrdiff_t>(before), fine.end());
      fineNow.clear();
      cdt.insideTriangles(tris);
      sync();
    }
    out.triangles.reserve(3 * tris.size());
    for (const std::array<std::uint32_t, 3>& t : tris) out.triangles.insert(out.triangles.end(), t.begin(), t.end());
    // Mesh edges on knot lines: both ends on the same interior break (constraints split by CGAL included).
    std::vector<std::pair<std::uint32_t, std::uint32_t>>& knotEdges = out.knotEdges;
    for (const std::array<std::uint32_t, 3>& t : tris)
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = std::min(t[static_cast<std::size_t>(e)], t[static_cast<std::size_t>((e + 1) % 3)]),
                            b = std::max(t[static_cast<std::size_t>(e)], t[static_cast<std::size_t>((e + 1) % 3)]);
        const Vertex &va = out.vertices[a], &vb = out.vertices[b];
        if ((va.u == vb.u && std::binary_search(knots[0].begin(), knots[0].end(), va.u)) ||
            (va.v == vb.v && std::binary_search(knots[1].begin(), knots[1].end(), va.v)))
          knotEdges.emplace_back(a, b);
      }
    std::sort(knotEdges.begin(), knotEdges.end());  // sorted, once each (the tessellation looks them up)
    knotEdges.erase(std::unique(knotEdges.begin(), knotEdges.end()), knotEdges.end());
    out.ok = !out.triangles.empty();
    std::vector<Vertex> exact(out.vertices.begin(), out.vertices.end());
    out.vertices.swap(exact);
    vertexScratch.swap(exact);  // the buffer goes back to the thread for the next face
  } catch (const std::exception&) {
    out = {};
  }
  return out;
}

}  // namespace ab
