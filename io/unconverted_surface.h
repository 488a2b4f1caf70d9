#pragma once
// UnconvertedSurface: stands in for a CAD face whose surface could not be converted, so face indices stay
// those of the file: same domain, every value NaN (the convention for undefined values), kind
// "unconverted". Private to io/ (the CAD reader and its model transport).
#include "geometry/model/surface.h"

#include <limits>

namespace ab {

class UnconvertedSurface final : public Surface {
 public:
  explicit UnconvertedSurface(ParamDomain d) : domain_(d) {}
  ParamDomain domain() const override { return domain_; }
  SurfaceSample evaluate(double, double) const override {
    SurfaceSample s;
    s.p = s.su = s.sv = s.suu = s.suv = s.svv = glm::dvec3(std::numeric_limits<double>::quiet_NaN());
    return s;
  }
  std::string kind() const override { return "unconverted"; }

 private:
  ParamDomain domain_;
};

}  // namespace ab
