#include "geometry/nurbs/reparam_nurbs_surface.h"

#include "base/input_error.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ab {

ParamMap ParamMap::halfAngle(std::vector<double> breaks) {
  if (breaks.size() < 2) throw GeometryError("half-angle map needs at least one span");
  for (size_t i = 1; i < breaks.size(); ++i)
    if (!(breaks[i] > breaks[i - 1] && breaks[i] - breaks[i - 1] < 2.0 * M_PI))
      throw GeometryError("half-angle map spans must increase and be shorter than 2 pi");
  ParamMap m;
  m.breaks_ = std::move(breaks);
  for (size_t i = 1; i < m.breaks_.size(); ++i)
    m.tanQuarter_.push_back(std::tan(0.25 * (m.breaks_[i] - m.breaks_[i - 1])));
  return m;
}

ParamMap::Value ParamMap::at(double t, ParamSide side) const {
  if (breaks_.empty()) return {t, 1.0, 0.0, 0.0};
  // Last span whose start is <= t (Above) or < t (Below), clamped to the existing spans.
  const auto it = side == ParamSide::Above ? std::upper_bound(breaks_.begin() + 1, breaks_.end() - 1, t)
                                           : std::lower_bound(breaks_.begin() + 1, breaks_.end() - 1, t);
  const double a = *(it - 1), b = *it, d = b - a, mid = 0.5 * (a + b);
  const double c = tanQuarter_[static_cast<size_t>(it - breaks_.begin() - 1)], x = 0.5 * (t - mid), tx = std::tan(x);
  const double ds = d / (4.0 * c) * (1.0 + tx * tx);
  // d/dt sec^2(x) = sec^2(x) tan(x) and d/dt tan(x) = sec^2(x) / 2 since dx/dt = 1/2.
  // Breaks are fixed points of the map: keep them exact, so one-sided evaluation at a knot stays on its side.
  const double s = t == a || t == b ? t : mid + d * tx / (2.0 * c);
  return {s, ds, ds * tx, ds * tx * tx + 0.5 * ds * (1.0 + tx * tx)};
}

double ParamMap::value(double t) const {
  if (breaks_.empty()) return t;
  // As at(t, Above), without the derivatives (and without the tangent at a break, a fixed point).
  const auto it = std::upper_bound(breaks_.begin() + 1, breaks_.end() - 1, t);
  const double a = *(it - 1), b = *it;
  if (t == a || t == b) return t;
  const double d = b - a, mid = 0.5 * (a + b), c = tanQuarter_[static_cast<size_t>(it - breaks_.begin() - 1)];
  return mid + d * std::tan(0.5 * (t - mid)) / (2.0 * c);
}

double ParamMap::inverse(double s) const {
  if (breaks_.empty() || std::binary_search(breaks_.begin(), breaks_.end(), s)) return s;
  double lo = breaks_.front(), hi = breaks_.back();
  for (int i = 0; i < 200 && lo < hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    ((*this)(mid).s < s ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ReparamNurbsSurface::ReparamNurbsSurface(std::shared_ptr<const NurbsSurface> nurbs, ParamMap mapU, ParamMap mapV)
    : nurbs_(std::move(nurbs)), mapU_(std::move(mapU)), mapV_(std::move(mapV)) {}

namespace {

// The chain rule of evaluate(): the NURBS sample n at (s(u), s(v)) in the native parameters.
SurfaceSample chained(const SurfaceSample& n, const ParamMap::Value& a, const ParamMap::Value& b) {
  SurfaceSample s;
  s.p = n.p;
  s.su = n.su * a.ds;
  s.sv = n.sv * b.ds;
  s.suu = n.suu * (a.ds * a.ds) + n.su * a.dds;
  s.suv = n.suv * (a.ds * b.ds);
  s.svv = n.svv * (b.ds * b.ds) + n.sv * b.dds;
  return s;
}

}  // namespace

SurfaceSample ReparamNurbsSurface::evaluate(double u, double v) const {
  const ParamMap::Value a = mapU_(u), b = mapV_(v);
  return chained(nurbs_->evaluate(a.s, b.s), a, b);
}

void ReparamNurbsSurface::evaluateGrid(std::span<const double> us, std::span<const double> vs,
                                       std::span<SurfaceSample> out) const {
  // Scratch kept per thread (the planner and the face mesher ask per span and per face).
  thread_local std::vector<ParamMap::Value> a, b;
  thread_local std::vector<double> su, sv;
  a.resize(us.size()), b.resize(vs.size()), su.resize(us.size()), sv.resize(vs.size());
  for (std::size_t k = 0; k < us.size(); ++k) su[k] = (a[k] = mapU_(us[k])).s;
  for (std::size_t k = 0; k < vs.size(); ++k) sv[k] = (b[k] = mapV_(vs[k])).s;
  nurbs_->evaluateGrid(su, sv, out);
  for (std::size_t j = 0; j < vs.size(); ++j)
    for (std::size_t i = 0; i < us.size(); ++i) {
      SurfaceSample& s = out[i + j * us.size()];
      s = chained(s, a[i], b[j]);
    }
}

std::vector<KnotLine> ReparamNurbsSurface::knotLines() const {
  std::vector<KnotLine> lines = nurbs_->knotLines();
  for (KnotLine& k : lines) k.value = (k.direction == 0 ? mapU_ : mapV_).inverse(k.value);
  return lines;
}

SurfaceDerivatives ReparamNurbsSurface::evaluateSided(double u, double v, ParamSide sideU, ParamSide sideV) const {
  const ParamMap::Value a = mapU_.at(u, sideU), b = mapV_.at(v, sideV);
  const SurfaceDerivatives n = nurbs_->evaluateSided(a.s, b.s, sideU, sideV);
  // d^k/dt^k = sum_i c[k][i] d^i/ds^i for a map s(t): rows 1 | ds | ds^2, dds | ds^3, 3 ds dds, ddds.
  constexpr int kN = SurfaceDerivatives::kMaxOrder + 1;
  auto chain = [](const ParamMap::Value& m, double c[kN][kN]) {
    for (int i = 0; i < kN; ++i)
      for (int j = 0; j < kN; ++j) c[i][j] = 0.0;
    c[0][0] = 1.0;
    c[1][1] = m.ds;
    c[2][2] = m.ds * m.ds;
    c[2][1] = m.dds;
    c[3][3] = m.ds * m.ds * m.ds;
    c[3][2] = 3.0 * m.ds * m.dds;
    c[3][1] = m.ddds;
  };
  double cu[kN][kN], cv[kN][kN];
  chain(a, cu);
  chain(b, cv);
  SurfaceDerivatives out = n;
  for (int k = 0; k <= n.order; ++k)
    for (int l = 0; k + l <= n.order; ++l) {
      glm::dvec3 x(0.0);
      for (int i = 0; i <= k; ++i)
        for (int j = 0; j <= l; ++j)
          if (cu[k][i] != 0.0 && cv[l][j] != 0.0) x += cu[k][i] * cv[l][j] * n.d[i][j];
      out.d[k][l] = x;
    }
  return out;
}

std::string ReparamNurbsSurface::kind() const {
  std::string k = nurbs_->kind();
  if (!mapU_.isIdentity() && !mapV_.isIdentity()) return k + " (angular u, v)";
  if (!mapU_.isIdentity()) return k + " (angular u)";
  if (!mapV_.isIdentity()) return k + " (angular v)";
  return k;
}

}  // namespace ab
