// The B-rep mesher's edge half: every model edge is clipped at the knot lines of the faces using it and
// discretised once, in 3D, before any face is meshed, so that both faces along an edge take the same
// points (watertight) and every knot line meets the boundary at one of them. Kept apart from the per-face
// triangulation (brep_face_mesh.cpp) because it works per edge, not per face, and knows nothing of CGAL.
#include "geometry/tessellation/internal/brep_face_mesh.h"
#include "geometry/tessellation/internal/brep_mesh_shared.h"

#include "base/parallel_for.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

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

void sortUnique(std::vector<std::uint32_t>& x) {
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
}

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
  sortUnique(pick);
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

// Edges per further thread in the edge loops (a few microseconds each; helpers come from a kept pool,
// base/parallel_for.h).
constexpr std::size_t kEdgesPerThread = 32;

// Per face and axis, the interior span breaks of its grid (increasing; forEachInteriorKnot).
using FaceKnots = std::array<std::vector<double>, 2>;
FaceKnots interiorKnots(const FaceGrid& g) {
  FaceKnots out;
  forEachInteriorKnot(g, [&out](int axis, std::size_t, double x) { out[static_cast<std::size_t>(axis)].push_back(x); });
  return out;
}

// A knot line crossing an edge between two of its samples.
struct Cut {
  std::uint32_t k;  // between samples k and k+1
  double lambda;
  std::size_t use;
  int axis;
  double value;
};

// Scratch of clipKnotLines, kept per thread (every edge asks).
struct ClipScratch {
  std::vector<Cut> cuts;
  std::vector<std::uint32_t> onSample;  // samples already on a knot line (indices before the cuts)
  std::vector<std::uint32_t> newIndex;
};

// Where the knot lines of one use's face cross the edge: between samples (`cuts`, use index `ui`) or at a
// sample (`onSample`).
void findCuts(const EdgeUse& use, std::size_t ui, const FaceKnots& faceKnots, std::vector<Cut>& cuts,
              std::vector<std::uint32_t>& onSample) {
  const std::size_t n = use.uv.size();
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

// The clipped copy of an edge as it grows: the edge's samples, copied as runs between the cuts (most of a
// clipped edge: a few cuts among dozens of samples), and a new sample at each cut.
class ClippedEdgeBuilder {
 public:
  // `size`: the clipped edge's sample count; `newIndex` maps the edge's samples to the copy's (overwritten).
  ClippedEdgeBuilder(const ModelEdge& edge, ModelEdge& to, std::vector<std::uint32_t>& newIndex, std::size_t size)
      : edge_(edge), to_(to), newIndex_(newIndex) {
    to.degenerate = edge.degenerate;
    to.t.reserve(size);
    to.points.reserve(size);
    to.uses.resize(edge.uses.size());
    for (std::size_t ui = 0; ui < edge.uses.size(); ++ui) {
      to.uses[ui].face = edge.uses[ui].face;
      if (!edge.uses[ui].uv.empty()) to.uses[ui].uv.reserve(size);
    }
    newIndex.resize(edge.t.size());
  }

  // Copies the samples from the next one not yet copied through `last`.
  void copyThrough(std::uint32_t last) {
    if (last + 1 <= from_) return;
    const auto first = static_cast<std::ptrdiff_t>(from_), end = static_cast<std::ptrdiff_t>(last) + 1;
    for (std::uint32_t k = from_; k <= last; ++k) newIndex_[k] = static_cast<std::uint32_t>(to_.t.size() + (k - from_));
    to_.t.insert(to_.t.end(), edge_.t.begin() + first, edge_.t.begin() + end);
    to_.points.insert(to_.points.end(), edge_.points.begin() + first, edge_.points.begin() + end);
    for (std::size_t ui = 0; ui < edge_.uses.size(); ++ui)
      if (!edge_.uses[ui].uv.empty())
        to_.uses[ui].uv.insert(to_.uses[ui].uv.end(), edge_.uses[ui].uv.begin() + first,
                               edge_.uses[ui].uv.begin() + end);
    from_ = last + 1;
  }

  // Every cut (sorted by sample, then fraction) with the samples before it; the new samples join `onKnot`.
  void cutAll(const std::vector<Cut>& cuts, std::vector<std::uint32_t>& onKnot) {
    for (auto next = cuts.begin(); next != cuts.end();) {
      const std::uint32_t k = next->k;
      copyThrough(k);
      for (; next != cuts.end() && next->k == k; ++next) {
        const double l = next->lambda;
        if (to_.t.size() - 1 == newIndex_[k] || l != (next - 1)->lambda) {  // a new sample (equal cuts share one)
          addSample(k, l);
          onKnot.push_back(static_cast<std::uint32_t>(to_.t.size() - 1));
        }
        to_.uses[next->use].uv.back()[next->axis] = next->value;
      }
    }
  }

 private:
  // A new sample at fraction l between samples k and k+1 (t, 3D point and every use's (u,v) linear there).
  void addSample(std::uint32_t k, double l) {
    to_.t.push_back(edge_.t[k] + l * (edge_.t[k + 1] - edge_.t[k]));
    to_.points.push_back(edge_.points[k] + l * (edge_.points[k + 1] - edge_.points[k]));
    for (std::size_t ui = 0; ui < edge_.uses.size(); ++ui)
      if (!edge_.uses[ui].uv.empty())
        to_.uses[ui].uv.push_back(edge_.uses[ui].uv[k] + l * (edge_.uses[ui].uv[k + 1] - edge_.uses[ui].uv[k]));
  }

  const ModelEdge& edge_;
  ModelEdge& to_;
  std::vector<std::uint32_t>& newIndex_;
  std::uint32_t from_ = 0;  // the next sample of edge_ to copy
};

// One edge of clipKnotLines: its onKnot samples, and the edge with the new samples where a knot line
// crosses between two of its samples (nothing where none does).
std::optional<ModelEdge> clipKnotLines(const ModelEdge& edge, const std::vector<FaceKnots>& knots,
                                       std::vector<std::uint32_t>& onKnot) {
  const std::size_t n = edge.t.size();
  if (n < 2) return std::nullopt;
  thread_local ClipScratch scratch;
  std::vector<Cut>& cuts = scratch.cuts;
  std::vector<std::uint32_t>& onSample = scratch.onSample;
  cuts.clear(), onSample.clear();
  for (std::size_t ui = 0; ui < edge.uses.size(); ++ui) {
    const EdgeUse& use = edge.uses[ui];
    if (use.face < 0 || static_cast<std::size_t>(use.face) >= knots.size() || use.uv.size() != n) continue;
    findCuts(use, ui, knots[static_cast<std::size_t>(use.face)], cuts, onSample);
  }
  if (cuts.empty()) {
    onKnot = onSample;
    sortUnique(onKnot);
    return std::nullopt;
  }
  std::sort(cuts.begin(), cuts.end(),
            [](const Cut& x, const Cut& y) { return x.k != y.k ? x.k < y.k : x.lambda < y.lambda; });
  std::optional<ModelEdge> clipped(std::in_place);
  ClippedEdgeBuilder builder(edge, *clipped, scratch.newIndex, n + cuts.size());
  builder.cutAll(cuts, onKnot);
  builder.copyThrough(static_cast<std::uint32_t>(n - 1));
  for (std::uint32_t& k : onSample) k = scratch.newIndex[k];
  onKnot.insert(onKnot.end(), onSample.begin(), onSample.end());
  sortUnique(onKnot);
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

}  // namespace ab
