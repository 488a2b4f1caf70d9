// patch_eval.h: exact evaluation of the subdivision faces that are not one polynomial patch (faces next to
// extraordinary vertices or sharp features, n-gon sub-faces, Loop triangles) from OpenSubdiv's adaptive
// Far::PatchTable (PatchFace, SubPatch, control points of kernels/gpu_layout.h). In GLSL the basis is
// OpenSubdiv's own (Osd::GLSLPatchShaderSource::GetPatchBasisShaderSource(), compiled before this file with
// OSD_REAL as this file's double, so the float path gets float), the patch found by a descent of the
// face's copy of Far::PatchMap's quadtree (never a scan); in C++ the Context's evaluator answers (the CPU
// renderer: SubdivFace::evaluate, through the same patch table and Far::PatchMap).
#ifndef AB_KERNELS_PATCH_EVAL_H
#define AB_KERNELS_PATCH_EVAL_H

#if defined(__cplusplus)
#include "kernels/gpu_layout.h"
#include "kernels/nurbs_basis.h"
#endif

AB_NAMESPACE_BEGIN

#if !defined(__cplusplus)
// Far::PatchMap's quadrant of (u,v) at this level (median: half the level's size), (u,v) moved into it.
int patchQuadQuadrant(double median, inout double u, inout double v) {
  int uHalf = u >= median ? 1 : 0, vHalf = v >= median ? 1 : 0;
  u -= double(uHalf) * median;
  v -= double(vHalf) * median;
  return 2 * vHalf + uHalf;
}

// The same for triangles: 0, 1, 2 the corner triangles, 3 the middle one, which is rotated.
int patchTriQuadrant(double median, inout double u, inout double v, inout bool rotated) {
  if (!rotated) {
    if (u >= median) {
      u -= median;
      return 1;
    }
    if (v >= median) {
      v -= median;
      return 2;
    }
    if (u + v >= median) {
      rotated = true;
      return 3;
    }
    return 0;
  }
  if (u < median) {
    v -= median;
    return 1;
  }
  if (v < median) {
    u -= median;
    return 2;
  }
  u -= median;
  v -= median;
  if (u + v < median) {
    rotated = false;
    return 3;
  }
  return 0;
}

// The OpenSubdiv patch types the scene's patch faces hold (bit OSD_PATCH_DESCRIPTOR_* set; GlRenderer defines
// it from the scene, elsewhere every type) and the most control points a patch of them has. llvmpipe runs
// every branch a pixel group reaches, taken or not, so a Catmull-Clark scene should not pay for Loop's
// quartic box-spline basis at every pixel.
#ifndef AB_PATCH_TYPES
#define AB_PATCH_TYPES 0x678  // quads, triangles, Loop, regular, Gregory basis, Gregory triangle
#endif
#ifndef AB_PATCH_POINTS
#define AB_PATCH_POINTS 20
#endif
#define AB_HAS_PATCH_TYPE(t) ((AB_PATCH_TYPES & (1 << (t))) != 0)

// Copies the first `count` weights of six arrays into the AB_PATCH_POINTS-long ones (constant bounds: the
// compiler keeps both in registers instead of indexing memory).
#define AB_COPY_WEIGHTS(count, a, b, c, d, e, f) \
  for (int i = 0; i < (count); ++i) {            \
    wP[i] = a[i];                                \
    wDs[i] = b[i];                               \
    wDt[i] = c[i];                               \
    wDss[i] = d[i];                              \
    wDst[i] = e[i];                              \
    wDtt[i] = f[i];                              \
  }

// OpenSubdiv's cubic B-spline weights at t (Osd_evalBSplineCurve) and their derivatives, w[order * 4 + k], the
// phantom point beyond a boundary folded into its neighbours on these 1D weights (low end: w1 += 2 w0,
// w2 -= w0, w0 = 0; the high end mirrored), as the CPU evaluator folds them (geometry/subdiv/subdiv_limit.cpp
// bsplineBasis): OpenSubdiv's folds on the 16 tensor weights (Osd_boundBasisBSpline) are the same sums in
// another order, and cost six masked passes per pixel here.
void abBSplineCurve(double t, bool lowBoundary, bool highBoundary, out double w[12]) {
  double a[4], b[4], c[4];
  Osd_evalBSplineCurve(t, a, b, c);
  double lo = lowBoundary ? 1.0 : 0.0, hi = highBoundary ? 1.0 : 0.0;
  for (int k = 0; k < 4; ++k) {
    w[k] = a[k];
    w[4 + k] = b[k];
    w[8 + k] = c[k];
  }
  for (int o = 0; o < 12; o += 4) {
    w[o + 1] += 2.0 * lo * w[o + 0];
    w[o + 2] -= lo * w[o + 0];
    w[o + 0] -= lo * w[o + 0];
    w[o + 2] += 2.0 * hi * w[o + 3];
    w[o + 1] -= hi * w[o + 3];
    w[o + 3] -= hi * w[o + 3];
  }
}

// One patch type's branch of scenePatchBasis: OpenSubdiv's basis function of `count` weights, then `fold` (a
// boundary mask's statement or nothing), copied into the scene's arrays.
#define AB_PATCH_BASIS(kind, count, basis, fold)                       \
  if (type == (kind)) {                                                \
    double a[count], b[count], c[count], d[count], e[count], f[count]; \
    n = basis(s, t, a, b, c, d, e, f);                                 \
    fold AB_COPY_WEIGHTS(count, a, b, c, d, e, f)                      \
  }

// OsdEvaluatePatchBasisNormalized for the scene's patch types only: the same basis functions and boundary
// masks, weights past the patch's control points 0; returns the patch's control point count.
int scenePatchBasis(int type, OsdPatchParam param, double s, double t, out double wP[AB_PATCH_POINTS],
                    out double wDs[AB_PATCH_POINTS], out double wDt[AB_PATCH_POINTS], out double wDss[AB_PATCH_POINTS],
                    out double wDst[AB_PATCH_POINTS], out double wDtt[AB_PATCH_POINTS]) {
  for (int i = 0; i < AB_PATCH_POINTS; ++i) {
    wP[i] = 0.0;
    wDs[i] = 0.0;
    wDt[i] = 0.0;
    wDss[i] = 0.0;
    wDst[i] = 0.0;
    wDtt[i] = 0.0;
  }
  int boundary = OsdPatchParamGetBoundary(param), n = 0;
#if AB_HAS_PATCH_TYPE(OSD_PATCH_DESCRIPTOR_REGULAR)
  if (type == OSD_PATCH_DESCRIPTOR_REGULAR) {
    // Osd_EvalBasisBSpline's tensor products (wP[4 i + j] = s_j t_i) of the folded curve weights.
    double su[12], tv[12];
    abBSplineCurve(s, (boundary & 8) != 0, (boundary & 2) != 0, su);
    abBSplineCurve(t, (boundary & 1) != 0, (boundary & 4) != 0, tv);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        wP[4 * i + j] = su[j] * tv[i];
        wDs[4 * i + j] = su[4 + j] * tv[i];
        wDt[4 * i + j] = su[j] * tv[4 + i];
        wDss[4 * i + j] = su[8 + j] * tv[i];
        wDst[4 * i + j] = su[4 + j] * tv[4 + i];
        wDtt[4 * i + j] = su[j] * tv[8 + i];
      }
    n = 16;
  }
#endif
#if AB_HAS_PATCH_TYPE(OSD_PATCH_DESCRIPTOR_GREGORY_BASIS)
  AB_PATCH_BASIS(OSD_PATCH_DESCRIPTOR_GREGORY_BASIS, 20, Osd_EvalBasisGregory, )
#endif
#if AB_HAS_PATCH_TYPE(OSD_PATCH_DESCRIPTOR_LOOP)
  AB_PATCH_BASIS(OSD_PATCH_DESCRIPTOR_LOOP, 12, Osd_EvalBasisBoxSplineTri,
                 if (boundary != 0) Osd_boundBasisBoxSplineTri(boundary, a, b, c, d, e, f);)
#endif
#if AB_HAS_PATCH_TYPE(OSD_PATCH_DESCRIPTOR_GREGORY_TRIANGLE)
  AB_PATCH_BASIS(OSD_PATCH_DESCRIPTOR_GREGORY_TRIANGLE, 18, Osd_EvalBasisGregoryTri, )
#endif
#if AB_HAS_PATCH_TYPE(OSD_PATCH_DESCRIPTOR_QUADS)
  AB_PATCH_BASIS(OSD_PATCH_DESCRIPTOR_QUADS, 4, Osd_EvalBasisLinear, )
#endif
#if AB_HAS_PATCH_TYPE(OSD_PATCH_DESCRIPTOR_TRIANGLES)
  AB_PATCH_BASIS(OSD_PATCH_DESCRIPTOR_TRIANGLES, 3, Osd_EvalBasisLinearTri, )
#endif
  return n;
}

// The face's patch (entry relative to pf.firstPatch) holding the sub-face point (a,b): a descent of the face's
// patch quadtree (kSubPatchNode entries, Far::PatchMap's tree), -1 where there is none.
int findPatchEntry(PatchFace pf, int subFace, double a, double b) {
  bool triangle = pf.faceSize == 3 && pf.columns == 0, rotated = false;
  double u = clamp(a, 0.0, 1.0), v = clamp(b, 0.0, 1.0), median = 0.5;
  int entry = pf.patchCount + subFace;
  for (int depth = 0; depth < 32; ++depth, median *= 0.5) {
    SubPatch node = abSubPatches[pf.firstPatch + entry];
    int q = triangle ? patchTriQuadrant(median, u, v, rotated) : patchQuadQuadrant(median, u, v);
    entry = q == 0 ? node.field0 : q == 1 ? node.field1 : q == 2 ? node.firstControlPoint : node.controlPointCount;
    if (entry < pf.patchCount) return entry;
  }
  return -1;
}
#endif

// P and derivatives up to order two of patch face `face` at its (s,t) (geometry/subdiv/subdiv_surface.h's
// parameterization). False when the face has no patches or (s,t) lies off its surface (n-gon tiles k >= n,
// beyond a Loop triangle's diagonal).
AB_FUNC bool evaluatePatchFace(AB_CTX int face, double u, double v, AB_OUT(SurfaceDerivs) s) {
#if defined(__cplusplus)
  return ctx.evaluatePatchFace != nullptr && ctx.evaluatePatchFace(ctx.patchFaceUser, face, u, v, s);
#else
  PatchFace pf = abPatchFaces[face];
  if (pf.patchCount <= 0) return false;
  // (s,t) -> sub-face and its (a,b) in [0,1]^2: the tile's affine map, da/ds and db/dt.
  int subFace = 0;
  double a = u, b = v, da = 1.0, db = 1.0;
  if (pf.columns > 0) {
    int rows = (pf.faceSize + pf.columns - 1) / pf.columns;
    da = double(pf.columns);
    db = double(rows);
    int i = clamp(int(floor(u * da)), 0, pf.columns - 1);
    int j = clamp(int(floor(v * db)), 0, rows - 1);
    subFace = j * pf.columns + i;
    if (subFace >= pf.faceSize) return false;
    a = u * da - double(i);
    b = v * db - double(j);
  }
  int k = findPatchEntry(pf, subFace, a, b);
  if (k < 0) return false;
  SubPatch sp = abSubPatches[pf.firstPatch + k];
  OsdPatchParam param = OsdPatchParamInit(sp.field0, sp.field1, 0.0f);
  // (a,b) normalized to the patch (OsdPatchParamNormalize*, which also undoes the rotation of Loop's
  // middle sub-triangles).
  double ab[2] = double[](a, b);
  if (sp.type == OSD_PATCH_DESCRIPTOR_LOOP || sp.type == OSD_PATCH_DESCRIPTOR_GREGORY_TRIANGLE)
    OsdPatchParamNormalizeTriangle(param, ab);
  else
    OsdPatchParamNormalize(param, ab);
  double wP[AB_PATCH_POINTS], wDs[AB_PATCH_POINTS], wDt[AB_PATCH_POINTS], wDss[AB_PATCH_POINTS], wDst[AB_PATCH_POINTS],
      wDtt[AB_PATCH_POINTS];
  int n = scenePatchBasis(sp.type, param, ab[0], ab[1], wP, wDs, wDt, wDss, wDst, wDtt);
  // Back from the patch to the sub-face: the inverse of the patch's parameter fraction per derivative
  // (2^depth, one level less below an n-gon's split), the first derivatives of a rotated sub-triangle
  // negated (OsdEvaluatePatchBasis scales by 2^depth and also negates the second ones, which are not).
  double d1 = 1.0 / OsdPatchParamGetParamFraction(param);
  double d2 = d1 * d1;
  if (sp.type == OSD_PATCH_DESCRIPTOR_LOOP || sp.type == OSD_PATCH_DESCRIPTOR_GREGORY_TRIANGLE)
    if (OsdPatchParamIsTriangleRotated(param)) d1 = -d1;
  dvec3 p = dvec3(0.0), ps = dvec3(0.0), pt = dvec3(0.0), pss = dvec3(0.0), pst = dvec3(0.0), ptt = dvec3(0.0);
  for (int c = 0; c < AB_PATCH_POINTS; ++c) {  // a constant bound: the weights stay in registers
    dvec3 x = c < n ? patchControlPoint(sp.firstControlPoint + c) : dvec3(0.0);
    p += wP[c] * x;
    ps += wDs[c] * x;
    pt += wDt[c] * x;
    pss += wDss[c] * x;
    pst += wDst[c] * x;
    ptt += wDtt[c] * x;
  }
  s.p = p;
  s.su = ps * (d1 * da);
  s.sv = pt * (d1 * db);
  s.suu = pss * (d2 * da * da);
  s.suv = pst * (d2 * da * db);
  s.svv = ptt * (d2 * db * db);
  return true;
#endif
}

AB_NAMESPACE_END

#endif  // AB_KERNELS_PATCH_EVAL_H
