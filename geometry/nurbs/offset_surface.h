#pragma once
// OffsetSurface: S_o(u,v) = S(u,v) + d N(u,v), N = Su x Sv / |Su x Sv|, of a NURBS basis S (a NurbsSurface or a
// ReparamNurbsSurface) by a signed distance d, evaluated exactly: no NURBS form of an offset exists in general
// (OpenCASCADE's GeomConvert only approximates one), but its position and partials up to order two follow in
// closed form from the basis's partials up to order three (kernels/offset_eval.h, the same formula the fragment
// stage evaluates for kFaceOffset faces). It keeps the basis's parameters, domain and knots. Where N is undefined
// (Su x Sv = 0) evaluation gives NaN. The CAD reader makes it from Geom_OffsetSurface (nested offsets add up).
#include "geometry/model/surface.h"
#include "kernels/offset_eval.h"

#include <memory>

namespace ab {

class OffsetSurface final : public Surface {
 public:
  // basis: a surface with NURBS data of its own (no offset) and order-three sided derivatives; throws
  // GeometryError otherwise or when the distance is not finite.
  OffsetSurface(std::shared_ptr<const Surface> basis, double distance);

  ParamDomain domain() const override { return basis_->domain(); }
  SurfaceSample evaluate(double u, double v) const override;
  std::string kind() const override { return "offset of " + basis_->kind(); }
  // The basis's knot lines: an offset is one order less smooth across them (N holds first derivatives).
  std::vector<KnotLine> knotLines() const override;
  SurfaceDerivatives evaluateSided(double u, double v, ParamSide sideU, ParamSide sideV) const override;
  SpanLayout spanLayout() const override { return basis_->spanLayout(); }
  std::optional<NurbsData> nurbsData() const override;
  int encodeForGpu(const ParamDomain& inUse, GpuFaceEncoder& out) const override;  // nurbs_gpu.cpp

  const Surface& basis() const { return *basis_; }
  double distance() const { return distance_; }

 private:
  std::shared_ptr<const Surface> basis_;
  double distance_;
};

// The kernels' order-three sample of a basis's derivatives (d[k][l], order >= 3).
shared::SurfaceDerivs3 derivs3From(const SurfaceDerivatives& d);

}  // namespace ab
