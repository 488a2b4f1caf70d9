#pragma once
// Picking: which surface location a pixel of a rendered viewport shows, read from the renderer's float
// data target (face, native (u,v), slot and shown value per pixel), so `pick` and the viewer evaluate
// the exact attributes where the user points. Pixel (0, 0) is the top-left pixel of the viewport.
#include "render/image.h"
#include "render/prepared_scene.h"

#include "geometry/surface_model.h"

#include <optional>

namespace ab {

struct PixelHit {
  // Face index into the model (not the scene's visible-face list) and the interpolated native (u,v),
  // rounded from float and clamped into the face's domain.
  SurfaceLocation location;
  int slot = -1;                // lens attribute slot at the pixel; -1 outside the lenses
  std::optional<double> shown;  // the value the ramp maps (lens or background attribute); none: shaded or NaN
};

// `viewport` must come from rendering `prepared` with readData. Returns nothing for a pixel without
// surface; (x, y) must lie inside the viewport.
std::optional<PixelHit> pickPixel(const PreparedScene& prepared, const SurfaceModel& model,
                                  const RenderResult& viewport, int x, int y);

}  // namespace ab
