// nurbs_eval.h: exact evaluation of a rational tensor-product NURBS face and of its geometric attributes,
// in double precision, for the fragment stage's exact mode and the CPU renderer (one source, compiled as
// GLSL and as C++). Follows Piegl & Tiller: A2.1 (knot span), A2.3 (basis function derivatives up to
// order two), A4.4 (rational surface derivatives by the quotient rule on the homogeneous surface). The
// attribute formulas are those of geometry/attributes.cpp; tests compare the two implementations.
#ifndef AB_SHADERS_NURBS_EVAL_H
#define AB_SHADERS_NURBS_EVAL_H

#if defined(__cplusplus)
#include "shaders/shared/block_types.h"
#endif

AB_NAMESPACE_BEGIN

AB_CONST int kBasisSize = kMaxShaderDegree + 1;

// P and the partial derivatives up to order two at one (u,v).
struct SurfaceDerivs {
  dvec3 p, su, sv, suu, suv, svv;
};

// A2.1: span i with knot[i] <= t < knot[i+1], clamped to the domain [knot[p], knot[n+1]] and to non-empty
// spans at both ends. Knots are AB_KNOT(first + k); n + 1 is the number of control points.
AB_FUNC int findSpan(AB_CTX int first, int p, int n, double t) {
  if (t >= AB_KNOT(first + n + 1)) {
    int i = n;
    while (i > p && !(AB_KNOT(first + i) < AB_KNOT(first + i + 1))) i -= 1;
    return i;
  }
  if (t <= AB_KNOT(first + p)) {
    int i = p;
    while (i < n && !(AB_KNOT(first + i) < AB_KNOT(first + i + 1))) i += 1;
    return i;
  }
  int low = p, high = n + 1;
  int mid = (low + high) / 2;
  while (t < AB_KNOT(first + mid) || t >= AB_KNOT(first + mid + 1)) {
    if (t < AB_KNOT(first + mid)) high = mid;
    else low = mid;
    mid = (low + high) / 2;
  }
  return mid;
}

// A2.3 with two derivatives: d0[j], d1[j], d2[j] are N_{span-p+j,p} and its first and second derivative.
AB_FUNC void basisDerivatives(AB_CTX int first, int span, int p, double t, AB_OUT_ARRAY(double, d0, kBasisSize),
                              AB_OUT_ARRAY(double, d1, kBasisSize), AB_OUT_ARRAY(double, d2, kBasisSize)) {
  double ndu[kBasisSize][kBasisSize];
  double left[kBasisSize], right[kBasisSize];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - AB_KNOT(first + span + 1 - j);
    right[j] = AB_KNOT(first + span + j) - t;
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
  }
  double a[2][kBasisSize];
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= 2 && k <= p; ++k) {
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
      if (k == 1) d1[r] = d;
      else d2[r] = d;
      int tmp = s1;
      s1 = s2;
      s2 = tmp;
    }
  }
  double f = double(p);
  for (int j = 0; j <= p; ++j) d1[j] *= f;
  f *= double(p - 1);
  for (int j = 0; j <= p; ++j) d2[j] *= f;
}

AB_FUNC dvec3 xyzOf(dvec4 c) { return dvec3(c.x, c.y, c.z); }

// geometry's ParamMap: native parameter t -> NURBS parameter s with ds/dt and d2s/dt2; per span [a,b] of the
// `count` breaks at AB_KNOT(first..) s = m + (b-a) tan((t-m)/2) / (2 tan((b-a)/4)); count 0: identity. The
// tangents are single precision (GLSL has no double tan): about 1e-7 relative.
AB_FUNC double mapParameter(AB_CTX int first, int count, double t, AB_OUT(double) ds, AB_OUT(double) dds) {
  ds = 1.0;
  dds = 0.0;
  if (count < 2) return t;
  int i = 1;
  while (i < count - 1 && AB_KNOT(first + i) <= t) i += 1;
  double a = AB_KNOT(first + i - 1), b = AB_KNOT(first + i);
  double d = b - a, mid = 0.5 * (a + b);
  double c = double(tan(float(0.25 * d)));
  double tx = double(tan(float(0.5 * (t - mid))));
  ds = d / (4.0 * c) * (1.0 + tx * tx);
  dds = ds * tx;
  return mid + d * tx / (2.0 * c);
}

// A4.4 up to order two for face f at native (u,v). Returns false when the face is not a NURBS the shader
// can evaluate (degree 0 or above kMaxShaderDegree).
AB_FUNC bool evaluateFace(AB_CTX int face, double u, double v, AB_OUT(SurfaceDerivs) s) {
  ivec4 shape = AB_FACE(face).shape;
  ivec4 offs = AB_FACE(face).offsets;
  int p = shape.x, q = shape.y, nu = shape.z;
  if (p < 1 || q < 1 || p > kMaxShaderDegree || q > kMaxShaderDegree) return false;
  ivec4 maps = AB_FACE(face).maps;
  double dsu, ddsu, dsv, ddsv;
  u = mapParameter(AB_CTX_ARG maps.x, maps.y, u, dsu, ddsu);
  v = mapParameter(AB_CTX_ARG maps.z, maps.w, v, dsv, ddsv);
  int spanU = findSpan(AB_CTX_ARG offs.x, p, shape.z - 1, u);
  int spanV = findSpan(AB_CTX_ARG offs.y, q, shape.w - 1, v);
  double nu0[kBasisSize], nu1[kBasisSize], nu2[kBasisSize];
  double nv0[kBasisSize], nv1[kBasisSize], nv2[kBasisSize];
  basisDerivatives(AB_CTX_ARG offs.x, spanU, p, u, nu0, nu1, nu2);
  basisDerivatives(AB_CTX_ARG offs.y, spanV, q, v, nv0, nv1, nv2);
  dvec4 a00 = dvec4(0.0), a10 = dvec4(0.0), a01 = dvec4(0.0), a20 = dvec4(0.0), a11 = dvec4(0.0),
        a02 = dvec4(0.0);
  for (int l = 0; l <= q; ++l) {
    dvec4 r0 = dvec4(0.0), r1 = dvec4(0.0), r2 = dvec4(0.0);
    int row = offs.z + (spanV - q + l) * nu + spanU - p;
    for (int k = 0; k <= p; ++k) {
      dvec4 cw = AB_CP(row + k);
      r0 += nu0[k] * cw;
      r1 += nu1[k] * cw;
      r2 += nu2[k] * cw;
    }
    a00 += nv0[l] * r0;
    a10 += nv0[l] * r1;
    a20 += nv0[l] * r2;
    a01 += nv1[l] * r0;
    a11 += nv1[l] * r1;
    a02 += nv2[l] * r0;
  }
  double w = a00.w;
  s.p = xyzOf(a00) / w;
  s.su = (xyzOf(a10) - a10.w * s.p) / w;
  s.sv = (xyzOf(a01) - a01.w * s.p) / w;
  s.suu = (xyzOf(a20) - 2.0 * a10.w * s.su - a20.w * s.p) / w;
  s.suv = (xyzOf(a11) - a10.w * s.sv - a01.w * s.su - a11.w * s.p) / w;
  s.svv = (xyzOf(a02) - 2.0 * a01.w * s.sv - a02.w * s.p) / w;
  // Chain rule back to the native parameters.
  s.suu = s.suu * (dsu * dsu) + s.su * ddsu;
  s.svv = s.svv * (dsv * dsv) + s.sv * ddsv;
  s.suv = s.suv * (dsu * dsv);
  s.su = s.su * dsu;
  s.sv = s.sv * dsv;
  return true;
}

// Geometric attribute `code` (geometry's Attribute order: su sv suv suu svv n K H k1 k2) of a sample.
// Curvatures where the area element vanishes are reported through `defined` = false.
AB_FUNC double geometricAttribute(AB_IN(SurfaceDerivs) s, int code, AB_OUT(bool) defined) {
  defined = true;
  if (code == 0) return length(s.su);
  if (code == 1) return length(s.sv);
  if (code == 2) return length(s.suv);
  if (code == 3) return length(s.suu);
  if (code == 4) return length(s.svv);
  dvec3 c = cross(s.su, s.sv);
  double n = length(c);
  if (code == 5) return n;
  double e = dot(s.su, s.su), f = dot(s.su, s.sv), g = dot(s.sv, s.sv);
  if (!(n > 1e-14 * (e + g))) {
    defined = false;
    return 0.0;
  }
  dvec3 nrm = c / n;
  double l = dot(s.suu, nrm), m = dot(s.suv, nrm), nn = dot(s.svv, nrm);
  double det = n * n;
  double K = (l * nn - m * m) / det;
  double H = (e * nn - 2.0 * f * m + g * l) / (2.0 * det);
  if (code == 6) return K;
  if (code == 7) return H;
  double disc = sqrt(max(H * H - K, 0.0));
  if (code == 8) return H + disc;
  if (code == 9) return H - disc;
  defined = false;
  return 0.0;
}

AB_NAMESPACE_END

#endif  // AB_SHADERS_NURBS_EVAL_H
