// attribute_formulas.h: the one set of geometric attribute formulas, compiled as C++ (geometry's
// computeAttributes, hence probe, tessellation, exports, picking) and as GLSL (exact mode): derivative
// magnitudes, the unit normal along Su x Sv (OpenCASCADE's convention) and the curvatures from the first and
// second fundamental forms. Where |Su x Sv| <= 1e-14 (E + G) (poles, collapsed edges) the normal and the
// curvatures are NaN and `defined` is false.
#ifndef AB_KERNELS_ATTRIBUTE_FORMULAS_H
#define AB_KERNELS_ATTRIBUTE_FORMULAS_H

#if defined(__cplusplus)
#include "kernels/attribute_codes.h"
#include "kernels/nurbs_basis.h"
#endif

AB_NAMESPACE_BEGIN

struct AttributeValues {
  dvec3 normal;
  double su, sv, suv, suu, svv, n;
  double K, H, k1, k2;
  bool defined;  // false: normal and curvatures are NaN
};

AB_FUNC AttributeValues geometricAttributes(AB_IN(SurfaceDerivs) s) {
  AttributeValues a;
  a.su = length(s.su);
  a.sv = length(s.sv);
  a.suv = length(s.suv);
  a.suu = length(s.suu);
  a.svv = length(s.svv);
  dvec3 c = cross(s.su, s.sv);
  a.n = length(c);
  double e = dot(s.su, s.su), f = dot(s.su, s.sv), g = dot(s.sv, s.sv);
  // A vanishing area element relative to the derivative lengths means the normal is undefined here
  // (pole, collapsed edge, or a singular parameterization): curvatures are NaN, not infinities.
  a.defined = a.n > 1e-14 * (e + g) && !isinf(a.n);
  if (!a.defined) {
    double nan = AB_DNAN;
    a.normal = dvec3(nan);
    a.K = nan;
    a.H = nan;
    a.k1 = nan;
    a.k2 = nan;
    return a;
  }
  a.normal = c / a.n;
  double l = dot(s.suu, a.normal), m = dot(s.suv, a.normal), nn = dot(s.svv, a.normal);
  // EG - F^2 == |Su x Sv|^2 in exact arithmetic; the cross product form loses less precision.
  double det = a.n * a.n;
  a.K = (l * nn - m * m) / det;
  a.H = (e * nn - 2.0 * f * m + g * l) / (2.0 * det);
  // H +- sqrt(H^2 - K) loses half the digits near umbilics (1e-8 on a sphere), so take the half-difference
  // of the principal curvatures from the second fundamental form in the orthonormal tangent frame
  // t1 = Su/|Su|, t2 = N x t1, where it has no cancellation: h11 = L/E, h12 = (M - F h11)/n,
  // h22 = (E N - F (2M - F h11))/n^2. (sqrt rather than hypot keeps batch evaluators vectorisable.)
  double h11 = l / e, h12 = (m - f * h11) / a.n, h22 = (e * nn - f * (2.0 * m - f * h11)) / det;
  double halfDiff = 0.5 * (h11 - h22), disc = sqrt(halfDiff * halfDiff + h12 * h12);
  a.k1 = a.H + disc;
  a.k2 = a.H - disc;
  return a;
}

// The attribute of code `code` (attribute_codes.h); NaN for an unknown code.
AB_FUNC double attributeValue(AB_IN(AttributeValues) a, int code) {
  if (code == kAttrSu) return a.su;
  if (code == kAttrSv) return a.sv;
  if (code == kAttrSuv) return a.suv;
  if (code == kAttrSuu) return a.suu;
  if (code == kAttrSvv) return a.svv;
  if (code == kAttrN) return a.n;
  if (code == kAttrK) return a.K;
  if (code == kAttrH) return a.H;
  if (code == kAttrK1) return a.k1;
  if (code == kAttrK2) return a.k2;
  return AB_DNAN;
}

// asin in double for both languages (GLSL has no double trigonometry): the Maclaurin series, whose terms
// fall by at least 4 per step for |y| <= 1/2, and asin x = pi/2 - 2 asin sqrt((1 - x) / 2) above; to about
// 4 ulp. NaN outside [-1, 1].
AB_FUNC double seriesAsin(double y) {
  double y2 = y * y, term = y, sum = y;
  for (int n = 1; n < 28; ++n) {
    term *= y2 * double(2 * n - 1) * double(2 * n - 1) / (double(2 * n) * double(2 * n + 1));
    sum += term;
  }
  return sum;
}
AB_FUNC double asinDouble(double x) {
  double ax = abs(x);
  if (!(ax <= 1.0)) return AB_DNAN;
  if (ax <= 0.5) return seriesAsin(x);
  double r = AB_DOUBLE(1.5707963267948966) - 2.0 * seriesAsin(sqrt(0.5 * (1.0 - ax)));
  return x < 0.0 ? -r : r;
}

// Radius of curvature from the principal curvatures: the smallest 1 / max(|k1|, |k2|) or the largest
// 1 / min(|k1|, |k2|); inf along a flat direction, NaN where the curvatures are.
AB_FUNC double radiusOfCurvature(double k1, double k2, bool largest) {
  if (isnan(k1) || isnan(k2)) return AB_DNAN;
  double a = abs(k1), b = abs(k2);
  return 1.0 / (largest ? min(a, b) : max(a, b));
}

// Angle in degrees, in [-90, 90], between the tangent plane and the direction `d` (any nonzero length):
// asin(N.d / |d|) with N along Su x Sv, the angle a mould's pull direction makes with the face.
AB_FUNC double draftAngle(dvec3 normal, dvec3 d) {
  double s = dot(normal, d) / length(d);
  return AB_DOUBLE(57.29577951308232) * asinDouble(clamp(s, -1.0, 1.0));
}

// The surface attribute of code `code` with its slot's parameters (RampParams::attributeParams): the
// derivatives' attributes, the radii and the angle to a direction; NaN for an unknown code.
AB_FUNC double surfaceAttributeValue(AB_IN(AttributeValues) a, int code, dvec4 params) {
  if (code == kAttrRmin) return radiusOfCurvature(a.k1, a.k2, false);
  if (code == kAttrRmax) return radiusOfCurvature(a.k1, a.k2, true);
  if (code == kAttrDraft) {
    if (isnan(a.normal.x)) return AB_DNAN;
    return draftAngle(a.normal, dvec3(params.x, params.y, params.z));
  }
  return attributeValue(a, code);
}

AB_NAMESPACE_END

#endif  // AB_KERNELS_ATTRIBUTE_FORMULAS_H
