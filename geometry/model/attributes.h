#pragma once
// Geometric attributes of a surface at one sample: derivative magnitudes, the unit normal along
// Su x Sv (OpenCASCADE's convention) and the curvatures from the first and second fundamental forms.
// Where |Su x Sv| vanishes (poles, collapsed edges) the normal and the curvatures are NaN.
#include "geometry/model/surface.h"
#include "kernels/attribute_codes.h"

#include <array>
#include <optional>
#include <string_view>

namespace ab {

// The surface attributes (geometry/model/attribute_catalogue.h holds one row per code); kAllAttributes
// lists those of the probe record, in the order of their CLI keys. The values are the shared attribute codes
// (kernels/attribute_codes.h) that ramps carry to the shaders, so inserting an attribute there and here
// cannot shift one side only.
enum class Attribute {
  Su = shared::kAttrSu,
  Sv = shared::kAttrSv,
  Suv = shared::kAttrSuv,
  Suu = shared::kAttrSuu,
  Svv = shared::kAttrSvv,
  N = shared::kAttrN,
  K = shared::kAttrK,
  H = shared::kAttrH,
  K1 = shared::kAttrK1,
  K2 = shared::kAttrK2,
  // Derived from the ones above (and a slot's parameters); not in the probe record (kAllAttributes).
  Rmin = shared::kAttrRmin,
  Rmax = shared::kAttrRmax,
  Draft = shared::kAttrDraft,
};
inline constexpr int kAttributeCount = shared::kGeometricAttributeCount;
inline constexpr std::array<Attribute, kAttributeCount> kAllAttributes = {
    Attribute::Su, Attribute::Sv, Attribute::Suv, Attribute::Suu, Attribute::Svv,
    Attribute::N,  Attribute::K,  Attribute::H,   Attribute::K1,  Attribute::K2};

// The shared code of an attribute (what RampParams::attributeCode and the shaders' exact mode use).
constexpr int attributeCode(Attribute a) { return static_cast<int>(a); }

// kAllAttributes lists every code once, in code order (tables indexed by attributeCode rely on it).
static_assert([] {
  for (int i = 0; i < kAttributeCount; ++i)
    if (attributeCode(kAllAttributes[static_cast<std::size_t>(i)]) != i) return false;
  return true;
}());
static_assert(attributeCode(Attribute::K2) == shared::kGeometricAttributeCount - 1);

// CLI / scene key of an attribute: su sv suv suu svv n K H k1 k2 rmin rmax ... (the catalogue's name).
std::string_view attributeName(Attribute a);
// Inverse of attributeName (exact match, surface attributes only).
std::optional<Attribute> attributeFromName(std::string_view name);
// Short human-readable description for legends, e.g. "Gaussian curvature" or "|Su|".
std::string_view attributeDescription(Attribute a);

struct GeometricAttributes {
  glm::dvec3 point{0.0}, normal{0.0};
  double su = 0, sv = 0, suv = 0, suu = 0, svv = 0, n = 0;
  double K = 0, H = 0, k1 = 0, k2 = 0;

  // The attribute with the catalogue's default parameters, or with `params` (AttributeSpec::params).
  double value(Attribute a) const;
  double value(Attribute a, const glm::dvec4& params) const;
};

GeometricAttributes computeAttributes(const SurfaceSample& s);

}  // namespace ab
