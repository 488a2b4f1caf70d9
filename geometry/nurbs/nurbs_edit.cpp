#include "geometry/nurbs/nurbs_edit.h"

#include "base/format.h"
#include "base/input_error.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ab {
namespace {

const char* dirName(ParamDirection d) { return d == ParamDirection::U ? "u" : "v"; }

// The net seen as curves along `dir`: curve c (0..across-1) has control points pts[c * count + k],
// k = 0..count-1, all sharing degree p and knots. Homogeneous points, so the curve algorithms of Piegl &
// Tiller apply to rational nets unchanged.
struct CurveNet {
  int p = 0, count = 0, across = 0;
  std::vector<double> knots;
  std::vector<glm::dvec4> pts;
  glm::dvec4* curve(int c) { return &pts[static_cast<size_t>(c) * count]; }
};

CurveNet curvesAlong(const NurbsSurface& s, ParamDirection dir) {
  CurveNet n;
  const bool u = dir == ParamDirection::U;
  n.p = u ? s.degreeU() : s.degreeV();
  n.count = u ? s.countU() : s.countV();
  n.across = u ? s.countV() : s.countU();
  n.knots = u ? s.knotsU() : s.knotsV();
  n.pts.resize(static_cast<size_t>(n.count) * n.across);
  for (int c = 0; c < n.across; ++c)
    for (int k = 0; k < n.count; ++k) n.curve(c)[k] = u ? s.controlPoint(k, c) : s.controlPoint(c, k);
  return n;
}

// Builds the surface of `n` (curves along `dir`) with the other direction taken from `s`. A non-rational
// input stays non-rational: its weights are 1 up to rounding after any of these operations.
NurbsSurface fromCurves(const NurbsSurface& s, ParamDirection dir, const CurveNet& n) {
  const bool u = dir == ParamDirection::U;
  const int nu = u ? n.count : s.countU(), nv = u ? s.countV() : n.count;
  std::vector<glm::dvec3> points(static_cast<size_t>(nu) * nv);
  std::vector<double> weights(points.size());
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const glm::dvec4& cw =
          u ? n.pts[static_cast<size_t>(j) * n.count + i] : n.pts[static_cast<size_t>(i) * n.count + j];
      size_t k = static_cast<size_t>(j) * nu + i;
      weights[k] = s.isRational() ? cw.w : 1.0;
      points[k] = glm::dvec3(cw) / cw.w;
    }
  return u ? NurbsSurface(n.p, s.degreeV(), n.knots, s.knotsV(), nu, nv, points, weights)
           : NurbsSurface(s.degreeU(), n.p, s.knotsU(), n.knots, nu, nv, points, weights);
}

NurbsSurface withKnots(const NurbsSurface& s, ParamDirection dir, std::vector<double> knots) {
  const bool u = dir == ParamDirection::U;
  return NurbsSurface(s.degreeU(), s.degreeV(), u ? std::move(knots) : s.knotsU(), u ? s.knotsV() : std::move(knots),
                      s.countU(), s.countV(), s.points(), s.weights());
}

void checkIndex(const NurbsSurface& s, int i, int j) {
  if (i < 0 || i >= s.countU() || j < 0 || j >= s.countV())
    throw GeometryError("control point (" + std::to_string(i) + "," + std::to_string(j) + ") is outside the " +
                        std::to_string(s.countU()) + " x " + std::to_string(s.countV()) + " net (indices from 0)");
}

// Domain [knots[p], knots[count]] of a direction and a check that `value` lies strictly inside.
std::pair<double, double> checkInterior(const CurveNet& n, ParamDirection dir, double value, const char* what) {
  const double lo = n.knots[n.p], hi = n.knots[n.count];
  if (!std::isfinite(value) || !(value > lo && value < hi))
    throw GeometryError(std::string(what) + " " + formatNumber(value) + " in " + dirName(dir) +
                        " is not inside the domain (" + formatNumber(lo) + ", " + formatNumber(hi) + ")");
  return {lo, hi};
}

int multiplicity(const std::vector<double>& knots, double value) {
  return static_cast<int>(std::count(knots.begin(), knots.end(), value));
}

// Piegl & Tiller A5.1 on every curve of the net: insert `value` r times; span k, existing multiplicity m.
void insertKnot(CurveNet& n, double value, int r) {
  const int p = n.p, k = findKnotSpan(n.knots, p, n.count - 1, value);
  const int m = multiplicity(n.knots, value);
  std::vector<double> knots(n.knots.begin(), n.knots.begin() + k + 1);
  knots.insert(knots.end(), static_cast<size_t>(r), value);
  knots.insert(knots.end(), n.knots.begin() + k + 1, n.knots.end());
  CurveNet out = n;
  out.count = n.count + r;
  out.pts.assign(static_cast<size_t>(out.count) * n.across, glm::dvec4(0.0));
  std::vector<double> alpha(static_cast<size_t>((p + 1) * (r + 1)));
  for (int j = 1; j <= r; ++j) {
    const int L = k - p + j;
    for (int i = 0; i <= p - j - m; ++i)
      alpha[static_cast<size_t>(i * (r + 1) + j)] = (value - n.knots[L + i]) / (n.knots[i + k + 1] - n.knots[L + i]);
  }
  std::vector<glm::dvec4> rw(static_cast<size_t>(p + 1));
  for (int c = 0; c < n.across; ++c) {
    const glm::dvec4* P = n.curve(c);
    glm::dvec4* Q = out.curve(c);
    for (int i = 0; i <= k - p; ++i) Q[i] = P[i];
    for (int i = k - m; i < n.count; ++i) Q[i + r] = P[i];
    for (int i = 0; i <= p - m; ++i) rw[i] = P[k - p + i];
    int L = k - p;
    for (int j = 1; j <= r; ++j) {
      L = k - p + j;
      for (int i = 0; i <= p - j - m; ++i) {
        double a = alpha[static_cast<size_t>(i * (r + 1) + j)];
        rw[i] = a * rw[i + 1] + (1.0 - a) * rw[i];
      }
      Q[L] = rw[0];
      Q[k + r - j - m] = rw[p - j - m];
    }
    for (int i = L + 1; i < k - m; ++i) Q[i] = rw[i - L];
  }
  out.knots = std::move(knots);
  n = std::move(out);
}

double distance4(const glm::dvec4& a, const glm::dvec4& b) { return glm::length(a - b); }

// Piegl & Tiller A5.8 for one removal (num = 1) on one curve: knot index r (last copy), multiplicity m.
// Returns false (and leaves P alone) when the curve would move by more than tol (homogeneous distance).
bool removeKnotOnce(const std::vector<double>& U, int p, int r, int m, double value, double tol, glm::dvec4* P,
                    int count) {
  const int ord = p + 1, first = r - p, last = r - m, off = first - 1;
  std::vector<glm::dvec4> temp(static_cast<size_t>(last - off + 2));
  temp[0] = P[off];
  temp[last + 1 - off] = P[last + 1];
  int i = first, j = last, ii = 1, jj = last - off;
  while (j - i > 0) {
    double alfi = (value - U[i]) / (U[i + ord] - U[i]);
    double alfj = (value - U[j]) / (U[j + ord] - U[j]);
    temp[ii] = (P[i] - (1.0 - alfi) * temp[ii - 1]) / alfi;
    temp[jj] = (P[j] - alfj * temp[jj + 1]) / (1.0 - alfj);
    ++i, ++ii, --j, --jj;
  }
  bool ok;
  if (j - i < 0) {
    ok = distance4(temp[ii - 1], temp[jj + 1]) <= tol;
  } else {
    double alfi = (value - U[i]) / (U[i + ord] - U[i]);
    ok = distance4(P[i], alfi * temp[ii + 1] + (1.0 - alfi) * temp[ii - 1]) <= tol;
  }
  if (!ok) return false;
  for (i = first, j = last; j - i > 0; ++i, --j) {
    P[i] = temp[i - off];
    P[j] = temp[j - off];
  }
  const int fout = (2 * r - m - p) / 2;
  for (int k = fout + 1; k < count; ++k) P[k - 1] = P[k];
  return true;
}

std::vector<double> spacedKnots(const CurveNet& n, KnotSpacing spacing, double lo, double hi) {
  const int p = n.p, N = n.count;
  std::vector<double> t(static_cast<size_t>(N + p + 1));
  auto scale = [&](double x) { return x <= 0.0 ? lo : x >= 1.0 ? hi : lo + (hi - lo) * x; };
  if (spacing == KnotSpacing::Uniform) {
    // Knot k at (k - p) / (N - p): equal spacing throughout, domain [0,1] before scaling.
    for (int k = 0; k <= N + p; ++k) t[k] = lo + (hi - lo) * (static_cast<double>(k - p) / (N - p));
    t[p] = lo;
    t[N] = hi;
    return t;
  }
  std::vector<double> params(static_cast<size_t>(N), 0.0);
  for (int k = 0; k < N; ++k) params[k] = static_cast<double>(k) / (N - 1);
  if (spacing == KnotSpacing::ChordLength) {
    // Mean over the curves of the normalized chord-length parameters of their control points.
    std::vector<double> sum(static_cast<size_t>(N), 0.0);
    int used = 0;
    for (int c = 0; c < n.across; ++c) {
      const glm::dvec4* P = &n.pts[static_cast<size_t>(c) * N];
      std::vector<double> len(static_cast<size_t>(N), 0.0);
      for (int k = 1; k < N; ++k)
        len[k] = len[k - 1] + glm::length(glm::dvec3(P[k]) / P[k].w - glm::dvec3(P[k - 1]) / P[k - 1].w);
      if (!(len[N - 1] > 0.0)) continue;
      for (int k = 0; k < N; ++k) sum[k] += len[k] / len[N - 1];
      ++used;
    }
    if (used > 0)
      for (int k = 0; k < N; ++k) params[k] = sum[k] / used;
  }
  for (int k = 0; k <= p; ++k) {
    t[k] = lo;
    t[N + k] = hi;
  }
  for (int j = 1; j <= N - 1 - p; ++j) {
    double a = 0.0;
    if (spacing == KnotSpacing::ClampedUniform) {
      a = static_cast<double>(j) / (N - p);
    } else {
      for (int i = j; i < j + p; ++i) a += params[i];
      a /= p;
    }
    t[j + p] = scale(a);
  }
  return t;
}

}  // namespace

NurbsSurface withControlPointsMoved(const NurbsSurface& s, const std::vector<std::pair<int, int>>& indices,
                                    const glm::dvec3& delta) {
  if (!std::isfinite(delta.x) || !std::isfinite(delta.y) || !std::isfinite(delta.z))
    throw GeometryError("move is not finite");
  std::vector<glm::dvec3> points = s.points();
  for (auto [i, j] : indices) {
    checkIndex(s, i, j);
    points[static_cast<size_t>(j) * s.countU() + i] += delta;
  }
  return NurbsSurface(s.degreeU(), s.degreeV(), s.knotsU(), s.knotsV(), s.countU(), s.countV(), points, s.weights());
}

NurbsSurface withControlPoint(const NurbsSurface& s, int i, int j, const glm::dvec3& point) {
  checkIndex(s, i, j);
  std::vector<glm::dvec3> points = s.points();
  points[static_cast<size_t>(j) * s.countU() + i] = point;
  return NurbsSurface(s.degreeU(), s.degreeV(), s.knotsU(), s.knotsV(), s.countU(), s.countV(), points, s.weights());
}

NurbsSurface withWeight(const NurbsSurface& s, int i, int j, double weight) {
  checkIndex(s, i, j);
  if (!(weight > 0.0) || !std::isfinite(weight))
    throw GeometryError("weight " + formatNumber(weight) + " is not positive");
  std::vector<double> weights = s.weights();
  weights[static_cast<size_t>(j) * s.countU() + i] = weight;
  return NurbsSurface(s.degreeU(), s.degreeV(), s.knotsU(), s.knotsV(), s.countU(), s.countV(), s.points(), weights);
}

NurbsSurface withKnotInserted(const NurbsSurface& s, ParamDirection dir, double value, int times) {
  CurveNet n = curvesAlong(s, dir);
  checkInterior(n, dir, value, "knot");
  const int m = multiplicity(n.knots, value);
  if (times < 1 || m + times > n.p)
    throw GeometryError("knot " + formatNumber(value) + " in " + dirName(dir) + " has multiplicity " +
                        std::to_string(m) + "; inserting it " + std::to_string(times) +
                        " more time(s) would exceed the degree " + std::to_string(n.p));
  insertKnot(n, value, times);
  return fromCurves(s, dir, n);
}

std::optional<NurbsSurface> withKnotRemoved(const NurbsSurface& s, ParamDirection dir, double value, double tolerance) {
  CurveNet n = curvesAlong(s, dir);
  checkInterior(n, dir, value, "knot");
  const int m = multiplicity(n.knots, value);
  if (m == 0) throw GeometryError(formatNumber(value) + " is not a knot in " + dirName(dir));
  const int r = static_cast<int>(std::upper_bound(n.knots.begin(), n.knots.end(), value) - n.knots.begin()) - 1;
  // Piegl & Tiller's bound: a homogeneous distance d * wmin / (1 + |P|max) keeps the curve within d.
  double wmin = INFINITY, pmax = 0.0;
  for (const glm::dvec4& cw : n.pts) {
    wmin = std::min(wmin, cw.w);
    pmax = std::max(pmax, glm::length(glm::dvec3(cw) / cw.w));
  }
  const double tol = tolerance * wmin / (1.0 + pmax);
  for (int c = 0; c < n.across; ++c)
    if (!removeKnotOnce(n.knots, n.p, r, m, value, tol, n.curve(c), n.count)) return std::nullopt;
  // Each curve has one point fewer: compact from stride count to count - 1.
  CurveNet out = n;
  out.count = n.count - 1;
  out.pts.resize(static_cast<size_t>(out.count) * n.across);
  for (int c = 0; c < n.across; ++c)
    for (int k = 0; k < out.count; ++k) out.pts[static_cast<size_t>(c) * out.count + k] = n.curve(c)[k];
  out.knots.erase(out.knots.begin() + r);
  return fromCurves(s, dir, out);
}

NurbsSurface withKnotMoved(const NurbsSurface& s, ParamDirection dir, double from, double to) {
  CurveNet n = curvesAlong(s, dir);
  checkInterior(n, dir, from, "knot");
  if (multiplicity(n.knots, from) == 0) throw GeometryError(formatNumber(from) + " is not a knot in " + dirName(dir));
  auto first = std::lower_bound(n.knots.begin(), n.knots.end(), from);
  auto last = std::upper_bound(n.knots.begin(), n.knots.end(), from);
  const double below = *(first - 1), above = *last;
  if (!std::isfinite(to) || !(to > below && to < above))
    throw GeometryError("knot " + formatNumber(from) + " in " + dirName(dir) + " can move only inside (" +
                        formatNumber(below) + ", " + formatNumber(above) + "), not to " + formatNumber(to));
  std::fill(first, last, to);
  return withKnots(s, dir, n.knots);
}

NurbsSurface withKnotSpacing(const NurbsSurface& s, ParamDirection dir, KnotSpacing spacing) {
  CurveNet n = curvesAlong(s, dir);
  return withKnots(s, dir, spacedKnots(n, spacing, n.knots[n.p], n.knots[n.count]));
}

NurbsSurface withDegreeElevated(const NurbsSurface& s, ParamDirection dir, int times) {
  CurveNet n = curvesAlong(s, dir);
  const int p = n.p, N = n.count;
  const double lo = n.knots[p], hi = n.knots[N];
  if (times < 1 || p + times > kMaxNurbsDegree)
    throw GeometryError("degree " + std::to_string(p) + " in " + dirName(dir) + " raised by " + std::to_string(times) +
                        " is outside 1.." + std::to_string(kMaxNurbsDegree));
  if (multiplicity(n.knots, n.knots[p]) < p + 1 || multiplicity(n.knots, n.knots[N]) < p + 1 ||
      n.knots.front() != n.knots[p] || n.knots.back() != n.knots[N])
    throw GeometryError("degree elevation needs clamped knots in " + std::string(dirName(dir)) +
                        " (end knots of multiplicity degree + 1)");
  // 1. Bezier segments: every interior knot to multiplicity p.
  std::vector<KnotMultiplicity> interior;
  for (const KnotMultiplicity& k : knotMultiplicities(n.knots))
    if (k.value > lo && k.value < hi) interior.push_back(k);
  for (const KnotMultiplicity& k : interior)
    if (k.multiplicity < p) insertKnot(n, k.value, p - k.multiplicity);
  // 2. Elevate each segment `times` times: Q_i = i/(d+1) P_{i-1} + (1 - i/(d+1)) P_i.
  const int segments = static_cast<int>(interior.size()) + 1;
  const int q = p + times;
  CurveNet e;
  e.p = q;
  e.across = n.across;
  e.count = segments * q + 1;
  e.pts.resize(static_cast<size_t>(e.count) * e.across);
  std::vector<glm::dvec4> seg, next;
  for (int c = 0; c < n.across; ++c) {
    for (int g = 0; g < segments; ++g) {
      seg.assign(n.curve(c) + g * p, n.curve(c) + g * p + p + 1);
      for (int d = p; d < q; ++d) {
        next.assign(static_cast<size_t>(d + 2), glm::dvec4(0.0));
        next[0] = seg[0];
        next[d + 1] = seg[d];
        for (int i = 1; i <= d; ++i) {
          double a = static_cast<double>(i) / (d + 1);
          next[i] = a * seg[i - 1] + (1.0 - a) * seg[i];
        }
        seg.swap(next);
      }
      std::copy(seg.begin(), seg.end(), e.curve(c) + g * q);
    }
  }
  e.knots.assign(static_cast<size_t>(q + 1), lo);
  for (const KnotMultiplicity& k : interior) e.knots.insert(e.knots.end(), static_cast<size_t>(q), k.value);
  e.knots.insert(e.knots.end(), static_cast<size_t>(q + 1), hi);
  NurbsSurface out = fromCurves(s, dir, e);
  // 3. Remove the copies added in step 1 (exact up to rounding: the elevated curve has that continuity).
  double extent = 0.0;
  for (const glm::dvec3& pt : s.points()) extent = std::max(extent, glm::length(pt));
  for (const KnotMultiplicity& k : interior)
    for (int r = 0; r < p - k.multiplicity; ++r) {
      auto removed = withKnotRemoved(out, dir, k.value, 1e-9 * (1.0 + extent));
      if (!removed) throw std::logic_error("degree elevation: knot removal failed after elevation");
      out = std::move(*removed);
    }
  return out;
}

std::vector<KnotMultiplicity> knotMultiplicities(const std::vector<double>& knots) {
  std::vector<KnotMultiplicity> out;
  for (double k : knots) {
    if (!out.empty() && out.back().value == k)
      ++out.back().multiplicity;
    else
      out.push_back({k, 1});
  }
  return out;
}

NurbsSurface applyEdit(const NurbsSurface& s, const SurfaceEdit& edit) {
  struct Visitor {
    const NurbsSurface& s;
    NurbsSurface operator()(const MovePointsEdit& e) const { return withControlPointsMoved(s, e.indices, e.delta); }
    NurbsSurface operator()(const SetWeightEdit& e) const { return withWeight(s, e.i, e.j, e.weight); }
    NurbsSurface operator()(const InsertKnotEdit& e) const { return withKnotInserted(s, e.dir, e.value); }
    NurbsSurface operator()(const RemoveKnotEdit& e) const {
      auto r = withKnotRemoved(s, e.dir, e.value, e.tolerance);
      if (!r)
        throw GeometryError("knot " + formatNumber(e.value) + " in " + dirName(e.dir) +
                            " cannot be removed without moving the surface by more than " + formatNumber(e.tolerance));
      return std::move(*r);
    }
    NurbsSurface operator()(const MoveKnotEdit& e) const { return withKnotMoved(s, e.dir, e.from, e.to); }
    NurbsSurface operator()(const KnotSpacingEdit& e) const { return withKnotSpacing(s, e.dir, e.spacing); }
    NurbsSurface operator()(const ElevateDegreeEdit& e) const { return withDegreeElevated(s, e.dir); }
  };
  return std::visit(Visitor{s}, edit);
}

std::string describeEdit(const SurfaceEdit& edit) {
  struct Visitor {
    std::string operator()(const MovePointsEdit& e) const {
      std::string where = e.indices.size() == 1 ? "(" + std::to_string(e.indices[0].first) + "," +
                                                      std::to_string(e.indices[0].second) + ")"
                                                : std::to_string(e.indices.size()) + " points";
      return "move " + where + " by (" + formatNumber(e.delta.x) + ", " + formatNumber(e.delta.y) + ", " +
             formatNumber(e.delta.z) + ")";
    }
    std::string operator()(const SetWeightEdit& e) const {
      return "weight (" + std::to_string(e.i) + "," + std::to_string(e.j) + ") = " + formatNumber(e.weight);
    }
    std::string operator()(const InsertKnotEdit& e) const {
      return std::string("insert knot ") + dirName(e.dir) + " = " + formatNumber(e.value);
    }
    std::string operator()(const RemoveKnotEdit& e) const {
      return std::string("remove knot ") + dirName(e.dir) + " = " + formatNumber(e.value);
    }
    std::string operator()(const MoveKnotEdit& e) const {
      return std::string("move knot ") + dirName(e.dir) + " " + formatNumber(e.from) + " -> " + formatNumber(e.to);
    }
    std::string operator()(const KnotSpacingEdit& e) const {
      const char* names[] = {"uniform", "clamped uniform", "chord length"};
      return std::string(names[static_cast<int>(e.spacing)]) + " knots in " + dirName(e.dir);
    }
    std::string operator()(const ElevateDegreeEdit& e) const {
      return std::string("elevate degree in ") + dirName(e.dir);
    }
  };
  return std::visit(Visitor{}, edit);
}

void EditHistory::push(NurbsSurface s) {
  states_.resize(at_ + 1, states_.front());
  states_.push_back(std::move(s));
  at_ = states_.size() - 1;
}

bool EditHistory::undo() {
  if (!canUndo()) return false;
  --at_;
  return true;
}

bool EditHistory::redo() {
  if (!canRedo()) return false;
  ++at_;
  return true;
}

}  // namespace ab
