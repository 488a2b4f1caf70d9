#pragma once
// Picker: what one pixel of a rendered view shows, without any GL context. An Embree scene (TriangleIndex)
// of exactly the triangles the renderers draw is hit by the camera ray through the pixel centre; the hit's
// barycentric (face, u, v) seeds Newton on S(u,v) = origin + t direction in double precision
// (refineRayHit: inside the face's domain and trims, residual below 1e-12 of the model size); where Newton
// leaves the face the tessellation's hit is kept and `refined` says so. The colour is the shared
// shadeFragment (kernels/attribute_blocks.h, compiled as C++) on the fragment the rasterizer makes
// for that pixel (rasterFragment: its screen-space footprint, interpolated parameters and values), so it
// is what `render` draws there; the shown value is the exact attribute (a field: evaluated from its samples or
// reference) at the refined location. (Shading the refined (u,v) instead moves lens borders and overlay lines by the
// tessellation's parameter error, up to about a pixel: 90-94% of the pixels then matched the PNG on the torus examples,
// against 100%.) Pixel (0, 0) is the top-left pixel of the viewport. Thread-safe queries.
#include "render/camera.h"
#include "render/prepared_scene.h"

#include "geometry/model/surface_model.h"

#include <array>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace ab {

class TriangleIndex;

struct PixelHit {
  // Face index into the model (not the scene's visible-face list) and native (u,v): refined, or when
  // refinement failed the tessellation's barycentric interpolation clamped into the face's domain.
  SurfaceLocation location;
  glm::dvec3 point{0.0};  // S(u,v)
  double rayT = 0.0;      // point = origin + rayT * direction of the pixel's ray (refined points)
  bool refined = false;
  int slot = -1;                      // lens attribute slot at the pixel; -1 outside the lenses
  std::optional<double> shown;        // the value the ramp maps (lens or background attribute); none: shaded or NaN
  std::array<int, 3> color{0, 0, 0};  // RGB 0..255 as the renderers draw this pixel
  // Knot span (i, j): indices of the distinct knot intervals of the face containing (u,v), counted from the
  // domain start; none for faces without knots (subdivision).
  std::optional<std::array<int, 2>> span;
};

class Picker {
 public:
  // Both must outlive the picker; `prepared` must come from `model`.
  Picker(const PreparedScene& prepared, const SurfaceModel& model);
  ~Picker();
  Picker(const Picker&) = delete;
  Picker& operator=(const Picker&) = delete;

  // The pixel (x, y) of a viewport rendered with `view` and `block` (makeCameraView / makeUniformBlock of
  // the same size); nothing for a pixel without surface.
  std::optional<PixelHit> pick(const CameraView& view, const shared::UniformBlock& block, int x, int y) const;
  // With the camera and parameters `render` uses for a viewport of that size at time `seconds`.
  std::optional<PixelHit> pick(int viewportWidth, int viewportHeight, double seconds, int x, int y) const;

  // The visible faces (indices into PreparedScene::faces, increasing, each once) of every triangle the rays
  // of these pixels of `view` pass, up to the 16 layers pick() looks through: what pick() may shade, so a
  // scene prepared step by step (ScenePreparation) needs the exact data of these faces only. Pixels outside
  // the viewport are left out.
  std::vector<int> facesUnder(const CameraView& view, const std::vector<std::pair<int, int>>& pixels) const;

  // Bounding-box diagonal of the drawn triangles (the unit of the refinement tolerance).
  double modelSize() const { return size_; }

 private:
  const PreparedScene& prepared_;
  const SurfaceModel& model_;
  std::unique_ptr<TriangleIndex> triangles_;
  double size_ = 1.0;
};

// The camera of `render` for a viewport of that size (the scene's camera framing the prepared bounds).
CameraView renderCameraView(const PreparedScene& prepared, int viewportWidth, int viewportHeight);

}  // namespace ab
