#pragma once
// OrbitCamera: the viewer's camera as the mouse moves it: a target point, a distance and two angles about
// +z (like the scene's automatic camera), so dragging orbits, the wheel zooms and panning moves the target.
// It starts where the scene's camera is and turns into an explicit eye/target camera for the renderers and
// for saved scenes.
#include "render/scene.h"

#include <glm/vec3.hpp>

namespace ab {

struct OrbitCamera {
  glm::dvec3 target{0.0};
  double distance = 1.0;
  double azimuth = 30.0, elevation = 25.0;  // degrees
  double fov = 35.0;                        // vertical, degrees

  // The camera `spec` frames for a viewport of `width` x `height` around the scene's bounding sphere.
  static OrbitCamera fromSpec(const CameraSpec& spec, const glm::dvec3& center, double radius, int width, int height);

  void orbit(double dxPixels, double dyPixels);
  // Moves the target so the surface follows the cursor in a viewport `viewportHeight` pixels high.
  void pan(double dxPixels, double dyPixels, int viewportHeight);
  // Positive steps move closer (wheel up).
  void zoom(double steps);

  glm::dvec3 eye() const;
  CameraSpec spec() const;  // explicit eye/target/up
};

}  // namespace ab
