// Continuity across the B-rep edges of CAD models (geometry/analysis/internal/continuity_line.h): each pair of face
// sides that share a ModelEdge is one line over the edge's curve parameter t. Both sides are evaluated at their own
// pcurve's (u,v) at the same t, the correspondence the file itself states (OpenCASCADE's
// LocalAnalysis_SurfaceContinuity takes the same pair of pcurve points at one parameter).
#include "geometry/analysis/internal/continuity_line.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

namespace ab::continuity_detail {
namespace {

// The pcurve sample polyline of an edge use at t: position and derivative d(uv)/dt, by the cubic through
// the four samples around t (Lagrange; fewer samples: the polynomial through all of them). The reader
// samples the exact pcurve at the edge's parameters, so between samples this is far closer to the pcurve
// than the polyline (and its derivative, unlike the chords', is continuous).
constexpr int kNodes = 6;
void pcurveAt(const std::vector<double>& ts, const std::vector<glm::dvec2>& uv, double x, glm::dvec2& p,
              glm::dvec2& dp) {
  const int n = static_cast<int>(ts.size());
  const int k = std::clamp(static_cast<int>(std::upper_bound(ts.begin(), ts.end(), x) - ts.begin()) - 1, 0, n - 2);
  const int m = std::min(n, kNodes), first = std::clamp(k - (kNodes / 2 - 1), 0, n - m);
  p = dp = glm::dvec2(0.0);
  for (int i = first; i < first + m; ++i) {
    double l = 1.0, dl = 0.0;  // the Lagrange basis polynomial of node i and its derivative (product rule)
    for (int j = first; j < first + m; ++j) {
      if (j == i) continue;
      const double den = ts[static_cast<size_t>(i)] - ts[static_cast<size_t>(j)];
      dl = dl * (x - ts[static_cast<size_t>(j)]) / den + l / den;
      l *= (x - ts[static_cast<size_t>(j)]) / den;
    }
    p += l * uv[static_cast<size_t>(i)];
    dp += dl * uv[static_cast<size_t>(i)];
  }
}

double signedArea(const std::vector<glm::dvec2>& p) {
  double a = 0.0;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) a += p[j].x * p[i].y - p[i].x * p[j].y;
  return 0.5 * a;
}

// Whether a CAD face's material lies to the left of its boundary loops' direction of travel in (u,v): the
// loop of largest area is the outer one, travelled counter-clockwise exactly when it does. (OpenCASCADE
// travels the wires of a reversed face clockwise: its oriented normal is -Su x Sv.)
std::optional<bool> materialLeftOfLoops(const SurfaceModel& model, const ModelFace& face) {
  double largest = 0.0, sign = 0.0;
  for (const std::vector<LoopEdge>& loop : face.boundary) {
    std::vector<glm::dvec2> pts;
    for (const LoopEdge& le : loop) {
      const std::vector<glm::dvec2>& uv =
          model.edges[static_cast<size_t>(le.edge)].uses[static_cast<size_t>(le.use)].uv;
      if (le.reversed)
        pts.insert(pts.end(), uv.rbegin(), uv.rend());
      else
        pts.insert(pts.end(), uv.begin(), uv.end());
    }
    if (pts.size() < 3) continue;
    const double a = signedArea(pts);
    if (std::abs(a) > largest) largest = std::abs(a), sign = a;
  }
  if (!(largest > 0.0)) return std::nullopt;
  return sign > 0.0;
}

// The loop entry of use `use` of edge `edge` in the face's boundary.
const LoopEdge* findLoopEdge(const ModelFace& face, int edge, int use) {
  for (const std::vector<LoopEdge>& loop : face.boundary)
    for (const LoopEdge& le : loop)
      if (le.edge == edge && le.use == use) return &le;
  return nullptr;
}

// One side of a B-rep edge: the face, its pcurve samples and which way its material lies.
struct EdgeSide {
  int face = -1;
  const EdgeUse* use = nullptr;
  bool faceReversed = false;    // the face's loops run clockwise: its oriented normal is -Su x Sv
  bool travelReversed = false;  // its loop runs along the edge against t
  int isoDirection = -1;        // 0: the pcurve is u = const, 1: v = const, -1: neither
  // Material to the left of the pcurve travelled with increasing t.
  bool materialLeftOfT() const { return faceReversed == travelReversed; }
};

// 0 or 1 when every sample of the pcurve has the same u (or v) to 1e-9 of the face's extent in it.
int isoDirection(const ModelFace& face, const std::vector<glm::dvec2>& uv) {
  const double extent[2] = {face.domain.u1 - face.domain.u0, face.domain.v1 - face.domain.v0};
  for (int dir = 0; dir < 2; ++dir) {
    const double tol = 1e-9 * std::max(extent[dir], 1e-300);
    if (std::all_of(uv.begin(), uv.end(), [&](const glm::dvec2& p) { return std::abs(p[dir] - uv[0][dir]) <= tol; }))
      return dir;
  }
  return -1;
}

std::optional<EdgeSide> edgeSide(const SurfaceModel& model, int edge, int use) {
  const EdgeUse& u = model.edges[static_cast<size_t>(edge)].uses[static_cast<size_t>(use)];
  if (u.face < 0 || u.face >= static_cast<int>(model.faces.size())) return std::nullopt;
  const ModelFace& face = model.faces[static_cast<size_t>(u.face)];
  const LoopEdge* le = findLoopEdge(face, edge, use);
  const std::optional<bool> left = materialLeftOfLoops(model, face);
  if (!le || !left) return std::nullopt;
  EdgeSide s;
  s.face = u.face;
  s.use = &u;
  s.faceReversed = !*left;
  s.travelReversed = le->reversed;
  s.isoDirection = isoDirection(face, u.uv);
  return s;
}

// The unit direction into the side's material at a pcurve derivative dp (NaN where dp vanishes).
glm::dvec2 inward(const EdgeSide& s, const glm::dvec2& dp) {
  const glm::dvec2 left(-dp.y, dp.x);
  const double l = glm::length(left);
  return (s.materialLeftOfT() ? 1.0 : -1.0) * left / l;
}

ParamSide sideOf(double inwardComponent) { return inwardComponent < 0.0 ? ParamSide::Below : ParamSide::Above; }

// The edge's parameter interval with breaks where either pcurve crosses a knot line of its face (measures
// may kink there), cut into at least 8 equal pieces besides, so the coarse scan sees the whole edge.
std::vector<double> edgeBreaks(const SurfaceModel& model, const ModelEdge& edge, const EdgeSide& a, const EdgeSide& b) {
  const double t0 = edge.t.front(), t1 = edge.t.back();
  std::vector<double> out;
  for (int i = 0; i <= 8; ++i) out.push_back(t0 + (t1 - t0) * i / 8.0);
  for (const EdgeSide* s : {&a, &b})
    for (const KnotLine& k : model.faces[static_cast<size_t>(s->face)].surface->knotLines())
      for (size_t i = 0; i + 1 < edge.t.size(); ++i) {
        const double x0 = s->use->uv[i][k.direction] - k.value, x1 = s->use->uv[i + 1][k.direction] - k.value;
        if ((x0 < 0.0 && x1 > 0.0) || (x0 > 0.0 && x1 < 0.0))
          out.push_back(edge.t[i] + (edge.t[i + 1] - edge.t[i]) * x0 / (x0 - x1));
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

LineSetup brepEdgeLine(const SurfaceModel& model, int edgeIndex, const EdgeSide& sa, const EdgeSide& sb) {
  const ModelEdge& edge = model.edges[static_cast<size_t>(edgeIndex)];
  const ModelFace& faceA = model.faces[static_cast<size_t>(sa.face)];
  const Surface& surfA = *faceA.surface;
  const Surface& surfB = *model.faces[static_cast<size_t>(sb.face)].surface;
  LineSetup out;
  // Consistently oriented faces travel a shared edge in opposite directions.
  out.record = sharedEdgeRecord(sa.face, sb.face, sa.travelReversed != sb.travelReversed);
  ContinuityRecord& r = out.record;
  r.brepEdge = edgeIndex;
  const bool flipA = sa.faceReversed, flipB = sb.faceReversed != !r.sameOrientation;
  // Parametric jumps: the edge is an iso line on both faces; the unit parameter directions along and
  // across then are those of each face's own parameterization.
  const bool iso = sa.isoDirection >= 0 && sb.isoDirection >= 0;
  const auto axis = [](int dir, double sign) { return dir == 0 ? glm::dvec2(sign, 0.0) : glm::dvec2(0.0, sign); };
  auto isoAxes = [axis](const EdgeSide& s, const glm::dvec2& dp, const glm::dvec2& in, glm::dvec2& along,
                        glm::dvec2& into) {
    const int alongDir = 1 - s.isoDirection;
    along = axis(alongDir, dp[alongDir] < 0.0 ? -1.0 : 1.0);
    into = axis(s.isoDirection, in[s.isoDirection] < 0.0 ? -1.0 : 1.0);
  };
  const auto sides = [&edge, &surfA, &surfB, sa, sb, flipA, flipB, isoAxes](double t, bool unitAxes, CrossingSide& a,
                                                                            CrossingSide& b, SurfaceLocation& la,
                                                                            SurfaceLocation& lb) {
    glm::dvec2 pa, da, pb, db;
    pcurveAt(edge.t, sa.use->uv, t, pa, da);
    pcurveAt(edge.t, sb.use->uv, t, pb, db);
    const glm::dvec2 inA = inward(sa, da), inB = inward(sb, db);
    a.d = surfA.evaluateSided(pa.x, pa.y, sideOf(inA.x), sideOf(inA.y));
    b.d = surfB.evaluateSided(pb.x, pb.y, sideOf(inB.x), sideOf(inB.y));
    la = {sa.face, pa.x, pa.y};
    lb = {sb.face, pb.x, pb.y};
    a.flipNormal = flipA;
    b.flipNormal = flipB;
    if (unitAxes) {
      glm::dvec2 intoA, intoB;
      isoAxes(sa, da, inA, a.along, intoA);
      isoAxes(sb, db, inB, b.along, intoB);
      a.cross = -intoA;  // from A into B on both sides
      b.cross = intoB;
    } else {
      a.along = da;
      b.along = db;
      a.cross = -inA;
      b.cross = inB;
    }
  };
  const auto withUnitAxes = [sides](double t, CrossingSide& a, CrossingSide& b, SurfaceLocation& la,
                                    SurfaceLocation& lb) { sides(t, true, a, b, la, lb); };
  r.parameterizationsMatch = iso && alongDerivativesAgree(withUnitAxes, edge.t.front(), edge.t.back());
  const bool unitAxes = r.parameterizationsMatch;
  out.at = [sides, unitAxes](double t, CrossingSide& a, CrossingSide& b, SurfaceLocation& la, SurfaceLocation& lb) {
    sides(t, unitAxes, a, b, la, lb);
  };
  const ParamDomain& d = faceA.domain;
  const double extent = !iso ? std::max(d.u1 - d.u0, d.v1 - d.v0) : sa.isoDirection == 0 ? d.u1 - d.u0 : d.v1 - d.v0;
  out.floors = jumpFloors(faceSize(faceA), extent);
  out.breaks = edgeBreaks(model, edge, sa, sb);
  const glm::dvec2 first = sa.use->uv.front(), last = sa.use->uv.back();
  out.segment = {first.x, first.y, last.x, last.y};
  out.straight = false;
  return out;
}

}  // namespace

std::vector<LineSetup> brepEdgeLines(const SurfaceModel& model, const std::function<bool(int)>& wanted,
                                     bool bothSides) {
  struct Pair {
    int edge;
    EdgeSide a, b;
  };
  std::vector<Pair> pairs;
  for (size_t e = 0; e < model.edges.size(); ++e) {
    const ModelEdge& edge = model.edges[e];
    if (edge.degenerate || edge.t.size() < 2 || edge.uses.size() < 2 || !(edge.t.back() > edge.t.front())) continue;
    for (size_t i = 0; i < edge.uses.size(); ++i)
      for (size_t j = i + 1; j < edge.uses.size(); ++j) {
        std::optional<EdgeSide> a = edgeSide(model, static_cast<int>(e), static_cast<int>(i));
        std::optional<EdgeSide> b = edgeSide(model, static_cast<int>(e), static_cast<int>(j));
        if (!a || !b || !(wanted(a->face) || wanted(b->face))) continue;
        if (b->face < a->face) std::swap(a, b);  // the lower face first
        pairs.push_back({static_cast<int>(e), *a, *b});
      }
  }
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    return std::tuple(x.a.face, x.b.face, x.edge) < std::tuple(y.a.face, y.b.face, y.edge);
  });
  std::vector<LineSetup> out;
  for (const Pair& p : pairs) {
    out.push_back(brepEdgeLine(model, p.edge, p.a, p.b));
    if (bothSides) out.push_back(brepEdgeLine(model, p.edge, p.b, p.a));
  }
  return out;
}

}  // namespace ab::continuity_detail
