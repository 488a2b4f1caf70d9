#include "geometry/model/attributes.h"

#include "kernels/attribute_formulas.h"

#include <limits>

namespace ab {
namespace {

struct AttributeInfo {
  Attribute attribute;
  std::string_view name;
  std::string_view description;
};

constexpr AttributeInfo kInfo[kAttributeCount] = {
    {Attribute::Su, "su", "|Su|"},
    {Attribute::Sv, "sv", "|Sv|"},
    {Attribute::Suv, "suv", "|Suv|"},
    {Attribute::Suu, "suu", "|Suu|"},
    {Attribute::Svv, "svv", "|Svv|"},
    {Attribute::N, "n", "|Su x Sv|, area element"},
    {Attribute::K, "K", "Gaussian curvature"},
    {Attribute::H, "H", "mean curvature"},
    {Attribute::K1, "k1", "max principal"},
    {Attribute::K2, "k2", "min principal"},
};

}  // namespace

std::string_view attributeName(Attribute a) { return kInfo[static_cast<int>(a)].name; }
std::string_view attributeDescription(Attribute a) { return kInfo[static_cast<int>(a)].description; }

std::optional<Attribute> attributeFromName(std::string_view name) {
  for (const auto& info : kInfo)
    if (info.name == name) return info.attribute;
  return std::nullopt;
}

double GeometricAttributes::value(Attribute a) const {
  switch (a) {
    case Attribute::Su:
      return su;
    case Attribute::Sv:
      return sv;
    case Attribute::Suv:
      return suv;
    case Attribute::Suu:
      return suu;
    case Attribute::Svv:
      return svv;
    case Attribute::N:
      return n;
    case Attribute::K:
      return K;
    case Attribute::H:
      return H;
    case Attribute::K1:
      return k1;
    case Attribute::K2:
      return k2;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

GeometricAttributes computeAttributes(const SurfaceSample& s) {
  const shared::AttributeValues k = shared::geometricAttributes(s);
  return {s.p, k.normal, k.su, k.sv, k.suv, k.suu, k.svv, k.n, k.K, k.H, k.k1, k.k2};
}

}  // namespace ab
