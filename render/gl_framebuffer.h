#pragma once
// GlFramebuffer: the offscreen target of GlRenderer (RGBA8 colour, 24-bit depth and, only when a caller
// asks for per-pixel data, an RGBA32F data target), kept between frames of the same size, and the one
// read-back of a frame into a RenderResult. The read-back is as cheap as a bare glReadPixels allows: the
// pixels land in staging buffers kept with the framebuffer (no allocation per frame) and one pass over
// them flips the rows, sets alpha and the coverage mask (benchmarks/render_bench.cpp times it against a
// bare glReadPixels into a preallocated buffer). Private to render/, tests/render and benchmarks (they
// include render/gl_api.h).
#include "render/gl_api.h"
#include "render/image.h"

#include <cstdint>
#include <vector>

namespace ab {

class GlFramebuffer {
 public:
  GlFramebuffer(int width, int height, bool withData);
  ~GlFramebuffer();
  GlFramebuffer(const GlFramebuffer&) = delete;
  GlFramebuffer& operator=(const GlFramebuffer&) = delete;

  bool fits(int width, int height, bool withData) const {
    return width == width_ && height == height_ && withData == withData_;
  }
  // Binds it for drawing, sets the viewport and clears colour (white, alpha 0), data (w = -2: nothing) and
  // depth.
  void bindAndClear();
  // The colour image and coverage (alpha > 0), and the data target when it has one; rows from the top.
  RenderResult readBack();

 private:
  int width_, height_;
  bool withData_;
  GLuint fbo_ = 0, rb_[3] = {0, 0, 0};
  std::vector<std::uint32_t> colorStaging_;  // RGBA8 as read, rows from the bottom, reused per frame
  std::vector<glm::vec4> dataStaging_;
};

}  // namespace ab
