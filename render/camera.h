#pragma once
// CameraView: the view of one frame in double precision: clip-from-world for the GL rasterizer and the
// same matrix's inverse for the CPU renderer's primary rays, so both see identical pixel centres.
#include "render/scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace ab {

struct CameraView {
  glm::dmat4 clipFromWorld{1.0};
  glm::dmat4 worldFromClip{1.0};
  glm::dvec3 eye{0.0};
  int width = 0, height = 0;  // viewport in pixels
};

// Auto cameras look at `center` from (azimuth, elevation) about +z and back off until the sphere of
// `radius` around it fits the field of view; explicit cameras use eye/target/up.
CameraView makeCameraView(const CameraSpec& camera, const glm::dvec3& center, double radius, int width, int height);

// World-space ray through the centre of pixel (x, y), origin at the top-left image corner.
void pixelRay(const CameraView& view, int x, int y, glm::dvec3& origin, glm::dvec3& direction);

}  // namespace ab
