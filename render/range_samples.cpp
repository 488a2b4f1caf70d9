#include "render/range_samples.h"

#include "base/progress.h"

#include "geometry/model/attribute_sampler.h"
#include "geometry/model/attributes.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <span>

namespace ab {

std::vector<std::vector<WeightedValue>> rangeSamples(const SurfaceModel& model, const Tessellation& tess,
                                                     const std::vector<std::uint8_t>& visible, std::size_t maxCentroids,
                                                     Progress* progress) {
  const std::vector<std::uint32_t>& tri = tess.triangles();
  const std::vector<glm::dvec3>& p = tess.positions();
  const std::size_t nt = tri.size() / 3, nv = tess.vertexCount();
  const std::size_t na = tess.attributes().size(), nf = tess.fieldNames().size();
  std::vector<double> area(nt, 0.0), vertexWeight(nv, 0.0);
  for (std::size_t t = 0; t < nt; ++t) {
    const std::uint32_t a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
    if (!visible.empty() && !visible[t]) continue;
    area[t] = 0.5 * glm::length(glm::cross(p[b] - p[a], p[c] - p[a]));
    if (!std::isfinite(area[t])) area[t] = 0.0;
    for (std::uint32_t i : {a, b, c}) vertexWeight[i] += area[t] / 6.0;
  }
  const std::size_t stride = std::max<std::size_t>(1, (nt + maxCentroids - 1) / std::max<std::size_t>(maxCentroids, 1));
  const std::size_t nc = (nt + stride - 1) / stride;
  // Only samples of positive weight count (auto_range.h), so the others are left out: the vertices of the
  // faces out of view of a million-face mesh would double the samples' memory.
  std::vector<std::uint32_t> kept;
  for (std::size_t i = 0; i < nv; ++i)
    if (vertexWeight[i] > 0.0) kept.push_back(static_cast<std::uint32_t>(i));
  // Centroids in (u,v) of the sampled triangles with area, evaluated in bulk (geometry/model/attribute_sampler.h).
  const std::vector<double>& u = tess.u();
  const std::vector<double>& v = tess.v();
  std::vector<SurfaceLocation> where;
  std::vector<std::size_t> triangle;  // the triangle of each location
  for (std::size_t k = 0; na > 0 && k < nc; ++k) {
    const std::size_t t = k * stride;
    if (!(area[t] > 0.0)) continue;
    const std::uint32_t a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
    where.push_back({tess.faceIds()[a], (u[a] + u[b] + u[c]) / 3.0, (v[a] + v[b] + v[c]) / 3.0});
    triangle.push_back(t);
  }
  std::vector<std::vector<WeightedValue>> out(na + nf);
  for (std::size_t s = 0; s < na + nf; ++s) {
    const bool field = s >= na;
    const std::vector<float>& values = field ? tess.fieldValues(s - na) : tess.attributeValues(s);
    std::vector<WeightedValue>& o = out[s];
    o.reserve(kept.size() + (field ? 0 : where.size()));
    for (std::uint32_t i : kept) o.push_back({values[i], (field ? 2.0 : 1.0) * vertexWeight[i]});
    if (!field) o.resize(kept.size() + where.size());
  }
  if (where.empty()) return out;
  const ProgressPhase phase(progress, "ranges: exact values", where.size());
  evaluateAttributes(model, where, 0, [&](std::size_t first, std::span<const GeometricAttributes> block) {
    phase.tick(block.size());
    for (std::size_t j = 0; j < block.size(); ++j) {
      // The triangles skipped by the stride are represented by this one: its area times the stride, which
      // keeps the centroids' share of the total weight at one half.
      const double w = 0.5 * area[triangle[first + j]] * static_cast<double>(stride);
      for (std::size_t s = 0; s < na; ++s)
        out[s][kept.size() + first + j] = {block[j].value(tess.attributes()[s], tess.attributeParams(s)), w};
    }
  });
  return out;
}

}  // namespace ab
