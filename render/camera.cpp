#include "render/camera.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace ab {

CameraView makeCameraView(const CameraSpec& camera, const glm::dvec3& center, double sphereRadius, int width,
                          int height) {
  CameraView view;
  view.width = width;
  view.height = height;
  const double radius = std::max(sphereRadius, 1e-9);
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const double fovY = glm::radians(camera.fov);
  glm::dvec3 eye = camera.eye, target = camera.target, up = camera.up;
  if (camera.autoFrame) {
    const double az = glm::radians(camera.azimuth), el = glm::radians(camera.elevation);
    const glm::dvec3 dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    // The sphere fits when its tangent cone fits the narrower of the two fields of view.
    const double halfFov = std::min(fovY, 2.0 * std::atan(std::tan(0.5 * fovY) * aspect)) * 0.5;
    const double distance = 1.04 * radius / std::sin(halfFov) / camera.zoom;
    target = center;
    eye = center + distance * dir;
    up = std::abs(dir.z) > 0.999 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0);
  }
  const double distance = glm::length(target - eye);
  const double zNear = std::max(distance - 2.0 * radius, distance * 1e-3);
  const double zFar = distance + 2.0 * radius + glm::length(center - target);
  const glm::dmat4 viewFromWorld = glm::lookAt(eye, target, up);
  const glm::dmat4 clipFromView = glm::perspective(fovY, aspect, zNear, zFar);
  view.clipFromWorld = clipFromView * viewFromWorld;
  view.worldFromClip = glm::inverse(view.clipFromWorld);
  view.eye = eye;
  return view;
}

void pixelRay(const CameraView& view, int x, int y, glm::dvec3& origin, glm::dvec3& direction) {
  const double ndcX = 2.0 * (x + 0.5) / view.width - 1.0;
  const double ndcY = 1.0 - 2.0 * (y + 0.5) / view.height;
  glm::dvec4 n = view.worldFromClip * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
  glm::dvec4 f = view.worldFromClip * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
  origin = glm::dvec3(n) / n.w;
  direction = glm::normalize(glm::dvec3(f) / f.w - origin);
}

}  // namespace ab
