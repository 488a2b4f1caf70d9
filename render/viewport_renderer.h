#pragma once
// ViewportRenderer: what both backends do: take a PreparedScene once, then render frames of it for a
// camera and a parameter block into a RenderResult (colour, coverage, optional float data).
#include "render/camera.h"
#include "render/image.h"
#include "render/prepared_scene.h"

namespace ab {

class ViewportRenderer {
 public:
  virtual ~ViewportRenderer() = default;
  // Uploads or indexes the scene (replacing any previous one); the scene must outlive its use here.
  virtual void setScene(const PreparedScene& scene) = 0;
  // One frame; `readData` also fills RenderResult::data (value, u, v, slot per pixel).
  virtual RenderResult render(const CameraView& view, const shared::UniformBlock& block, bool readData = false) = 0;
};

}  // namespace ab
