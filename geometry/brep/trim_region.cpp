#include "geometry/brep/trim_region.h"

#include <algorithm>
#include <limits>

namespace ab {

bool insideTrimmedRegion(const ModelFace& face, double u, double v) {
  if (!face.domain.contains(u, v)) return false;
  if (face.trims.empty()) return true;
  // Even-odd crossing count of a ray towards +u; half-open edge rule so shared vertices count once.
  bool inside = false;
  for (const TrimLoop& loop : face.trims) {
    const size_t n = loop.uv.size();
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
      const glm::dvec2& a = loop.uv[i];
      const glm::dvec2& b = loop.uv[j];
      if ((a.y > v) != (b.y > v)) {
        const double uCross = a.x + (v - a.y) / (b.y - a.y) * (b.x - a.x);
        if (u < uCross) inside = !inside;
      }
    }
  }
  return inside;
}

glm::dvec2 closestTrimPoint(const ModelFace& face, const glm::dvec2& uv, const glm::dvec2& scale) {
  glm::dvec2 best = uv;
  double bestDistance = std::numeric_limits<double>::infinity();
  const glm::dvec2 q = uv / scale;
  for (const TrimLoop& loop : face.trims) {
    const size_t n = loop.uv.size();
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
      const glm::dvec2 a = loop.uv[j] / scale, b = loop.uv[i] / scale;
      const glm::dvec2 ab = b - a;
      const double len2 = glm::dot(ab, ab);
      const double t = len2 > 0 ? std::clamp(glm::dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
      const glm::dvec2 p = a + t * ab;
      const double d = glm::dot(p - q, p - q);
      if (d < bestDistance) {
        bestDistance = d;
        best = p * scale;
      }
    }
  }
  return best;
}

ParamDomain trimBounds(const ModelFace& face) {
  const ParamDomain& d = face.domain;
  if (face.trims.empty()) return d;
  ParamDomain b{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const TrimLoop& loop : face.trims)
    for (const glm::dvec2& p : loop.uv) {
      b.u0 = std::min(b.u0, p.x), b.u1 = std::max(b.u1, p.x);
      b.v0 = std::min(b.v0, p.y), b.v1 = std::max(b.v1, p.y);
    }
  b.u0 = std::max(b.u0, d.u0), b.u1 = std::min(b.u1, d.u1);
  b.v0 = std::max(b.v0, d.v0), b.v1 = std::min(b.v1, d.v1);
  return b.u0 < b.u1 && b.v0 < b.v1 ? b : d;
}

}  // namespace ab
