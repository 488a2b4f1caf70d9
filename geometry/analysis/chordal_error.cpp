#include "geometry/analysis/chordal_error.h"

#include "base/parallel_for.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace ab {

double measuredChordalError(const SurfaceModel& model, const Tessellation& t, int threads) {
  const std::vector<std::uint32_t>& tri = t.triangles();
  const std::vector<glm::dvec3>& p = t.positions();
  constexpr std::size_t kChunk = 4096;  // triangles per task
  const std::size_t triangles = tri.size() / 3, chunks = (triangles + kChunk - 1) / kChunk;
  std::vector<double> worst(chunks, 0.0);
  // Each chunk writes only its own slot: the same result for any thread count.
  parallelFor(chunks, threads, [&](std::size_t c) {
    static constexpr double kPoints[7][3] = {{1 / 3.0, 1 / 3.0, 1 / 3.0},
                                             {0.5, 0.5, 0},
                                             {0, 0.5, 0.5},
                                             {0.5, 0, 0.5},
                                             {0.6, 0.2, 0.2},
                                             {0.2, 0.6, 0.2},
                                             {0.2, 0.2, 0.6}};
    for (std::size_t k = c * kChunk; k < std::min(triangles, (c + 1) * kChunk); ++k) {
      const std::uint32_t i[3] = {tri[3 * k], tri[3 * k + 1], tri[3 * k + 2]};
      const Surface& s = *model.faces[static_cast<std::size_t>(t.faceIds()[i[0]])].surface;
      for (const auto& w : kPoints) {
        glm::dvec3 q(0.0);
        double u = 0.0, v = 0.0;
        for (int j = 0; j < 3; ++j) {
          q += w[j] * p[i[j]];
          u += w[j] * t.u()[i[j]];
          v += w[j] * t.v()[i[j]];
        }
        const double d = glm::length(s.position(u, v) - q);
        if (std::isfinite(d)) worst[c] = std::max(worst[c], d);
      }
    }
  });
  return worst.empty() ? 0.0 : *std::max_element(worst.begin(), worst.end());
}

}  // namespace ab
