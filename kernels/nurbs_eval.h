// nurbs_eval.h: exact evaluation of one face of a prepared scene from the storage buffers (FaceParams,
// knots, homogeneous control points), for the fragment stage's exact mode and the CPU renderer: the face's
// native -> NURBS parameter maps, then the one NURBS evaluator of nurbs_basis.h, then the chain rule back.
#ifndef AB_KERNELS_NURBS_EVAL_H
#define AB_KERNELS_NURBS_EVAL_H

#if defined(__cplusplus)
#include "kernels/attribute_formulas.h"
#include "kernels/gpu_layout.h"
#include "kernels/nurbs_basis.h"
#include "kernels/offset_eval.h"
#include "kernels/patch_eval.h"
#endif

AB_NAMESPACE_BEGIN

// geometry's ParamMap: native parameter t -> NURBS parameter s with ds/dt and d2s/dt2; per span [a,b] of the
// `count` breaks at abKnots[first..] s = m + (b-a) tan((t-m)/2) / (2 tan((b-a)/4)); count 0: identity. The
// tangents are single precision (GLSL has no double tan): about 1e-7 relative.
AB_FUNC double mapParameter(AB_KNOTS_PARAM int first, int count, double t, AB_OUT(double) ds, AB_OUT(double) dds) {
  ds = 1.0;
  dds = 0.0;
  if (count < 2) return t;
  int i = 1;
  while (i < count - 1 && abKnots[first + i] <= t) i += 1;
  double a = abKnots[first + i - 1], b = abKnots[first + i];
  double d = b - a, mid = 0.5 * (a + b);
  double c = double(tan(float(0.25 * d)));
  double tx = double(tan(float(0.5 * (t - mid))));
  ds = d / (4.0 * c) * (1.0 + tx * tx);
  dds = ds * tx;
  return mid + d * tx / (2.0 * c);
}

// The third derivative of mapParameter's map from its first two (tan((t-m)/2) = dds / ds), as ParamMap::at gives it;
// 0 for the identity.
AB_FUNC double mapThirdDerivative(int count, double ds, double dds) {
  if (count < 2) return 0.0;
  double tx = dds / ds;
  return dds * tx + 0.5 * ds * (1.0 + tx * tx);
}

AB_FUNC double knotAt(AB_KNOTS_PARAM int i) { return abKnots[i]; }

// P and derivatives up to order two of face `face` at native (u,v). `span`: the NURBS knot spans (u, v) to
// evaluate in, from the fragment's triangle (PreparedScene::triangleSpans, kBindingTriangleSpans; the triangle lies in
// them, so a point on a knot line gets the triangle's one-sided limit), -1: search the span at (u,v) (scenes
// whose triangles all know their spans compile without the search, AB_SCENE_SPAN_SEARCH). Returns false when
// the face is neither a NURBS (FaceParams::kind kFaceNurbs, degree 1..kMaxShaderDegree), nor the offset of one
// (kFaceOffset: its basis's order-three derivatives, then offset_eval.h), nor a patch face (patch_eval.h).
AB_FUNC bool evaluateFace(AB_CTX int face, double u, double v, ivec2 span, AB_OUT(SurfaceDerivs) s) {
  FaceParams fp = AB_FACE(face);
#if AB_SCENE_PATCH_FACES != 0
  if (fp.kind == kFacePatches) return evaluatePatchFace(AB_CTX_ARG face, u, v, s);
#endif
#if AB_SCENE_NURBS == 0
  return false;
#else
  if (fp.kind != kFaceNurbs && fp.kind != kFaceOffset) return false;
  double dsu = 1.0, ddsu = 0.0, dsv = 1.0, ddsv = 0.0;
#if AB_SCENE_PARAM_MAPS != 0
  u = mapParameter(AB_KNOTS_ARG(ctx.knots) fp.firstMapU, fp.mapCountU, u, dsu, ddsu);
  v = mapParameter(AB_KNOTS_ARG(ctx.knots) fp.firstMapV, fp.mapCountV, v, dsv, ddsv);
#endif
  int spanU = span.x, spanV = span.y;
#if AB_SCENE_SPAN_SEARCH != 0
  if (spanU < 0) spanU = findSpan(AB_KNOTS_ARG(ctx.knots) fp.firstKnotU, fp.degreeU, fp.countU - 1, u);
  if (spanV < 0) spanV = findSpan(AB_KNOTS_ARG(ctx.knots) fp.firstKnotV, fp.degreeV, fp.countV - 1, v);
#endif
#if AB_SCENE_OFFSETS != 0
  if (fp.kind == kFaceOffset) {
    dvec3 a = dvec3(dsu, ddsu, mapThirdDerivative(fp.mapCountU, dsu, ddsu));
    dvec3 b = dvec3(dsv, ddsv, mapThirdDerivative(fp.mapCountV, dsv, ddsv));
    SurfaceDerivs3 n = nurbsDerivs3InSpans(AB_KNOTS_ARG(ctx.knots) fp.firstKnotU, AB_KNOTS_ARG(ctx.knots) fp.firstKnotV,
                                           AB_CPS_ARG(ctx.controlPoints) fp.firstControlPoint, fp.degreeU, fp.degreeV,
                                           fp.countU, spanU, spanV, u, v);
    s = offsetDerivatives(chainDerivs3(n, a, b), knotAt(AB_KNOTS_ARG(ctx.knots) fp.offsetKnot));
    return true;
  }
#endif
  s = evaluateNurbsInSpans(AB_KNOTS_ARG(ctx.knots) fp.firstKnotU, AB_KNOTS_ARG(ctx.knots) fp.firstKnotV,
                           AB_CPS_ARG(ctx.controlPoints) fp.firstControlPoint, fp.degreeU, fp.degreeV, fp.countU, spanU,
                           spanV, u, v);
  // Chain rule back to the native parameters.
  s.suu = s.suu * (dsu * dsu) + s.su * ddsu;
  s.svv = s.svv * (dsv * dsv) + s.sv * ddsv;
  s.suv = s.suv * (dsu * dsv);
  s.su = s.su * dsu;
  s.sv = s.sv * dsv;
  return true;
#endif
}

// Geometric attribute `code` (attribute_codes.h) of face `face` at native (u,v); NaN where it is undefined
// (vanishing area element); `evaluated` false when the face has no exact data. The spans are searched at (u,v).
AB_FUNC double faceAttribute(AB_CTX int face, double u, double v, int code, AB_OUT(bool) evaluated) {
  SurfaceDerivs s;
  evaluated = evaluateFace(AB_CTX_ARG face, u, v, ivec2(-1), s);
  if (!evaluated) return AB_DNAN;
  return attributeValue(geometricAttributes(s), code);
}

AB_NAMESPACE_END

#endif  // AB_KERNELS_NURBS_EVAL_H
