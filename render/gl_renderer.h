#pragma once
// GlRenderer: the Attribute Blocks fragment stage on the GPU (or llvmpipe). Uploads a PreparedScene into
// storage buffers once, then renders frames into an offscreen framebuffer (8-bit colour plus a float
// target with the shown value, u, v and slot per pixel) and reads them back.
#include "render/gl_context.h"
#include "render/viewport_renderer.h"

#include <memory>

namespace ab {

class GlRenderer final : public ViewportRenderer {
 public:
  // Compiles the programs; throws std::runtime_error on GLSL errors. The context must stay current.
  explicit GlRenderer(GlContext& context);
  // Uses the OpenGL 4.5 core context current on the calling thread (e.g. a window's); it must stay current.
  GlRenderer();
  ~GlRenderer();

  void setScene(const PreparedScene& scene) override;
  RenderResult render(const CameraView& view, const shared::UniformBlock& block, bool readData = false) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ab
