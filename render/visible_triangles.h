#pragma once
// Which triangles a picture can show: the outside of the model. Orthographic grids of rays from 14
// directions around the bounding sphere (the 6 axes and the 8 diagonals, 256 x 256 rays each) go through
// the tessellation with Embree; a triangle that some ray hits first is visible. Automatic ranges sample
// only those, so faces hidden inside a part (tubes in a sheath, the inner shell of a hollow part) do not
// set the colours of the ones in view. Independent of the camera and the image size, so `render`, `pick`
// and the viewer resolve the same ranges whatever the view.
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace ab {

// One flag per triangle of `indices` (3 per triangle into `positions`) inside the sphere (`center`,
// `radius`). An empty result means "no ray hit anything" (treat all as visible). With `faceIds` (per
// vertex, Tessellation::faceIds) whole faces are visible: every triangle of a face that some ray hits
// first. Triangle by triangle, the result would depend on how the triangles compare with the ray spacing
// (a fine mesh's small triangles on a fillet are mostly missed between the rays, a coarse mesh's are not),
// and the automatic ranges with it: 11752.stp's H range was +-0.36 with one tessellation and +-7.6 with a
// coarser one.
std::vector<std::uint8_t> visibleTriangles(const std::vector<glm::dvec3>& positions,
                                           const std::vector<std::uint32_t>& indices, const glm::dvec3& center,
                                           double radius, const std::vector<std::int32_t>* faceIds = nullptr);

}  // namespace ab
