#include "app/viewer/orbit_camera.h"

#include "render/camera.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace ab {

namespace {

constexpr double kDegreesPerPixel = 0.4;
constexpr double kMaxElevation = 89.0;  // the up vector stays +z

}  // namespace

OrbitCamera OrbitCamera::fromSpec(const CameraSpec& spec, const glm::dvec3& center, double radius, int width,
                                  int height) {
  // makeCameraView knows how far the automatic camera backs off; take its eye.
  const CameraView view = makeCameraView(spec, center, radius, width, height);
  OrbitCamera c;
  c.fov = spec.fov;
  c.target = spec.autoFrame ? center : spec.target;
  const glm::dvec3 offset = view.eye - c.target;
  c.distance = std::max(glm::length(offset), 1e-9);
  c.azimuth = glm::degrees(std::atan2(offset.y, offset.x));
  c.elevation =
      std::clamp(glm::degrees(std::asin(std::clamp(offset.z / c.distance, -1.0, 1.0))), -kMaxElevation, kMaxElevation);
  return c;
}

void OrbitCamera::orbit(double dx, double dy) {
  azimuth -= kDegreesPerPixel * dx;
  elevation = std::clamp(elevation + kDegreesPerPixel * dy, -kMaxElevation, kMaxElevation);
}

void OrbitCamera::pan(double dx, double dy, int viewportHeight) {
  const glm::dvec3 forward = glm::normalize(target - eye());
  const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0.0, 0.0, 1.0)));
  const glm::dvec3 up = glm::cross(right, forward);
  // World units per pixel at the target's depth.
  const double scale = 2.0 * distance * std::tan(0.5 * glm::radians(fov)) / std::max(viewportHeight, 1);
  target += scale * (-dx * right + dy * up);
}

void OrbitCamera::zoom(double steps) { distance *= std::pow(0.9, steps); }

glm::dvec3 OrbitCamera::eye() const {
  const double az = glm::radians(azimuth), el = glm::radians(elevation);
  return target + distance * glm::dvec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

CameraSpec OrbitCamera::spec() const {
  CameraSpec s;
  s.autoFrame = false;
  s.eye = eye();
  s.target = target;
  s.up = glm::dvec3(0.0, 0.0, 1.0);
  s.fov = fov;
  return s;
}

}  // namespace ab
