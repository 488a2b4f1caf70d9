// The NURBS kinds' GPU encoding (Surface::encodeForGpu): knots, the native -> NURBS parameter maps' breaks
// and the homogeneous control points (and an offset surface's distance), for kernels/nurbs_eval.h, at every degree
// NurbsSurface takes (the GL program's arrays are sized by the scene's largest degree).
#include "geometry/model/gpu_encoding.h"
#include "geometry/nurbs/nurbs_surface.h"
#include "geometry/nurbs/offset_surface.h"
#include "geometry/nurbs/reparam_nurbs_surface.h"

namespace ab {

int encodeNurbsForGpu(const NurbsData& data, GpuFaceEncoder& out) {
  const NurbsSurface& nurbs = *data.surface;
  static_assert(shared::kMaxShaderDegree >= kMaxNurbsDegree, "every NurbsSurface is exact per pixel");
  shared::FaceParams& fp = out.face;
  // The half-angle maps' breaks go into the knot buffer before the knots (none: identity).
  auto addMap = [&](const std::vector<double>& breaks, int& first, int& count) {
    first = static_cast<int>(out.knots.size());
    count = static_cast<int>(breaks.size());
    out.knots.insert(out.knots.end(), breaks.begin(), breaks.end());
  };
  addMap(data.mapBreaksU, fp.firstMapU, fp.mapCountU);
  addMap(data.mapBreaksV, fp.firstMapV, fp.mapCountV);
  fp.degreeU = nurbs.degreeU();
  fp.degreeV = nurbs.degreeV();
  fp.countU = nurbs.countU();
  fp.countV = nurbs.countV();
  fp.firstKnotU = static_cast<int>(out.knots.size());
  fp.firstKnotV = static_cast<int>(out.knots.size() + nurbs.knotsU().size());
  fp.firstControlPoint = static_cast<int>(out.controlPoints.size());
  out.knots.insert(out.knots.end(), nurbs.knotsU().begin(), nurbs.knotsU().end());
  out.knots.insert(out.knots.end(), nurbs.knotsV().begin(), nurbs.knotsV().end());
  out.controlPoints.insert(out.controlPoints.end(), nurbs.homogeneousControlPoints().begin(),
                           nurbs.homogeneousControlPoints().end());
  if (data.offset == 0.0) return shared::kFaceNurbs;
  // An offset surface (kernels/offset_eval.h): the distance goes into the knot buffer, a double like the knots.
  fp.offsetKnot = static_cast<int>(out.knots.size());
  out.knots.push_back(data.offset);
  return shared::kFaceOffset;
}

int NurbsSurface::encodeForGpu(const ParamDomain&, GpuFaceEncoder& out) const {
  return encodeNurbsForGpu(*nurbsData(), out);
}

int ReparamNurbsSurface::encodeForGpu(const ParamDomain&, GpuFaceEncoder& out) const {
  return encodeNurbsForGpu(*nurbsData(), out);
}

int OffsetSurface::encodeForGpu(const ParamDomain&, GpuFaceEncoder& out) const {
  return encodeNurbsForGpu(*nurbsData(), out);
}

}  // namespace ab
