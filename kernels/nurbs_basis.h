// nurbs_basis.h: the one NURBS evaluator, compiled as C++ (geometry's NurbsSurface) and as GLSL (the
// fragment stage's exact mode). Piegl & Tiller, The NURBS Book: A2.1 (knot span), A2.3 (basis function
// derivatives up to order two), and A4.4 (derivatives of the rational surface by the quotient rule on the
// homogeneous surface) unrolled for order <= 2. Knots and homogeneous control points (w*x, w*y, w*z, w),
// u index fastest, are read as abKnots[first + i] and abControlPoints[first + i]: in GLSL those are the
// storage buffers of shaders/buffers.glsl, in C++ pointer parameters (AB_KNOTS_PARAM / AB_CPS_PARAM).
#ifndef AB_KERNELS_NURBS_BASIS_H
#define AB_KERNELS_NURBS_BASIS_H

#if defined(__cplusplus)
#include "kernels/glsl_compat.h"
#endif

AB_NAMESPACE_BEGIN

// Degrees 1..25 everywhere, OpenCASCADE's Geom_BSplineSurface::MaxDegree(). The C++ arrays are sized for
// the largest; the GLSL ones for the scene's largest degree (AB_MAX_DEGREE, GlRenderer's sceneDefines), so a
// scene of low degrees pays nothing for the high ones.
AB_CONST int kMaxShaderDegree = 25;  // exact per-pixel NURBS evaluation up to this degree
#if defined(__cplusplus)
AB_CONST int kMaxNurbsDegree = 25;  // what NurbsSurface accepts
#else
AB_CONST int kMaxNurbsDegree = AB_MAX_DEGREE;  // GLSL arrays are sized by the scene's largest degree
#endif
AB_CONST int kBasisSize = kMaxNurbsDegree + 1;

// P and the partial derivatives up to order two at one (u,v) (geometry calls it SurfaceSample).
struct SurfaceDerivs {
  dvec3 p AB_ZERO_INIT, su AB_ZERO_INIT, sv AB_ZERO_INIT, suu AB_ZERO_INIT, suv AB_ZERO_INIT, svv AB_ZERO_INIT;
};

// The homogeneous derivatives A^(k,l), k + l <= 2, of sum N_i(u) N_j(v) Pw_ij at one (u,v), the control points
// taken relative to `origin` (Pw_ij = (w (P - origin), w), relativeTo): a point of the span block, so that the
// sums cancel only what the block spans, not its distance from the model's origin (derivatives are the same
// either way; the position gets the origin back in rationalDerivatives). Without it |Su| of 0.002 next to
// control points 60 from the origin lost 3e-11 of the normal and 3e-7 of k2 (surf114.igs's apple).
struct HomogeneousDerivs {
  dvec4 a00, a10, a01, a20, a11, a02;
  dvec3 origin;
};

AB_FUNC dvec3 xyzOf(dvec4 c) { return dvec3(c.x, c.y, c.z); }

// The Cartesian point of a homogeneous control point, the origin of its span block.
AB_FUNC dvec3 blockOrigin(dvec4 cw) { return xyzOf(cw) / cw.w; }

// (w (P - o), w) of a homogeneous control point (w P, w): exact for weight 1 wherever P is within a factor of
// two of o (Sterbenz).
AB_FUNC dvec4 relativeTo(dvec4 cw, dvec3 o) { return dvec4(xyzOf(cw) - cw.w * o, cw.w); }

// A2.1: span i with knot[i] <= t < knot[i+1], clamped to the domain [knot[p], knot[n+1]] and to non-empty
// spans at both ends (t at the upper end maps to the last non-empty span). n + 1 control points.
AB_FUNC int findSpan(AB_KNOTS_PARAM int first, int p, int n, double t) {
  if (t >= abKnots[first + n + 1]) {
    int i = n;
    while (i > p && !(abKnots[first + i] < abKnots[first + i + 1])) i -= 1;
    return i;
  }
  if (t <= abKnots[first + p]) {
    int i = p;
    while (i < n && !(abKnots[first + i] < abKnots[first + i + 1])) i += 1;
    return i;
  }
  // Bisection for the largest i in [p, n] with knot[i] <= t.
  int low = p, high = n + 1;
  while (high - low > 1) {
    int mid = (low + high) / 2;
    if (t < abKnots[first + mid])
      high = mid;
    else
      low = mid;
  }
  return low;
}

// A2.3 up to order nd <= 3, in both languages: d0..d3[j] are N_{span-p+j,p} and its first three derivatives (zero
// above nd and above p). C++'s basisDerivatives is its order-two case; the GLSL offset kernel (offset_eval.h) takes
// order three from it (its loops index arrays by the degree, so the fast order-two GLSL path below stays apart).
AB_FUNC void basisDerivativesToOrder(AB_KNOTS_PARAM int first, int span, int p, double t, int nd,
                                     AB_OUT_ARRAY(double, d0, kBasisSize), AB_OUT_ARRAY(double, d1, kBasisSize),
                                     AB_OUT_ARRAY(double, d2, kBasisSize), AB_OUT_ARRAY(double, d3, kBasisSize)) {
  double ndu[kBasisSize][kBasisSize];
  double left[kBasisSize], right[kBasisSize];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - abKnots[first + span + 1 - j];
    right[j] = abKnots[first + span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
      double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j) {
    d0[j] = ndu[j][p];
    d1[j] = 0.0;
    d2[j] = 0.0;
    d3[j] = 0.0;
  }
  double a[2][kBasisSize];
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= nd && k <= p; ++k) {
      double d = 0.0;
      int rk = r - k, pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      int j1 = rk >= -1 ? 1 : -rk;
      int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      if (k == 1)
        d1[r] = d;
      else if (k == 2)
        d2[r] = d;
      else
        d3[r] = d;
      int tmp = s1;
      s1 = s2;
      s2 = tmp;
    }
  }
  double f = double(p);
  for (int j = 0; j <= p; ++j) d1[j] *= f;
  f *= double(p - 1);
  for (int j = 0; j <= p; ++j) d2[j] *= f;
  f *= double(p - 2);
  for (int j = 0; j <= p; ++j) d3[j] *= f;
}

#if defined(__cplusplus)
// A2.2: the basis values alone, b[j] = N_{span-p+j,p}(t), with the same operations in the same order as
// basisDerivatives' value column (so NurbsSurface::position is bit for bit evaluate().p).
AB_FUNC void basisValues(AB_KNOTS_PARAM int first, int span, int p, double t, AB_OUT_ARRAY(double, b, kBasisSize)) {
  double left[kBasisSize], right[kBasisSize];
  b[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - abKnots[first + span + 1 - j];
    right[j] = abKnots[first + span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      double temp = b[r] / (right[r + 1] + left[j - r]);
      b[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    b[j] = saved;
  }
}

// A2.3 with two derivatives: d0[j], d1[j], d2[j] are N_{span-p+j,p} and its first and second derivative
// (zero where p < 2).
AB_FUNC void basisDerivatives(AB_KNOTS_PARAM int first, int span, int p, double t, AB_OUT_ARRAY(double, d0, kBasisSize),
                              AB_OUT_ARRAY(double, d1, kBasisSize), AB_OUT_ARRAY(double, d2, kBasisSize)) {
  double unused[kBasisSize];
  basisDerivativesToOrder(AB_KNOTS_ARG(abKnots) first, span, p, t, 2, d0, d1, d2, unused);
}
#else
// GLSL: the same basis and derivatives through the Cox-de Boor triangle (A2.2) that keeps the basis of
// degree p-1 and p-2 and the knot differences of their levels; the derivatives follow from
// N'_{i,p} = p (N_{i,p-1} / (U_{i+p} - U_i) - N_{i+1,p-1} / (U_{i+p+1} - U_{i+1})), applied twice for the
// second (P&T eq. 2.7, 0/0 = 0). Every loop runs to AB_MAX_DEGREE (the GL renderer defines it as the scene's
// largest degree) with the degree as a guard, so the compiler unrolls them and every local array index is
// a constant: A2.3's indices depend on p, which puts its arrays in per-pixel scratch memory (2.7x slower on
// llvmpipe, BENCHMARKS.md). Equal to A2.3 up to rounding (tests/render/kernels_property_test.cpp).
double safeRatio(double a, double b) { return b != 0.0 ? a / b : 0.0; }

void basisDerivatives(int first, int span, int p, double t, out double d0[kBasisSize], out double d1[kBasisSize],
                      out double d2[kBasisSize]) {
  // kn[m] = U[span - AB_MAX_DEGREE + 1 + m]; reads outside the buffer are clamped (those knots are unused).
  double kn[2 * kBasisSize];
  int last = abKnots.length() - 1;
  for (int m = 0; m < 2 * AB_MAX_DEGREE; ++m) kn[m] = abKnots[clamp(first + span - AB_MAX_DEGREE + 1 + m, 0, last)];
  double nb[kBasisSize], n1[kBasisSize], n2[kBasisSize], k1[kBasisSize], k2[kBasisSize], dn1[kBasisSize];
  for (int j = 0; j <= AB_MAX_DEGREE; ++j) {
    nb[j] = 0.0;
    n1[j] = 0.0;
    n2[j] = 0.0;
    k1[j] = 0.0;
    k2[j] = 0.0;
    dn1[j] = 0.0;
  }
  nb[0] = 1.0;
  if (p == 1) n1[0] = 1.0;
  if (p == 2) n2[0] = 1.0;
  for (int d = 1; d <= AB_MAX_DEGREE; ++d) {
    if (d <= p) {
      double saved = 0.0;
      for (int r = 0; r < d; ++r) {
        // right[r+1] = U[span+r+1] - t, left[d-r] = t - U[span+1-d+r]
        double right = kn[AB_MAX_DEGREE + r] - t, left = t - kn[AB_MAX_DEGREE - d + r];
        double den = right + left;
        double temp = safeRatio(nb[r], den);
        nb[r] = saved + right * temp;
        saved = left * temp;
        if (d == p) k1[r] = den;
        if (d == p - 1) k2[r] = den;
      }
      nb[d] = saved;
      if (d == p - 1)
        for (int j = 0; j <= AB_MAX_DEGREE; ++j) n1[j] = nb[j];
      if (d == p - 2)
        for (int j = 0; j <= AB_MAX_DEGREE; ++j) n2[j] = nb[j];
    }
  }
  // n1[k] = N_{span-p+1+k,p-1} over k1[k] = U_{span+1+k} - U_{span-p+1+k}; n2, k2 likewise one level down.
  double fp = double(p), fq = double(p - 1);
  for (int k = 0; k < AB_MAX_DEGREE; ++k) {
    double a = k >= 1 ? safeRatio(n2[k - 1], k2[k - 1]) : 0.0;
    double b = k <= p - 2 ? safeRatio(n2[k], k2[k]) : 0.0;
    dn1[k] = fq * (a - b);  // derivative of N_{span-p+1+k,p-1}
  }
  for (int j = 0; j <= AB_MAX_DEGREE; ++j) {
    double a = j >= 1 ? safeRatio(n1[j - 1], k1[j - 1]) : 0.0;
    double b = j <= p - 1 ? safeRatio(n1[j], k1[j]) : 0.0;
    double da = j >= 1 ? safeRatio(dn1[j - 1], k1[j - 1]) : 0.0;
    double db = j <= p - 1 ? safeRatio(dn1[j], k1[j]) : 0.0;
    d0[j] = j <= p ? nb[j] : 0.0;
    d1[j] = j <= p ? fp * (a - b) : 0.0;
    d2[j] = j <= p ? fp * (da - db) : 0.0;
  }
}
#endif

#if !defined(__cplusplus) && defined(AB_FLAT_SPAN) && AB_FLAT_SPAN != 0
// blocks.frag: control point (k, l) of the fragment's span block at index l (AB_MAX_DEGREE + 1) + k.
dvec4 spanControlPoint(int i);
#endif

// Contracts the (p+1) x (q+1) control points of the spans (spanU, spanV) with the basis values: first
// along u for each control row, then along v. `first` is the index of control point (0,0), nu the row length.
AB_FUNC HomogeneousDerivs homogeneousDerivatives(
    AB_CPS_PARAM int first, int nu, int spanU, int p, int spanV, int q, AB_IN_ARRAY(double, nu0, kBasisSize),
    AB_IN_ARRAY(double, nu1, kBasisSize), AB_IN_ARRAY(double, nu2, kBasisSize), AB_IN_ARRAY(double, nv0, kBasisSize),
    AB_IN_ARRAY(double, nv1, kBasisSize), AB_IN_ARRAY(double, nv2, kBasisSize)) {
  HomogeneousDerivs h;
  h.origin = dvec3(0.0);  // the block's first point, read by the first iteration below
  h.a00 = dvec4(0.0);
  h.a10 = dvec4(0.0);
  h.a01 = dvec4(0.0);
  h.a20 = dvec4(0.0);
  h.a11 = dvec4(0.0);
  h.a02 = dvec4(0.0);
  // Bounded by AB_DEGREE_BOUND (glsl_compat.h): the degree itself in C++, a constant in GLSL so that the
  // loops unroll and the basis arrays are indexed by constants; the guards keep the arithmetic the same.
  for (int l = 0; l <= AB_DEGREE_BOUND(q); ++l) {
    if (l > q) continue;
    int row = first + (spanV - q + l) * nu + spanU - p;
    dvec4 t0 = dvec4(0.0), t1 = dvec4(0.0), t2 = dvec4(0.0);
    for (int k = 0; k <= AB_DEGREE_BOUND(p); ++k) {
      if (k > p) continue;
#if !defined(__cplusplus) && defined(AB_FLAT_SPAN) && AB_FLAT_SPAN != 0
      // The triangle's (p+1) x (q+1) control block as flat inputs from the vertex stage (blocks.frag): an
      // input at a constant index instead of a per-lane gather (GlRenderer defines it where it fits).
      dvec4 point = spanControlPoint(l * (AB_MAX_DEGREE + 1) + k);
#else
      dvec4 point = abControlPoints[row + k];
#endif
      if (l == 0 && k == 0) h.origin = blockOrigin(point);
      dvec4 cw = relativeTo(point, h.origin);
      t0 += nu0[k] * cw;
      t1 += nu1[k] * cw;
      t2 += nu2[k] * cw;
    }
    h.a00 += nv0[l] * t0;
    h.a01 += nv1[l] * t0;
    h.a02 += nv2[l] * t0;
    h.a10 += nv0[l] * t1;
    h.a11 += nv1[l] * t1;
    h.a20 += nv0[l] * t2;
  }
  return h;
}

// A4.4 for k + l <= 2, unrolled: the rational surface's derivatives from the homogeneous ones (all relative to
// h.origin, which the position gets back last).
AB_FUNC SurfaceDerivs rationalDerivatives(AB_IN(HomogeneousDerivs) h) {
  SurfaceDerivs s;
  double inv = 1.0 / h.a00.w;
  dvec3 p = xyzOf(h.a00) * inv;
  s.su = (xyzOf(h.a10) - h.a10.w * p) * inv;
  s.sv = (xyzOf(h.a01) - h.a01.w * p) * inv;
  s.suu = (xyzOf(h.a20) - 2.0 * h.a10.w * s.su - h.a20.w * p) * inv;
  s.suv = (xyzOf(h.a11) - h.a10.w * s.sv - h.a01.w * s.su - h.a11.w * p) * inv;
  s.svv = (xyzOf(h.a02) - 2.0 * h.a01.w * s.sv - h.a02.w * p) * inv;
  s.p = p + h.origin;
  return s;
}

// The evaluation of a NURBS patch at (u,v) in the given knot spans (spanU, spanV) (findSpan's indices; a
// point outside its span gets the span's polynomial, the one-sided limit of the span's side): degrees p, q;
// countU, countV control points; the u knots at abKnots[knotsU..], the v knots at abKnots[knotsV..] (separate
// C++ pointers), control points from abControlPoints[first..]. The fragment stage takes the spans from its
// triangle (PreparedScene::triangleSpans, kBindingTriangleSpans) instead of searching per pixel.
AB_FUNC SurfaceDerivs evaluateNurbsInSpans(AB_KNOTS_PARAM_NAMED(knotsU) int firstU,
                                           AB_KNOTS_PARAM_NAMED(knotsV) int firstV, AB_CPS_PARAM int first, int p,
                                           int q, int countU, int spanU, int spanV, double u, double v) {
  double nu0[kBasisSize], nu1[kBasisSize], nu2[kBasisSize];
  double nv0[kBasisSize], nv1[kBasisSize], nv2[kBasisSize];
  basisDerivatives(AB_KNOTS_ARG(knotsU) firstU, spanU, p, u, nu0, nu1, nu2);
  basisDerivatives(AB_KNOTS_ARG(knotsV) firstV, spanV, q, v, nv0, nv1, nv2);
  return rationalDerivatives(homogeneousDerivatives(AB_CPS_ARG(abControlPoints) first, countU, spanU, p, spanV, q, nu0,
                                                    nu1, nu2, nv0, nv1, nv2));
}

// The whole evaluation at (u,v): the spans by findSpan, then evaluateNurbsInSpans.
AB_FUNC SurfaceDerivs evaluateNurbs(AB_KNOTS_PARAM_NAMED(knotsU) int firstU, AB_KNOTS_PARAM_NAMED(knotsV) int firstV,
                                    AB_CPS_PARAM int first, int p, int q, int countU, int countV, double u, double v) {
  int spanU = findSpan(AB_KNOTS_ARG(knotsU) firstU, p, countU - 1, u);
  int spanV = findSpan(AB_KNOTS_ARG(knotsV) firstV, q, countV - 1, v);
  return evaluateNurbsInSpans(AB_KNOTS_ARG(knotsU) firstU, AB_KNOTS_ARG(knotsV) firstV,
                              AB_CPS_ARG(abControlPoints) first, p, q, countU, spanU, spanV, u, v);
}

AB_NAMESPACE_END

#endif  // AB_KERNELS_NURBS_BASIS_H
