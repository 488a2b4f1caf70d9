#include "geometry/model/attributes.h"

#include "geometry/model/attribute_catalogue.h"
#include "kernels/attribute_formulas.h"

#include <cmath>

namespace ab {

std::string_view attributeName(Attribute a) { return catalogueRow(attributeCode(a))->name; }
std::string_view attributeDescription(Attribute a) { return catalogueRow(attributeCode(a))->description; }

std::optional<Attribute> attributeFromName(std::string_view name) {
  const AttributeRow* r = catalogueRow(name);
  if (!r || r->family != AttributeFamily::Surface) return std::nullopt;
  return static_cast<Attribute>(r->code);
}

double GeometricAttributes::value(Attribute a) const {
  // The record's attributes take no parameters (and this is the tessellation's inner loop).
  const int code = attributeCode(a);
  return value(a, code < shared::kGeometricAttributeCount ? glm::dvec4(0.0) : defaultParameters(code));
}

double GeometricAttributes::value(Attribute a, const glm::dvec4& params) const {
  const shared::AttributeValues v{normal, su, sv, suv, suu, svv, n, K, H, k1, k2, !std::isnan(normal.x)};
  return shared::surfaceAttributeValue(v, attributeCode(a), params);
}

GeometricAttributes computeAttributes(const SurfaceSample& s) {
  const shared::AttributeValues k = shared::geometricAttributes(s);
  return {s.p, k.normal, k.su, k.sv, k.suv, k.suu, k.svv, k.n, k.K, k.H, k.k1, k.k2};
}

}  // namespace ab
