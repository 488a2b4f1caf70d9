#include "render/visible_triangles.h"

#include "base/parallel_for.h"
#include "geometry/analysis/triangle_index.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace ab {

std::vector<std::uint8_t> visibleTriangles(const std::vector<glm::dvec3>& positions,
                                           const std::vector<std::uint32_t>& indices, const glm::dvec3& center,
                                           double radius, const std::vector<std::int32_t>* faceIds) {
  const std::size_t nt = indices.size() / 3;
  if (nt == 0) return {};
  std::optional<TriangleIndex> built;
  try {
    built.emplace(positions, indices, TriangleIndex::RaysOnly{});
  } catch (const std::runtime_error&) {
    return {};  // no Embree device: no visibility information (callers then count every triangle)
  }
  const TriangleIndex& index = *built;

  constexpr int kRays = 256;
  std::vector<glm::dvec3> directions;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) {
      glm::dvec3 d(0.0);
      d[axis] = sign;
      directions.push_back(d);
    }
  for (double x : {-1.0, 1.0})
    for (double y : {-1.0, 1.0})
      for (double z : {-1.0, 1.0}) directions.push_back(glm::normalize(glm::dvec3(x, y, z)));
  const double r = 1.01 * std::max(radius, 1e-300);
  std::vector<std::atomic<std::uint8_t>> hit(nt);
  std::atomic<bool> any{false};
  parallelFor(directions.size() * kRays, 0, [&](std::size_t job) {
    const glm::dvec3 d = directions[job / kRays];
    const int row = static_cast<int>(job % kRays);
    const glm::dvec3 e1 =
        glm::normalize(glm::cross(d, std::abs(d.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0)));
    const glm::dvec3 e2 = glm::cross(d, e1);
    for (int col = 0; col < kRays; ++col) {
      const double x = r * (2.0 * (col + 0.5) / kRays - 1.0), y = r * (2.0 * (row + 0.5) / kRays - 1.0);
      const glm::dvec3 origin = center + x * e1 + y * e2 - 2.0 * r * d;
      const std::optional<TriangleRayHit> h = index.intersect(origin, d);
      if (!h) continue;
      hit[h->triangle].store(1, std::memory_order_relaxed);
      any.store(true, std::memory_order_relaxed);
    }
  });
  if (!any) return {};
  std::vector<std::uint8_t> out(nt);
  for (std::size_t i = 0; i < nt; ++i) out[i] = hit[i].load(std::memory_order_relaxed);
  if (faceIds) {
    auto faceOf = [&](std::size_t t) { return static_cast<std::size_t>((*faceIds)[indices[3 * t]]); };
    std::vector<std::uint8_t> faceHit;
    for (std::size_t i = 0; i < nt; ++i) {
      if (faceOf(i) >= faceHit.size()) faceHit.resize(faceOf(i) + 1, 0);
      faceHit[faceOf(i)] |= out[i];
    }
    for (std::size_t i = 0; i < nt; ++i) out[i] = faceHit[faceOf(i)];
  }
  return out;
}

}  // namespace ab
