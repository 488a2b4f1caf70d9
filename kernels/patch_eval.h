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
  double wP[20], wDs[20], wDt[20], wDss[20], wDst[20], wDtt[20];
  int n = OsdEvaluatePatchBasisNormalized(sp.type, param, ab[0], ab[1], wP, wDs, wDt, wDss, wDst, wDtt);
  // Back from the patch to the sub-face: the inverse of the patch's parameter fraction per derivative
  // (2^depth, one level less below an n-gon's split), the first derivatives of a rotated sub-triangle
  // negated (OsdEvaluatePatchBasis scales by 2^depth and also negates the second ones, which are not).
  double d1 = 1.0 / OsdPatchParamGetParamFraction(param);
  double d2 = d1 * d1;
  if (sp.type == OSD_PATCH_DESCRIPTOR_LOOP || sp.type == OSD_PATCH_DESCRIPTOR_GREGORY_TRIANGLE)
    if (OsdPatchParamIsTriangleRotated(param)) d1 = -d1;
  dvec3 p = dvec3(0.0), ps = dvec3(0.0), pt = dvec3(0.0), pss = dvec3(0.0), pst = dvec3(0.0), ptt = dvec3(0.0);
  for (int c = 0; c < n; ++c) {
    dvec3 x = abControlPoints[sp.firstControlPoint + c].xyz;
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
