#include "geometry/nurbs/offset_surface.h"

#include "base/input_error.h"

#include <cmath>

namespace ab {

OffsetSurface::OffsetSurface(std::shared_ptr<const Surface> basis, double distance)
    : basis_(std::move(basis)), distance_(distance) {
  if (!basis_) throw GeometryError("offset surface without a basis surface");
  const std::optional<NurbsData> data = basis_->nurbsData();
  if (!data || !data->surface || data->offset != 0.0)
    throw GeometryError("the basis of an offset surface must be a NURBS surface (nested offsets add their distances)");
  if (basis_->sidedDerivativeOrder() < 3) throw GeometryError("the basis of an offset surface needs third derivatives");
  if (!std::isfinite(distance_)) throw GeometryError("offset distance is not finite");
}

shared::SurfaceDerivs3 derivs3From(const SurfaceDerivatives& d) {
  shared::SurfaceDerivs3 s;
  s.p = d.d[0][0];
  s.su = d.d[1][0];
  s.sv = d.d[0][1];
  s.suu = d.d[2][0];
  s.suv = d.d[1][1];
  s.svv = d.d[0][2];
  s.d30 = d.d[3][0];
  s.d21 = d.d[2][1];
  s.d12 = d.d[1][2];
  s.d03 = d.d[0][3];
  return s;
}

SurfaceSample OffsetSurface::evaluate(double u, double v) const {
  // Above on both sides is the span evaluate() takes (findKnotSpan).
  return shared::offsetDerivatives(derivs3From(basis_->evaluateSided(u, v, ParamSide::Above, ParamSide::Above)),
                                   distance_);
}

std::vector<KnotLine> OffsetSurface::knotLines() const {
  std::vector<KnotLine> lines = basis_->knotLines();
  for (KnotLine& k : lines) k.degree -= 1;
  return lines;
}

SurfaceDerivatives OffsetSurface::evaluateSided(double u, double v, ParamSide sideU, ParamSide sideV) const {
  return derivativesFromSample(
      shared::offsetDerivatives(derivs3From(basis_->evaluateSided(u, v, sideU, sideV)), distance_));
}

std::optional<NurbsData> OffsetSurface::nurbsData() const {
  std::optional<NurbsData> data = basis_->nurbsData();
  data->offset = distance_;
  return data;
}

}  // namespace ab
