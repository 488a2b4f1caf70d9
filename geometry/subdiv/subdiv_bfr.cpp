// SubdivBfrReference: Bfr surfaces per face (subdiv_bfr.h).
#include "geometry/subdiv/subdiv_bfr.h"

#include "geometry/subdiv/internal/subdiv_limit.h"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>

#include <cmath>
#include <limits>

namespace ab {

namespace osd = OpenSubdiv;
using BfrSurface = osd::Bfr::Surface<double>;

struct SubdivBfrReference::Impl {
  std::vector<BfrSurface> surfaces;  // one per base face; invalid where there is no limit surface
  std::vector<size_t> patchOffset;   // first double of face f's patch points in patchPoints
  std::vector<double> patchPoints;
  std::vector<int> columns;  // U of the sub-face tiling
};

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Step for the sign check of fixLoopSecondDerivativeSign, in Bfr's (u,v).
constexpr double kSignProbeStep = 1e-5;

double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Bfr inherits OpenSubdiv 3.5's sign error in the second derivatives of rotated Loop sub-triangles (see
// evaluateLimit); which sub-patch holds (u,v) is internal to Bfr, so the sign is decided against central
// differences of the (correct) first derivatives: the surface is C2 there (rotated leaves never touch an
// extraordinary vertex), so the differences agree with the true second derivatives to O(h^2).
void fixLoopSecondDerivativeSign(const BfrSurface& surface, const double uv[2], const double* patch, double duu[3],
                                 double duv[3], double dvv[3]) {
  const BfrSurface::PointDescriptor xyz(3);
  const double h = kSignProbeStep;
  double p[3], du[4][3], dv[4][3];
  const double probes[4][2] = {{uv[0] + h, uv[1]}, {uv[0] - h, uv[1]}, {uv[0], uv[1] + h}, {uv[0], uv[1] - h}};
  for (int k = 0; k < 4; ++k) surface.Evaluate(probes[k], patch, xyz, p, du[k], dv[k]);
  double fuu[3], fuv[3], fvv[3];
  for (int c = 0; c < 3; ++c) {
    fuu[c] = (du[0][c] - du[1][c]) / (2 * h);
    fuv[c] = (dv[0][c] - dv[1][c] + du[2][c] - du[3][c]) / (4 * h);
    fvv[c] = (dv[2][c] - dv[3][c]) / (2 * h);
  }
  if (dot3(duu, fuu) + dot3(duv, fuv) + dot3(dvv, fvv) >= 0) return;
  for (int c = 0; c < 3; ++c) {
    duu[c] = -duu[c];
    duv[c] = -duv[c];
    dvv[c] = -dvv[c];
  }
}

}  // namespace

SubdivBfrReference::SubdivBfrReference(const ControlMesh& mesh, SubdivScheme scheme) : impl_(new Impl) {
  std::unique_ptr<osd::Far::TopologyRefiner> refiner = createRefiner(mesh, scheme);
  const int numFaces = static_cast<int>(mesh.faceSizes.size());
  impl_->surfaces.resize(static_cast<size_t>(numFaces));
  impl_->patchOffset.assign(static_cast<size_t>(numFaces), 0);
  impl_->columns.assign(static_cast<size_t>(numFaces), 0);
  osd::Bfr::SurfaceFactory::Options factoryOptions;
  factoryOptions.SetApproxLevelSmooth(kApproxLevel).SetApproxLevelSharp(kApproxLevel);
  osd::Bfr::RefinerSurfaceFactory<> factory(*refiner, factoryOptions);
  const BfrSurface::PointDescriptor xyz(3);
  size_t total = 0;
  for (int f = 0; f < numFaces; ++f) {
    BfrSurface& s = impl_->surfaces[static_cast<size_t>(f)];
    if (!factory.InitVertexSurface(f, &s)) continue;
    impl_->patchOffset[static_cast<size_t>(f)] = total;
    total += 3 * static_cast<size_t>(s.GetNumPatchPoints());
    const osd::Bfr::Parameterization param = s.GetParameterization();
    if (param.HasSubFaces()) {
      int cols = param.GetFaceSize();
      for (int k = 1; k < param.GetFaceSize() && cols == param.GetFaceSize(); ++k) {
        double uv[2];
        param.GetVertexCoord(k, uv);
        if (uv[1] > 0.0) cols = k;
      }
      impl_->columns[static_cast<size_t>(f)] = cols;
    }
  }
  impl_->patchPoints.resize(total);
  for (int f = 0; f < numFaces; ++f) {
    const BfrSurface& s = impl_->surfaces[static_cast<size_t>(f)];
    if (s.IsValid())
      s.PreparePatchPoints(&mesh.points[0].x, xyz, &impl_->patchPoints[impl_->patchOffset[static_cast<size_t>(f)]],
                           xyz);
  }
}

SubdivBfrReference::~SubdivBfrReference() = default;

bool SubdivBfrReference::hasLimitSurface(int face) const {
  return impl_->surfaces[static_cast<size_t>(face)].IsValid();
}

bool SubdivBfrReference::isRegular(int face) const {
  return hasLimitSurface(face) && impl_->surfaces[static_cast<size_t>(face)].IsRegular();
}

SurfaceSample SubdivBfrReference::evaluate(int face, double s, double t) const {
  const glm::dvec3 nan(kNaN);
  const SurfaceSample none{nan, nan, nan, nan, nan, nan};
  const BfrSurface& surface = impl_->surfaces[static_cast<size_t>(face)];
  if (!surface.IsValid() || !std::isfinite(s) || !std::isfinite(t)) return none;
  const osd::Bfr::Parameterization param = surface.GetParameterization();
  // (s,t) -> Bfr's (u,v) and the chain-rule factors du/ds, dv/dt (the map is affine per tile).
  double uv[2] = {s, t};
  double du = 1.0, dv = 1.0;
  if (param.GetType() == osd::Bfr::Parameterization::TRI) {
    if (s < -kParamTol || t < -kParamTol || s + t > 1.0 + kParamTol) return none;
  } else if (param.HasSubFaces()) {
    SubFacePoint at;
    if (!locateSubFace(param.GetFaceSize(), impl_->columns[static_cast<size_t>(face)], s, t, at)) return none;
    const double local[2] = {at.a, at.b};
    param.ConvertNormalizedSubFaceToCoord(at.subFace, local, uv);
    // Normalized sub-face coordinates are twice Bfr's unnormalized ones.
    du = 0.5 * at.da;
    dv = 0.5 * at.db;
  }
  double p[3], pu[3], pv[3], puu[3], puv[3], pvv[3];
  const double* patch = &impl_->patchPoints[impl_->patchOffset[static_cast<size_t>(face)]];
  surface.Evaluate(uv, patch, BfrSurface::PointDescriptor(3), p, pu, pv, puu, puv, pvv);
  if (param.GetType() == osd::Bfr::Parameterization::TRI && !surface.IsRegular())
    fixLoopSecondDerivativeSign(surface, uv, patch, puu, puv, pvv);
  SurfaceSample r;
  r.p = {p[0], p[1], p[2]};
  r.su = glm::dvec3(pu[0], pu[1], pu[2]) * du;
  r.sv = glm::dvec3(pv[0], pv[1], pv[2]) * dv;
  r.suu = glm::dvec3(puu[0], puu[1], puu[2]) * (du * du);
  r.suv = glm::dvec3(puv[0], puv[1], puv[2]) * (du * dv);
  r.svv = glm::dvec3(pvv[0], pvv[1], pvv[2]) * (dv * dv);
  return r;
}

}  // namespace ab
