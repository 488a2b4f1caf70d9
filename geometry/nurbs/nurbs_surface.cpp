#include "geometry/nurbs/nurbs_surface.h"

#include "base/format.h"
#include "base/input_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ab {
namespace {

void checkKnots(const std::vector<double>& knots, int degree, int count, const char* dir) {
  std::string d(dir);
  if (degree < 1 || degree > kMaxNurbsDegree)
    throw GeometryError("degree in " + d + " is " + std::to_string(degree) + ", must be 1.." +
                        std::to_string(kMaxNurbsDegree));
  if (count < degree + 1)
    throw GeometryError(std::to_string(count) + " control points in " + d + " are too few for degree " +
                        std::to_string(degree) + " (need at least " + std::to_string(degree + 1) + ")");
  size_t expected = static_cast<size_t>(count + degree + 1);
  if (knots.size() != expected)
    throw GeometryError(std::to_string(knots.size()) + " knots in " + d + ", expected " + std::to_string(expected) +
                        " (control points " + std::to_string(count) + " + degree " + std::to_string(degree) + " + 1)");
  for (size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) throw GeometryError("knot " + std::to_string(i) + " in " + d + " is not finite");
    if (i > 0 && knots[i] < knots[i - 1])
      throw GeometryError("knots in " + d + " decrease at index " + std::to_string(i) + " (" +
                          formatNumber(knots[i - 1]) + " > " + formatNumber(knots[i]) + ")");
  }
  const double lo = knots[degree], hi = knots[count];
  for (size_t i = 0; i + degree < knots.size(); ++i)
    if (knots[i] == knots[i + degree] && knots[i] > lo && knots[i] < hi)
      throw GeometryError("interior knot " + formatNumber(knots[i]) + " in " + d +
                          " has multiplicity above the degree " + std::to_string(degree));
  if (!(knots[count] > knots[degree]))
    throw GeometryError("empty parameter domain in " + d + " (knot[" + std::to_string(degree) + "] == knot[" +
                        std::to_string(count) + "])");
  // Each derivative order divides by a knot width once more: below 1e-100 (possible only next to 0, e.g.
  // a denormal span) second derivatives overflow and the whole span evaluates to NaN or infinity.
  for (size_t i = 0; i + 1 < knots.size(); ++i) {
    const double width = knots[i + 1] - knots[i];
    if (width > 0.0 && width < 1e-100)
      throw GeometryError("knot span [" + formatNumber(knots[i]) + ", " + formatNumber(knots[i + 1]) + "] in " + d +
                          " is too narrow to evaluate (width " + formatNumber(width) + ")");
  }
}

std::vector<double> breaks(const std::vector<double>& knots, int degree, int count) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(std::max(count - degree + 1, 1)));  // at most one per knot from degree to count
  for (int i = degree; i <= count; ++i)
    if (out.empty() || knots[i] > out.back()) out.push_back(knots[i]);
  return out;
}

}  // namespace

int findKnotSpan(const std::vector<double>& knots, int degree, int n, double t) {
  return shared::findSpan(knots.data(), 0, degree, n, t);
}

int findKnotSpanSided(const std::vector<double>& knots, int degree, int n, double t, ParamSide side) {
  if (side == ParamSide::Above || t <= knots[degree] || t > knots[n + 1]) return findKnotSpan(knots, degree, n, t);
  // Largest i in [degree, n] with knots[i] < t; knots[i+1] >= t > knots[i] makes the span non-empty.
  auto it = std::lower_bound(knots.begin() + degree, knots.begin() + n + 1, t);
  return static_cast<int>(it - knots.begin()) - 1;
}

void basisFunctionDerivatives(const std::vector<double>& knots, int span, int degree, double t, int nd,
                              double ders[][kMaxNurbsDegree + 1]) {
  double d[3][shared::kBasisSize];
  shared::basisDerivatives(knots.data(), 0, span, degree, t, d[0], d[1], d[2]);
  for (int k = 0; k <= nd; ++k)
    for (int j = 0; j <= degree; ++j) ders[k][j] = k <= 2 ? d[k][j] : 0.0;
  if (nd >= 3 && degree >= 3) basisThirdDerivatives(knots, span, degree, t, ders[3]);
}

void basisThirdDerivatives(const std::vector<double>& knots, int span, int degree, double t,
                           double d3[kMaxNurbsDegree + 1]) {
  // d3 N_{i,p} = p (d2 N_{i,p-1} / (u_{i+p} - u_i) - d2 N_{i+1,p-1} / (u_{i+p+1} - u_{i+1})), with the degree
  // p-1 functions of the same span (N_{span-p+1+m,p-1}, m = 0..p-1); terms over empty knot intervals vanish.
  const int p = degree;
  double lower[3][shared::kBasisSize];
  shared::basisDerivatives(knots.data(), 0, span, p - 1, t, lower[0], lower[1], lower[2]);
  for (int j = 0; j <= p; ++j) {
    const int i = span - p + j;
    double v = 0.0;
    if (j >= 1 && knots[i + p] > knots[i]) v += lower[2][j - 1] / (knots[i + p] - knots[i]);
    if (j <= p - 1 && knots[i + p + 1] > knots[i + 1]) v -= lower[2][j] / (knots[i + p + 1] - knots[i + 1]);
    d3[j] = p * v;
  }
}

NurbsSurface::NurbsSurface(int degreeU, int degreeV, std::vector<double> knotsU, std::vector<double> knotsV, int nu,
                           int nv, const std::vector<glm::dvec3>& controlPoints, const std::vector<double>& weights)
    : p_(degreeU),
      q_(degreeV),
      nu_(nu),
      nv_(nv),
      rational_(false),
      knotsU_(std::move(knotsU)),
      knotsV_(std::move(knotsV)) {
  checkKnots(knotsU_, p_, nu_, "u");
  checkKnots(knotsV_, q_, nv_, "v");
  size_t count = static_cast<size_t>(nu) * nv;
  if (controlPoints.size() != count)
    throw GeometryError(std::to_string(controlPoints.size()) + " control points given, expected " + std::to_string(nu) +
                        " x " + std::to_string(nv) + " = " + std::to_string(count));
  if (!weights.empty() && weights.size() != count)
    throw GeometryError(std::to_string(weights.size()) + " weights given, expected " + std::to_string(count));
  cw_.resize(count);
  for (size_t k = 0; k < count; ++k) {
    double w = weights.empty() ? 1.0 : weights[k];
    const glm::dvec3& c = controlPoints[k];
    if (!(w > 0.0) || !std::isfinite(w))
      throw GeometryError("weight " + formatNumber(w) + " of control point " + std::to_string(k) + " is not positive");
    // Homogeneous sums of such weights underflow to 0 (0/0 everywhere); relative ranges of weights are
    // fine, so only magnitudes near the ends of the double range are refused.
    if (w < 1e-150 || w > 1e150)
      throw GeometryError("weight " + formatNumber(w) + " of control point " + std::to_string(k) +
                          " is outside [1e-150, 1e150], where rational evaluation underflows or overflows");
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z))
      throw GeometryError("control point " + std::to_string(k) + " is not finite");
    if (w != 1.0) rational_ = true;
    cw_[k] = glm::dvec4(c * w, w);
  }
  points_ = controlPoints;
}

std::vector<double> NurbsSurface::weights() const {
  std::vector<double> w(cw_.size());
  for (size_t k = 0; k < cw_.size(); ++k) w[k] = cw_[k].w;
  return w;
}

NurbsSurface NurbsSurface::fromHomogeneous(int degreeU, int degreeV, std::vector<double> knotsU,
                                           std::vector<double> knotsV, int nu, int nv, std::vector<glm::dvec4> cw) {
  std::vector<glm::dvec3> points;
  std::vector<double> weights;
  for (const glm::dvec4& c : cw) {
    points.push_back(glm::dvec3(c) / c.w);
    weights.push_back(c.w);
  }
  NurbsSurface s(degreeU, degreeV, std::move(knotsU), std::move(knotsV), nu, nv, points, weights);
  s.cw_ = std::move(cw);  // checked above; kept exactly rather than recomputed as (c / w) * w
  return s;
}

ParamDomain NurbsSurface::domain() const { return {knotsU_[p_], knotsU_[nu_], knotsV_[q_], knotsV_[nv_]}; }

std::vector<double> NurbsSurface::spanBreaksU() const { return breaks(knotsU_, p_, nu_); }
std::vector<double> NurbsSurface::spanBreaksV() const { return breaks(knotsV_, q_, nv_); }

std::vector<KnotLine> NurbsSurface::knotLines() const {
  std::vector<KnotLine> out;
  auto add = [&out](const std::vector<double>& knots, int degree, int count, int direction) {
    const double lo = knots[degree], hi = knots[count];
    for (size_t i = 0; i < knots.size();) {
      size_t j = i;
      while (j < knots.size() && knots[j] == knots[i]) ++j;
      if (knots[i] > lo && knots[i] < hi) out.push_back({direction, knots[i], static_cast<int>(j - i), degree});
      i = j;
    }
  };
  add(knotsU_, p_, nu_, 0);
  add(knotsV_, q_, nv_, 1);
  return out;
}

SurfaceDerivatives NurbsSurface::evaluateSided(double u, double v, ParamSide sideU, ParamSide sideV) const {
  const int su = findKnotSpanSided(knotsU_, p_, nu_ - 1, u, sideU);
  const int sv = findKnotSpanSided(knotsV_, q_, nv_ - 1, v, sideV);
  return derivativesInSpan(su, sv, u, v, SurfaceDerivatives::kMaxOrder);
}

SurfaceDerivatives NurbsSurface::derivativesInSpan(int su, int sv, double u, double v, int order) const {
  constexpr int kN = SurfaceDerivatives::kMaxOrder + 1;
  order = std::clamp(order, 0, SurfaceDerivatives::kMaxOrder);
  double nu[kN][kMaxNurbsDegree + 1], nv[kN][kMaxNurbsDegree + 1];
  basisFunctionDerivatives(knotsU_, su, p_, u, order, nu);
  basisFunctionDerivatives(knotsV_, sv, q_, v, order, nv);
  // Homogeneous derivatives A^(k,l), k + l <= order.
  glm::dvec4 a[kN][kN] = {};
  for (int l = 0; l <= q_; ++l) {
    const glm::dvec4* row = &cw_[static_cast<size_t>(sv - q_ + l) * nu_ + (su - p_)];
    glm::dvec4 t[kN] = {};
    for (int k = 0; k <= p_; ++k)
      for (int i = 0; i <= order; ++i) t[i] += nu[i][k] * row[k];
    for (int i = 0; i <= order; ++i)
      for (int j = 0; i + j <= order; ++j) a[i][j] += nv[j][l] * t[i];
  }
  // A4.4: S^(k,l) = (A^(k,l) - sum over (i,j) != (0,0) of C(k,i) C(l,j) w^(i,j) S^(k-i,l-j)) / w.
  static constexpr double kBinomial[kN][kN] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
  SurfaceDerivatives out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto& r : out.d)
    for (glm::dvec3& x : r) x = glm::dvec3(nan);
  out.order = order;
  for (int k = 0; k <= order; ++k)
    for (int l = 0; k + l <= order; ++l) {
      glm::dvec3 x(a[k][l]);
      for (int i = 0; i <= k; ++i)
        for (int j = 0; j <= l; ++j)
          if (i + j > 0) x -= kBinomial[k][i] * kBinomial[l][j] * a[i][j].w * out.d[k - i][l - j];
      out.d[k][l] = x / a[0][0].w;
    }
  return out;
}

SurfaceSample NurbsSurface::evaluate(double u, double v) const {
  return shared::evaluateNurbs(knotsU_.data(), 0, knotsV_.data(), 0, cw_.data(), 0, p_, q_, nu_, nv_, u, v);
}

void NurbsSurface::evaluateGrid(std::span<const double> us, std::span<const double> vs,
                                std::span<SurfaceSample> out) const {
  // What evaluate() does per point, with each parameter's span and basis computed once.
  struct Basis {
    int span;
    double d0[shared::kBasisSize], d1[shared::kBasisSize], d2[shared::kBasisSize];
  };
  auto basis = [](const std::vector<double>& knots, int p, int n, std::span<const double> ts, std::vector<Basis>& to) {
    to.resize(ts.size());
    for (std::size_t k = 0; k < ts.size(); ++k) {
      to[k].span = shared::findSpan(knots.data(), 0, p, n - 1, ts[k]);
      shared::basisDerivatives(knots.data(), 0, to[k].span, p, ts[k], to[k].d0, to[k].d1, to[k].d2);
    }
  };
  // Scratch kept per thread (the planner and the face mesher ask per span and per face).
  thread_local std::vector<Basis> bu, bv;
  thread_local std::vector<glm::dvec4> rowSums;
  basis(knotsU_, p_, nu_, us, bu);
  basis(knotsV_, q_, nv_, vs, bv);
  // shared::homogeneousDerivatives' sums along u (t0, t1, t2 per control row l of the v span) depend on the
  // column and the v span only: computed once per column and v span, and reused by every v in that span.
  // The same products summed in the same order as there, so every sample has the same bits as
  // shared::homogeneousDerivatives gives it.
  const std::size_t rows = static_cast<std::size_t>(q_) + 1;
  rowSums.resize(us.size() * rows * 3);
  thread_local std::vector<glm::dvec3> origins;  // of each column's span block in the current v span
  origins.resize(us.size());
  int sumsSpan = -1;
  for (std::size_t b = 0; b < vs.size(); ++b) {
    const Basis& nv = bv[b];
    if (nv.span != sumsSpan) {
      sumsSpan = nv.span;
      for (std::size_t a = 0; a < us.size(); ++a) {
        const glm::dvec4* block = cw_.data() + static_cast<std::size_t>(nv.span - q_) * static_cast<std::size_t>(nu_) +
                                  static_cast<std::size_t>(bu[a].span - p_);
        origins[a] = shared::blockOrigin(block[0]);
        for (int l = 0; l <= q_; ++l) {
          const glm::dvec4* row = block + static_cast<std::size_t>(l) * static_cast<std::size_t>(nu_);
          glm::dvec4 t0(0.0), t1(0.0), t2(0.0);
          for (int k = 0; k <= p_; ++k) {
            const glm::dvec4 cw = shared::relativeTo(row[k], origins[a]);
            t0 += bu[a].d0[k] * cw;
            t1 += bu[a].d1[k] * cw;
            t2 += bu[a].d2[k] * cw;
          }
          glm::dvec4* t = &rowSums[(a * rows + static_cast<std::size_t>(l)) * 3];
          t[0] = t0, t[1] = t1, t[2] = t2;
        }
      }
    }
    for (std::size_t a = 0; a < us.size(); ++a) {
      shared::HomogeneousDerivs h;
      h.a00 = h.a10 = h.a01 = h.a20 = h.a11 = h.a02 = glm::dvec4(0.0);
      h.origin = origins[a];
      for (int l = 0; l <= q_; ++l) {
        const glm::dvec4* t = &rowSums[(a * rows + static_cast<std::size_t>(l)) * 3];
        h.a00 += nv.d0[l] * t[0];
        h.a01 += nv.d1[l] * t[0];
        h.a02 += nv.d2[l] * t[0];
        h.a10 += nv.d0[l] * t[1];
        h.a11 += nv.d1[l] * t[1];
        h.a20 += nv.d0[l] * t[2];
      }
      out[a + b * us.size()] = shared::rationalDerivatives(h);
    }
  }
}

namespace {

// NurbsSurface::position's sums for degrees P, Q (P, Q < 0: the run-time p, q): the same operations in the same
// order whatever the degrees, so every instance gives the same bits; a fixed degree lets the compiler unroll
// the basis recurrences and the sums (planes, cylinders and cones: degrees 1 and 2, most B-rep faces).
template <int P, int Q>
glm::dvec3 positionInSpans(const double* knotsU, const double* knotsV, const glm::dvec4* cw, std::size_t nu, int p,
                           int q, int spanU, int spanV, double u, double v) {
  if constexpr (P >= 0) p = P;
  if constexpr (Q >= 0) q = Q;
  double bu[shared::kBasisSize], bv[shared::kBasisSize];
  shared::basisValues(knotsU, 0, spanU, p, u, bu);
  shared::basisValues(knotsV, 0, spanV, q, v, bv);
  // As shared::homogeneousDerivatives' a00: relative to the span block's first point, along u per control row,
  // then along v.
  const glm::dvec4* block = cw + static_cast<std::size_t>(spanV - q) * nu + static_cast<std::size_t>(spanU - p);
  const glm::dvec3 origin = shared::blockOrigin(block[0]);
  glm::dvec4 a00(0.0);
  for (int l = 0; l <= q; ++l) {
    const glm::dvec4* row = block + static_cast<std::size_t>(l) * nu;
    glm::dvec4 t0(0.0);
    for (int k = 0; k <= p; ++k) t0 += bu[k] * shared::relativeTo(row[k], origin);
    a00 += bv[l] * t0;
  }
  const double inv = 1.0 / a00.w;
  return glm::dvec3(a00.x, a00.y, a00.z) * inv + origin;
}

}  // namespace

glm::dvec3 NurbsSurface::position(double u, double v) const {
  const int spanU = shared::findSpan(knotsU_.data(), 0, p_, nu_ - 1, u);
  const int spanV = shared::findSpan(knotsV_.data(), 0, q_, nv_ - 1, v);
  const std::size_t nu = static_cast<std::size_t>(nu_);
  auto run = [&]<int P, int Q>() {
    return positionInSpans<P, Q>(knotsU_.data(), knotsV_.data(), cw_.data(), nu, p_, q_, spanU, spanV, u, v);
  };
  switch (p_ <= 3 && q_ <= 3 ? p_ * 4 + q_ : -1) {
    case 1 * 4 + 1:
      return run.template operator()<1, 1>();
    case 1 * 4 + 2:
      return run.template operator()<1, 2>();
    case 2 * 4 + 1:
      return run.template operator()<2, 1>();
    case 2 * 4 + 2:
      return run.template operator()<2, 2>();
    case 3 * 4 + 3:
      return run.template operator()<3, 3>();
    default:
      return run.template operator()<-1, -1>();
  }
}

}  // namespace ab
