// offset_eval.h: the offset surface S_o = S + d N of a NURBS basis S, N = Su x Sv / |Su x Sv|, exactly: its
// position and partials up to order two in closed form from the basis's partials up to order three
// (N_u, N_v from S's second derivatives, N_uu, N_uv, N_vv from its third). Compiled as C++ (geometry's
// OffsetSurface takes offsetDerivatives on the basis's own order-three derivatives) and as GLSL (the fragment
// stage's kFaceOffset faces, through nurbsDerivs3InSpans and the half-angle maps' chain rule to order three).
// Where N is undefined (Su x Sv = 0: poles, degenerate edges) everything is NaN.
#ifndef AB_KERNELS_OFFSET_EVAL_H
#define AB_KERNELS_OFFSET_EVAL_H

#if defined(__cplusplus)
#include "kernels/glsl_compat.h"
#include "kernels/nurbs_basis.h"
#endif

AB_NAMESPACE_BEGIN

// P and every partial up to order three at one (u,v): d30 = S_uuu, d21 = S_uuv, d12 = S_uvv, d03 = S_vvv.
struct SurfaceDerivs3 {
  dvec3 p AB_ZERO_INIT, su AB_ZERO_INIT, sv AB_ZERO_INIT, suu AB_ZERO_INIT, suv AB_ZERO_INIT, svv AB_ZERO_INIT;
  dvec3 d30 AB_ZERO_INIT, d21 AB_ZERO_INIT, d12 AB_ZERO_INIT, d03 AB_ZERO_INIT;
};

// S + d N and its partials up to order two from S's up to order three. With n = Su x Sv and r = 1 / |n|,
// N = r n, so N_a = r n_a + r_a n and N_ab = r n_ab + r_a n_b + r_b n_a + r_ab n, where r_a = -(n.n_a) r^3
// and r_ab = -(n_a.n_b + n.n_ab) r^3 + 3 (n.n_a)(n.n_b) r^5.
AB_FUNC SurfaceDerivs offsetDerivatives(AB_IN(SurfaceDerivs3) s, double d) {
  dvec3 n = cross(s.su, s.sv);
  dvec3 nu = cross(s.suu, s.sv) + cross(s.su, s.suv);
  dvec3 nv = cross(s.suv, s.sv) + cross(s.su, s.svv);
  dvec3 nuu = cross(s.d30, s.sv) + 2.0 * cross(s.suu, s.suv) + cross(s.su, s.d21);
  dvec3 nuv = cross(s.d21, s.sv) + cross(s.suu, s.svv) + cross(s.su, s.d12);
  dvec3 nvv = cross(s.d12, s.sv) + 2.0 * cross(s.suv, s.svv) + cross(s.su, s.d03);
  double nn = dot(n, n);
  SurfaceDerivs o;
  if (!(nn > 0.0)) {
    double nan = AB_DNAN;
    o.p = dvec3(nan);
    o.su = o.p;
    o.sv = o.p;
    o.suu = o.p;
    o.suv = o.p;
    o.svv = o.p;
    return o;
  }
  double r = 1.0 / sqrt(nn), r3 = r * r * r;
  double a = dot(n, nu), b = dot(n, nv);
  double ru = -a * r3, rv = -b * r3;
  double r5 = 3.0 * r3 * r * r;
  double ruu = -(dot(nu, nu) + dot(n, nuu)) * r3 + a * a * r5;
  double ruv = -(dot(nu, nv) + dot(n, nuv)) * r3 + a * b * r5;
  double rvv = -(dot(nv, nv) + dot(n, nvv)) * r3 + b * b * r5;
  o.p = s.p + d * (r * n);
  o.su = s.su + d * (r * nu + ru * n);
  o.sv = s.sv + d * (r * nv + rv * n);
  o.suu = s.suu + d * (r * nuu + 2.0 * ru * nu + ruu * n);
  o.suv = s.suv + d * (r * nuv + ru * nv + rv * nu + ruv * n);
  o.svv = s.svv + d * (r * nvv + 2.0 * rv * nv + rvv * n);
  return o;
}

// A NURBS patch's partials up to order three at (u,v) in the spans (spanU, spanV), as evaluateNurbsInSpans to
// order two: A2.3 to order three, the homogeneous contraction, then A4.4's quotient rule unrolled for k + l = 3.
AB_FUNC SurfaceDerivs3 nurbsDerivs3InSpans(AB_KNOTS_PARAM_NAMED(knotsU) int firstU,
                                           AB_KNOTS_PARAM_NAMED(knotsV) int firstV, AB_CPS_PARAM int first, int p,
                                           int q, int countU, int spanU, int spanV, double u, double v) {
  double u0[kBasisSize], u1[kBasisSize], u2[kBasisSize], u3[kBasisSize];
  double v0[kBasisSize], v1[kBasisSize], v2[kBasisSize], v3[kBasisSize];
  basisDerivativesToOrder(AB_KNOTS_ARG(knotsU) firstU, spanU, p, u, 3, u0, u1, u2, u3);
  basisDerivativesToOrder(AB_KNOTS_ARG(knotsV) firstV, spanV, q, v, 3, v0, v1, v2, v3);
  // hkl = d^(k+l) / du^k dv^l of sum N_i(u) N_j(v) Pw_ij, k + l <= 3 (named, not an array of arrays: GLSL).
  // Relative to the span block's first point, read by the first iteration, as homogeneousDerivatives
  // (kernels/nurbs_basis.h).
  dvec3 origin = dvec3(0.0);
  dvec4 h00 = dvec4(0.0), h10 = h00, h01 = h00, h20 = h00, h11 = h00, h02 = h00, h30 = h00, h21 = h00, h12 = h00,
        h03 = h00;
  for (int l = 0; l <= q; ++l) {
    int row = first + (spanV - q + l) * countU + spanU - p;
    dvec4 t0 = dvec4(0.0), t1 = t0, t2 = t0, t3 = t0;
    for (int i = 0; i <= p; ++i) {
      dvec4 point = abControlPoints[row + i];
      if (l == 0 && i == 0) origin = blockOrigin(point);
      dvec4 cw = relativeTo(point, origin);
      t0 += u0[i] * cw;
      t1 += u1[i] * cw;
      t2 += u2[i] * cw;
      t3 += u3[i] * cw;
    }
    h00 += v0[l] * t0;
    h01 += v1[l] * t0;
    h02 += v2[l] * t0;
    h03 += v3[l] * t0;
    h10 += v0[l] * t1;
    h11 += v1[l] * t1;
    h12 += v2[l] * t1;
    h20 += v0[l] * t2;
    h21 += v1[l] * t2;
    h30 += v0[l] * t3;
  }
  double inv = 1.0 / h00.w;
  SurfaceDerivs3 s;
  s.p = xyzOf(h00) * inv;
  s.su = (xyzOf(h10) - h10.w * s.p) * inv;
  s.sv = (xyzOf(h01) - h01.w * s.p) * inv;
  s.suu = (xyzOf(h20) - 2.0 * h10.w * s.su - h20.w * s.p) * inv;
  s.suv = (xyzOf(h11) - h10.w * s.sv - h01.w * s.su - h11.w * s.p) * inv;
  s.svv = (xyzOf(h02) - 2.0 * h01.w * s.sv - h02.w * s.p) * inv;
  s.d30 = (xyzOf(h30) - 3.0 * h10.w * s.suu - 3.0 * h20.w * s.su - h30.w * s.p) * inv;
  s.d03 = (xyzOf(h03) - 3.0 * h01.w * s.svv - 3.0 * h02.w * s.sv - h03.w * s.p) * inv;
  s.d21 = (xyzOf(h21) - 2.0 * h10.w * s.suv - h01.w * s.suu - 2.0 * h11.w * s.su - h20.w * s.sv - h21.w * s.p) * inv;
  s.d12 = (xyzOf(h12) - 2.0 * h01.w * s.suv - h10.w * s.svv - 2.0 * h11.w * s.sv - h02.w * s.su - h12.w * s.p) * inv;
  s.p += origin;
  return s;
}

// The chain rule to order three for separable maps u = a(t), v = b(s) with derivatives (a1, a2, a3), (b1, b2,
// b3): the derivatives in the maps' parameters from those in the NURBS's.
AB_FUNC SurfaceDerivs3 chainDerivs3(AB_IN(SurfaceDerivs3) n, dvec3 a, dvec3 b) {
  SurfaceDerivs3 s;
  s.p = n.p;
  s.su = n.su * a.x;
  s.sv = n.sv * b.x;
  s.suu = n.suu * (a.x * a.x) + n.su * a.y;
  s.suv = n.suv * (a.x * b.x);
  s.svv = n.svv * (b.x * b.x) + n.sv * b.y;
  s.d30 = n.d30 * (a.x * a.x * a.x) + n.suu * (3.0 * a.x * a.y) + n.su * a.z;
  s.d03 = n.d03 * (b.x * b.x * b.x) + n.svv * (3.0 * b.x * b.y) + n.sv * b.z;
  s.d21 = (n.d21 * (a.x * a.x) + n.suv * a.y) * b.x;
  s.d12 = (n.d12 * (b.x * b.x) + n.suv * b.y) * a.x;
  return s;
}

AB_NAMESPACE_END

#endif  // AB_KERNELS_OFFSET_EVAL_H
