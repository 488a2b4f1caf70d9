#pragma once
// ReparamNurbsSurface: a NurbsSurface evaluated through one monotone parameter map per direction, so that a
// face keeps its native parameters where no NURBS can carry them. The case that needs it: angles. A circle
// (and so a cylinder, cone, sphere, torus or surface of revolution) has rational quadratic NURBS forms, but
// none whose parameter is the angle itself; OpenCASCADE's GeomConvert puts the knots at the native angles
// and runs each span with the half-angle tangent in between. ParamMap::halfAngle undoes exactly that, so
// probing (u,v) here gives what OpenCASCADE gives on the analytic surface at (u,v). The NURBS stays
// available (nurbs()) for code that wants control points; it then works in NURBS parameters.
#include "geometry/nurbs/nurbs_surface.h"

#include <memory>
#include <vector>

namespace ab {

// Native parameter t -> NURBS parameter s(t) with s'(t) and s''(t). Identity, or per span [a,b] of
// `breaks` (where t and s agree) the half-angle map s = m + (b-a) tan((t-m)/2) / (2 tan((b-a)/4)),
// m = (a+b)/2, which is the parameter of the rational quadratic arc with weights 1, cos((b-a)/2), 1.
struct ParamMap {
  struct Value {
    double s, ds, dds, ddds = 0.0;  // s(t) and its first three derivatives
  };

  static ParamMap identity() { return {}; }
  // breaks: increasing span boundaries, each span shorter than 2 pi (GeomConvert uses <= 2 pi / 3).
  static ParamMap halfAngle(std::vector<double> breaks);

  bool isIdentity() const { return breaks_.empty(); }
  const std::vector<double>& breaks() const { return breaks_; }
  // Outside [breaks.front(), breaks.back()] the first or last span's formula continues.
  Value operator()(double t) const { return at(t, ParamSide::Above); }
  // At a break, Below takes the span that ends there (one-sided derivatives from the left).
  Value at(double t, ParamSide side) const;
  // s(t) alone, the same bits as operator()(t).s (the position-only path).
  double value(double t) const;
  // The t with s(t) = s (monotone, so bisection), for knot values of the NURBS that are not breaks.
  double inverse(double s) const;

 private:
  std::vector<double> breaks_;
  std::vector<double> tanQuarter_;  // per span: tan((b-a)/4), the same value at() would compute
};

class ReparamNurbsSurface final : public Surface {
 public:
  ReparamNurbsSurface(std::shared_ptr<const NurbsSurface> nurbs, ParamMap mapU, ParamMap mapV);

  // The maps fix the domain's corners, so it is the NURBS domain.
  ParamDomain domain() const override { return nurbs_->domain(); }
  SurfaceSample evaluate(double u, double v) const override;
  glm::dvec3 position(double u, double v) const override { return nurbs_->position(mapU_.value(u), mapV_.value(v)); }
  void evaluateGrid(std::span<const double> us, std::span<const double> vs,
                    std::span<SurfaceSample> out) const override;
  std::string kind() const override;
  std::vector<KnotLine> knotLines() const override;
  int sidedDerivativeOrder() const override { return SurfaceDerivatives::kMaxOrder; }
  // The chain rule (Faa di Bruno for a separable map) up to order three on the NURBS's one-sided partials.
  SurfaceDerivatives evaluateSided(double u, double v, ParamSide sideU, ParamSide sideV) const override;
  // The maps agree with the identity at the knots, so the knots are native span breaks too.
  SpanLayout spanLayout() const override { return nurbs_->spanLayout(); }
  std::optional<NurbsData> nurbsData() const override {
    return NurbsData{nurbs_.get(), mapU_.breaks(), mapV_.breaks()};
  }
  int encodeForGpu(const ParamDomain& inUse, GpuFaceEncoder& out) const override;  // nurbs_gpu.cpp

  const NurbsSurface& nurbs() const { return *nurbs_; }
  const ParamMap& mapU() const { return mapU_; }
  const ParamMap& mapV() const { return mapV_; }

 private:
  std::shared_ptr<const NurbsSurface> nurbs_;
  ParamMap mapU_, mapV_;
};

}  // namespace ab
