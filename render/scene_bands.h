#pragma once
// The continuity bands of a prepared scene: the profiles of the knot lines and shared edges a scene's bands
// draw (geometry/analysis/continuity.h), flattened into the GPU layout's BandLines and samples, and the value
// of a continuity attribute at a profile's sample (which the bands and the ranges read).
#include "geometry/analysis/continuity.h"
#include "render/prepared_scene.h"
#include "render/scene.h"

#include <cstddef>
#include <vector>

namespace ab {

// A measure of geometry/analysis/continuity.h at sample i of `profile`, or the knot line's multiplicity or
// class (NaN on shared edges).
double lineAttributeValue(LineAttribute a, const ContinuityProfile& profile, std::size_t i);

// The profiles the scene's bands draw among the visible faces, in face order; none without bands.
std::vector<ContinuityProfile> bandProfiles(const Scene& scene, const SurfaceModel& visible);

// BandLines and samples of the band attribute for each profile, linked from their faces in `out`.
void flattenBands(const Scene& scene, const std::vector<ContinuityProfile>& profiles, PreparedScene& out);

}  // namespace ab
