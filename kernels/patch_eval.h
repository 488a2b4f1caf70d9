// patch_eval.h: exact evaluation of the subdivision faces that are not one polynomial patch (faces next to
// extraordinary vertices or sharp features, n-gon sub-faces, Loop triangles) from OpenSubdiv's adaptive
// Far::PatchTable (PatchFace, SubPatch, control points of kernels/gpu_layout.h). In GLSL the basis is
// OpenSubdiv's own (Osd::GLSLPatchShaderSource::GetPatchBasisShaderSource(), compiled before this file with
// OSD_REAL as this file's double, so the float path gets float); in C++ the Context's evaluator answers
// (the CPU renderer: Bfr, which builds the same patches).
#ifndef AB_KERNELS_PATCH_EVAL_H
#define AB_KERNELS_PATCH_EVAL_H

#if defined(__cplusplus)
#include "kernels/gpu_layout.h"
#include "kernels/nurbs_basis.h"
#endif

AB_NAMESPACE_BEGIN

#if !defined(__cplusplus)
// Whether the patch with parameter `param` holds the sub-face point (a,b); (a,b) comes back normalized to
// the patch (OsdPatchParamNormalize*, which also undoes the rotation of Loop's middle sub-triangles).
bool patchHolds(int type, OsdPatchParam param, inout double ab[2]) {
  const double eps = 1e-6;
  if (type == OSD_PATCH_DESCRIPTOR_LOOP || type == OSD_PATCH_DESCRIPTOR_GREGORY_TRIANGLE) {
    OsdPatchParamNormalizeTriangle(param, ab);
    return ab[0] >= -eps && ab[1] >= -eps && ab[0] + ab[1] <= 1.0 + eps;
  }
  OsdPatchParamNormalize(param, ab);
  return ab[0] >= -eps && ab[1] >= -eps && ab[0] <= 1.0 + eps && ab[1] <= 1.0 + eps;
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
  for (int k = 0; k < pf.patchCount; ++k) {
    SubPatch sp = abSubPatches[pf.firstPatch + k];
    if (sp.subFace != subFace) continue;
    OsdPatchParam param = OsdPatchParamInit(sp.field0, sp.field1, 0.0f);
    double ab[2] = double[](a, b);
    if (!patchHolds(sp.type, param, ab)) continue;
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
  }
  return false;
#endif
}

AB_NAMESPACE_END

#endif  // AB_KERNELS_PATCH_EVAL_H
