#include "geometry/analysis/surface_newton.h"

#include "geometry/brep/trim_region.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ab {
namespace {

constexpr int kMaxSteps = 40;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Where the search stands: parameters, what was evaluated there and half the squared distance.
struct State {
  double u = 0, v = 0;
  SurfaceSample s;
  glm::dvec3 r{0.0};  // S - x
  double f = kInf;
};

State evaluateAt(const ModelFace& face, double u, double v, const glm::dvec3& x) {
  State st{u, v, face.surface->evaluate(u, v)};
  st.r = st.s.p - x;
  st.f = finite(st.s.p) ? 0.5 * glm::dot(st.r, st.r) : kInf;
  return st;
}

ClosestPoint result(const State& st, int faceIndex, int steps, bool converged) {
  return {{faceIndex, st.u, st.v}, st.s.p, std::sqrt(2.0 * st.f), steps, converged};
}

// Gradient components of the free parameters (a parameter on a domain edge whose descent direction leaves
// the domain is held), scaled to lengths: |Su.(S-x)| / |Su|, the tangential residual along Su.
struct Gradient {
  double gu = 0, gv = 0;
  bool holdU = false, holdV = false;
  double residualU = 0, residualV = 0;
};

Gradient gradientAt(const State& st, const ParamDomain& d) {
  Gradient g;
  g.gu = glm::dot(st.r, st.s.su);
  g.gv = glm::dot(st.r, st.s.sv);
  g.holdU = (st.u <= d.u0 && g.gu > 0) || (st.u >= d.u1 && g.gu < 0);
  g.holdV = (st.v <= d.v0 && g.gv > 0) || (st.v >= d.v1 && g.gv < 0);
  const double lu = glm::length(st.s.su), lv = glm::length(st.s.sv);
  g.residualU = g.holdU || !(lu > 0) ? 0.0 : std::abs(g.gu) / lu;
  g.residualV = g.holdV || !(lv > 0) ? 0.0 : std::abs(g.gv) / lv;
  return g;
}

// Newton step for the free parameters (Gauss-Newton where the Hessian is not positive definite).
void newtonStep(const State& st, const Gradient& g, double& du, double& dv) {
  const SurfaceSample& s = st.s;
  const double guu = glm::dot(s.su, s.su), guv = glm::dot(s.su, s.sv), gvv = glm::dot(s.sv, s.sv);
  double huu = guu + glm::dot(st.r, s.suu), huv = guv + glm::dot(st.r, s.suv), hvv = gvv + glm::dot(st.r, s.svv);
  du = dv = 0.0;
  if (g.holdU || g.holdV) {
    if (!g.holdU) du = -g.gu / (huu > 0 ? huu : std::max(guu, 1e-300));
    if (!g.holdV) dv = -g.gv / (hvv > 0 ? hvv : std::max(gvv, 1e-300));
    return;
  }
  double det = huu * hvv - huv * huv;
  if (!(huu > 0 && det > 0)) {
    huu = guu, huv = guv, hvv = gvv;
    det = huu * hvv - huv * huv;
  }
  if (det > 1e-14 * huu * hvv && det > 0) {
    du = -(hvv * g.gu - huv * g.gv) / det;
    dv = -(huu * g.gv - huv * g.gu) / det;
  } else {  // degenerate metric (pole, collapsed edge): steepest descent scaled by the larger metric
    const double scale = 1.0 / std::max({huu, hvv, 1e-300});
    du = -g.gu * scale;
    dv = -g.gv * scale;
  }
}

// The local minimum of the distance over the face's domain rectangle (trims not applied).
ClosestPoint minimizeInDomain(const ModelFace& face, int faceIndex, double u, double v, const glm::dvec3& x,
                              double tolerance) {
  const ParamDomain& d = face.domain;
  State st = evaluateAt(face, std::clamp(u, d.u0, d.u1), std::clamp(v, d.v0, d.v1), x);
  ClosestPoint out;
  int step = 0;
  for (; step < kMaxSteps && std::isfinite(st.f); ++step) {
    const Gradient g = gradientAt(st, d);
    if (g.residualU <= tolerance && g.residualV <= tolerance) {
      out.converged = true;
      break;
    }
    double du, dv;
    newtonStep(st, g, du, dv);
    const double gradNorm = std::hypot(g.residualU, g.residualV);
    bool accepted = false;
    for (double damp = 1.0; damp > 1e-5; damp *= 0.5) {
      const double nu = std::clamp(st.u + damp * du, d.u0, d.u1), nv = std::clamp(st.v + damp * dv, d.v0, d.v1);
      if (nu == st.u && nv == st.v) break;
      const State next = evaluateAt(face, nu, nv, x);
      if (!std::isfinite(next.f)) continue;  // e.g. beyond a Loop triangle's diagonal
      // Near the minimum f changes by less than its rounding; a smaller residual then decides.
      const bool better =
          next.f < st.f || (next.f <= st.f * (1 + 1e-13) + 1e-300 &&
                            std::hypot(gradientAt(next, d).residualU, gradientAt(next, d).residualV) < gradNorm);
      if (better) {
        st = next;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
  }
  return result(st, faceIndex, step, out.converged);
}

// Nearest point of the segment uv(s) = a + s (b - a), s in [0,1], of a trim loop, by 1D Newton from s0.
ClosestPoint minimizeOnSegment(const ModelFace& face, int faceIndex, const glm::dvec2& a, const glm::dvec2& b,
                               double s0, const glm::dvec3& x, double tolerance) {
  const ParamDomain& d = face.domain;
  const glm::dvec2 e = b - a;
  auto at = [&](double s) {
    const glm::dvec2 uv = a + s * e;
    return evaluateAt(face, std::clamp(uv.x, d.u0, d.u1), std::clamp(uv.y, d.v0, d.v1), x);
  };
  double s = s0;
  State st = at(s);
  ClosestPoint out;
  int step = 0;
  for (; step < kMaxSteps && std::isfinite(st.f); ++step) {
    const glm::dvec3 tangent = e.x * st.s.su + e.y * st.s.sv;
    const double g = glm::dot(st.r, tangent), len = glm::length(tangent);
    const bool hold = (s <= 0 && g > 0) || (s >= 1 && g < 0);
    const double residual = hold || !(len > 0) ? 0.0 : std::abs(g) / len;
    if (residual <= tolerance) {
      out.converged = true;
      break;
    }
    double h = glm::dot(tangent, tangent) +
               glm::dot(st.r, e.x * e.x * st.s.suu + 2 * e.x * e.y * st.s.suv + e.y * e.y * st.s.svv);
    if (!(h > 0)) h = std::max(glm::dot(tangent, tangent), 1e-300);
    const double ds = -g / h;
    bool accepted = false;
    for (double damp = 1.0; damp > 1e-5; damp *= 0.5) {
      const double ns = std::clamp(s + damp * ds, 0.0, 1.0);
      if (ns == s) break;
      const State next = at(ns);
      if (next.f < st.f || (next.f <= st.f * (1 + 1e-13) && damp == 1.0)) {
        s = ns;
        st = next;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
  }
  return result(st, faceIndex, step, out.converged);
}

// The nearest point of the image of the face's trim loops: the segments next to the loop vertices nearest
// in space are refined.
ClosestPoint nearestOnTrimLoops(const ModelFace& face, int faceIndex, const glm::dvec3& x, double tolerance) {
  constexpr int kStarts = 4;
  struct Vertex {
    double distance;
    int loop, index;
  };
  std::array<Vertex, kStarts> nearest;
  nearest.fill({kInf, -1, -1});
  const ParamDomain& d = face.domain;
  for (int l = 0; l < static_cast<int>(face.trims.size()); ++l) {
    const std::vector<glm::dvec2>& uv = face.trims[static_cast<std::size_t>(l)].uv;
    for (int i = 0; i < static_cast<int>(uv.size()); ++i) {
      const glm::dvec2& p = uv[static_cast<std::size_t>(i)];
      const State st = evaluateAt(face, std::clamp(p.x, d.u0, d.u1), std::clamp(p.y, d.v0, d.v1), x);
      const Vertex cand{std::sqrt(2.0 * st.f), l, i};
      if (!(cand.distance < nearest.back().distance)) continue;
      nearest.back() = cand;
      std::sort(nearest.begin(), nearest.end(),
                [](const Vertex& a, const Vertex& b) { return a.distance < b.distance; });
    }
  }
  ClosestPoint best;
  best.distance = kInf;
  for (const Vertex& start : nearest) {
    if (start.loop < 0) continue;
    const std::vector<glm::dvec2>& uv = face.trims[static_cast<std::size_t>(start.loop)].uv;
    const int n = static_cast<int>(uv.size());
    const glm::dvec2& p = uv[static_cast<std::size_t>(start.index)];
    const glm::dvec2& next = uv[static_cast<std::size_t>((start.index + 1) % n)];
    const glm::dvec2& prev = uv[static_cast<std::size_t>((start.index + n - 1) % n)];
    for (const ClosestPoint& c : {minimizeOnSegment(face, faceIndex, p, next, 0.0, x, tolerance),
                                  minimizeOnSegment(face, faceIndex, prev, p, 1.0, x, tolerance)})
      if (c.distance < best.distance) best = c;
  }
  return best;
}

}  // namespace

ClosestPoint refineClosestPoint(const ModelFace& face, int faceIndex, double u, double v, const glm::dvec3& x,
                                double modelSize) {
  const double tolerance = 1e-12 * modelSize;
  ClosestPoint c = minimizeInDomain(face, faceIndex, u, v, x, tolerance);
  if (face.trims.empty() || insideTrimmedRegion(face, c.location.u, c.location.v)) return c;
  const ClosestPoint onLoop = nearestOnTrimLoops(face, faceIndex, x, tolerance);
  return std::isfinite(onLoop.distance) ? onLoop : c;
}

namespace {

// Solves [a b c] x = r by Cramer's rule; false when singular.
bool solve3(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& r, glm::dvec3& x) {
  const double det = glm::dot(a, glm::cross(b, c));
  const double scale = glm::length(a) * glm::length(b) * glm::length(c);
  if (!(std::abs(det) > 1e-14 * scale)) return false;
  x = {glm::dot(r, glm::cross(b, c)) / det, glm::dot(a, glm::cross(r, c)) / det, glm::dot(a, glm::cross(b, r)) / det};
  return true;
}

}  // namespace

namespace {

// Newton from (u, v, t) (clamped to the domain); false when it does not converge inside the trimmed domain
// (or, with trimSlack, near the seed's ray parameter t).
bool newtonRayHit(const ModelFace& face, int faceIndex, double u, double v, double t, const glm::dvec3& origin,
                  const glm::dvec3& direction, double tolerance, double trimSlack, RayFaceHit& hit) {
  const ParamDomain& d = face.domain;
  auto residualAt = [&](double uu, double vv, double tt, SurfaceSample& s) {
    s = face.surface->evaluate(uu, vv);
    return s.p - (origin + tt * direction);
  };
  SurfaceSample s;
  double cu = std::clamp(u, d.u0, d.u1), cv = std::clamp(v, d.v0, d.v1), ct = t;
  glm::dvec3 F = residualAt(cu, cv, ct, s);
  double norm = glm::length(F);
  bool converged = norm <= tolerance;
  for (int step = 0; step < 30 && !converged && std::isfinite(norm); ++step) {
    glm::dvec3 delta;
    if (!solve3(s.su, s.sv, -direction, -F, delta)) break;
    bool accepted = false;
    for (double damp = 1.0; damp > 1e-4; damp *= 0.5) {
      const double nu = std::clamp(cu + damp * delta.x, d.u0, d.u1), nv = std::clamp(cv + damp * delta.y, d.v0, d.v1);
      const double nt = ct + damp * delta.z;
      SurfaceSample ns;
      const glm::dvec3 nF = residualAt(nu, nv, nt, ns);
      const double nn = glm::length(nF);
      if (nn < norm) {
        cu = nu, cv = nv, ct = nt, norm = nn, F = nF, s = ns;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
    converged = norm <= tolerance;
  }
  if (!converged) return false;
  if (!insideTrimmedRegion(face, cu, cv) &&
      !(trimSlack > 0.0 && std::abs(ct - t) * glm::length(direction) <= trimSlack))
    return false;
  hit.location = {faceIndex, cu, cv};
  hit.point = s.p;
  hit.t = ct;
  hit.residual = norm;
  hit.refined = true;
  return true;
}

}  // namespace

RayFaceHit refineRayHit(const ModelFace& face, int faceIndex, double u, double v, double t, const glm::dvec3& origin,
                        const glm::dvec3& direction, double modelSize, double trimSlack) {
  const ParamDomain& d = face.domain;
  const double tolerance = 1e-12 * modelSize;
  RayFaceHit hit;
  if (newtonRayHit(face, faceIndex, u, v, t, origin, direction, tolerance, trimSlack, hit)) return hit;
  // A seed next to the seam of a closed face (a cylinder's v = 0 and 2 pi) whose exact point lies across
  // the seam: Newton stops at the domain's end, so it starts again from the other end.
  const double cu = std::clamp(u, d.u0, d.u1), cv = std::clamp(v, d.v0, d.v1);
  const double closed = 1e-9 * modelSize;
  // Along v (inV) or u: the seed within 5% of the domain's end of a direction in which the face is closed.
  auto acrossSeam = [&](bool inV) {
    const double lo = inV ? d.v0 : d.u0, hi = inV ? d.v1 : d.u1, c = inV ? cv : cu;
    if (!(std::min(c - lo, hi - c) < 0.05 * (hi - lo))) return false;
    const glm::dvec3 a = inV ? face.surface->evaluate(cu, lo).p : face.surface->evaluate(lo, cv).p;
    const glm::dvec3 b = inV ? face.surface->evaluate(cu, hi).p : face.surface->evaluate(hi, cv).p;
    if (!(glm::length(a - b) <= closed)) return false;  // NaN: not closed
    const double other = c - lo < hi - c ? hi : lo;
    return newtonRayHit(face, faceIndex, inV ? cu : other, inV ? other : cv, t, origin, direction, tolerance, trimSlack,
                        hit);
  };
  if (acrossSeam(true) || acrossSeam(false)) return hit;
  RayFaceHit seed;
  seed.location = {faceIndex, cu, cv};
  SurfaceSample s = face.surface->evaluate(cu, cv);
  seed.point = s.p;
  seed.t = t;
  seed.residual = glm::length(s.p - (origin + t * direction));
  return seed;
}

}  // namespace ab
