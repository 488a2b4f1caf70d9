#pragma once
// The samples behind automatic ranges: what the picture can show. Every triangle of the tessellation
// (so only faces in view and only inside their trims) gives its exact value at its (u,v) centroid, weighted
// by half its area, and its three corners, a sixth each (the vertex values of the tessellation). A
// degenerate vertex (undefined normal: a pole, an apex) has NaN values and drops out; the centroids of the
// triangles around it stay, a third of the way from it.
#include "render/auto_range.h"

#include "geometry/model/surface_model.h"
#include "geometry/tessellation/tessellation.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ab {

inline constexpr std::size_t kMaxRangeCentroids = 400'000;

// Non-geometric attributes (Tessellation::addField) are drawn interpolated from their vertex values, so
// their samples are those values only, a third of each triangle's area per corner.
//
// One sample vector per attribute of `tess` (in its order), then one per field (fieldNames order), holding
// the samples of positive weight only (the ranges skip the others).
// `visible`: one flag per triangle
// (visibleTriangles), empty for all. `maxCentroids` caps the exact evaluations (every k-th triangle then,
// weighted k times). `progress` (may be null) gets a phase "ranges: exact values" counting the centroids evaluated.
std::vector<std::vector<WeightedValue>> rangeSamples(const SurfaceModel& model, const Tessellation& tess,
                                                     const std::vector<std::uint8_t>& visible = {},
                                                     std::size_t maxCentroids = kMaxRangeCentroids,
                                                     Progress* progress = nullptr);

}  // namespace ab
