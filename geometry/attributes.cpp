#include "geometry/attributes.h"

#include <algorithm>
#include <cmath>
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
    case Attribute::Su: return su;
    case Attribute::Sv: return sv;
    case Attribute::Suv: return suv;
    case Attribute::Suu: return suu;
    case Attribute::Svv: return svv;
    case Attribute::N: return n;
    case Attribute::K: return K;
    case Attribute::H: return H;
    case Attribute::K1: return k1;
    case Attribute::K2: return k2;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

GeometricAttributes computeAttributes(const SurfaceSample& s) {
  GeometricAttributes a;
  a.point = s.p;
  a.su = glm::length(s.su);
  a.sv = glm::length(s.sv);
  a.suv = glm::length(s.suv);
  a.suu = glm::length(s.suu);
  a.svv = glm::length(s.svv);
  const glm::dvec3 cross = glm::cross(s.su, s.sv);
  a.n = glm::length(cross);
  const double e = glm::dot(s.su, s.su), f = glm::dot(s.su, s.sv), g = glm::dot(s.sv, s.sv);
  // A vanishing area element relative to the derivative lengths means the normal is undefined here
  // (pole, collapsed edge, or a singular parameterization): curvatures are NaN, not infinities.
  if (!(a.n > 1e-14 * (e + g)) || !std::isfinite(a.n)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    a.normal = glm::dvec3(nan);
    a.K = a.H = a.k1 = a.k2 = nan;
    return a;
  }
  a.normal = cross / a.n;
  const double l = glm::dot(s.suu, a.normal), m = glm::dot(s.suv, a.normal), nn = glm::dot(s.svv, a.normal);
  // EG - F^2 == |Su x Sv|^2 exactly in exact arithmetic; the cross product form loses less precision.
  const double det = a.n * a.n;
  a.K = (l * nn - m * m) / det;
  a.H = (e * nn - 2.0 * f * m + g * l) / (2.0 * det);
  // sqrt(H^2 - K) loses half the digits near umbilics (1e-8 on a sphere), so take the half-difference
  // of the principal curvatures from the second fundamental form in the orthonormal tangent frame
  // t1 = Su/|Su|, t2 = N x t1, where it has no cancellation: h11 = L/E, h12 = (M - F h11)/n,
  // h22 = (E N - F (2M - F h11))/n^2. (sqrt rather than hypot keeps batch evaluators vectorisable.)
  const double h11 = l / e, h12 = (m - f * h11) / a.n, h22 = (e * nn - f * (2.0 * m - f * h11)) / det;
  const double half = 0.5 * (h11 - h22), disc = std::sqrt(half * half + h12 * h12);
  a.k1 = a.H + disc;
  a.k2 = a.H - disc;
  return a;
}

}  // namespace ab
