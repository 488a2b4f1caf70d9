#include "render/gl_framebuffer.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>

namespace ab {

GlFramebuffer::GlFramebuffer(int width, int height, bool withData)
    : width_(width), height_(height), withData_(withData) {
  glCreateFramebuffers(1, &fbo_);
  glCreateRenderbuffers(3, rb_);
  glNamedRenderbufferStorage(rb_[0], GL_RGBA8, width, height);
  glNamedRenderbufferStorage(rb_[2], GL_DEPTH_COMPONENT24, width, height);
  glNamedFramebufferRenderbuffer(fbo_, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_[0]);
  glNamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb_[2]);
  if (withData) {
    glNamedRenderbufferStorage(rb_[1], GL_RGBA32F, width, height);
    glNamedFramebufferRenderbuffer(fbo_, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, rb_[1]);
  }
  // Without the data target, fragment output 1 goes nowhere (GL_NONE) and costs no per-pixel write.
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, static_cast<GLenum>(withData ? GL_COLOR_ATTACHMENT1 : GL_NONE)};
  glNamedFramebufferDrawBuffers(fbo_, 2, buffers);
  if (glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL framebuffer incomplete");
}

GlFramebuffer::~GlFramebuffer() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(3, rb_);
}

void GlFramebuffer::bindAndClear() {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
  const float white[] = {1.0f, 1.0f, 1.0f, 0.0f}, noData[] = {0.0f, 0.0f, 0.0f, -2.0f};
  glClearNamedFramebufferfv(fbo_, GL_COLOR, 0, white);
  if (withData_) glClearNamedFramebufferfv(fbo_, GL_COLOR, 1, noData);
  const float one = 1.0f;
  glClearNamedFramebufferfv(fbo_, GL_DEPTH, 0, &one);
}

RenderResult GlFramebuffer::readBack() {
  const std::size_t w = static_cast<std::size_t>(width_), h = static_cast<std::size_t>(height_);
  RenderResult out;
  out.color.width = width_;
  out.color.height = height_;
  out.color.rgba.resize(w * h * 4);
  out.covered.resize(w * h);
  colorStaging_.resize(w * h);
  glNamedFramebufferReadBuffer(fbo_, GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, colorStaging_.data());
  // GL rows start at the bottom; images start at the top. A pixel is one 32-bit word (R in the low byte
  // on a little-endian host): alpha > 0 is coverage, and the image's alpha is opaque.
  static_assert(std::endian::native == std::endian::little, "RGBA8 pixels are read as little-endian words");
  constexpr std::uint32_t kAlpha = 0xff000000u;
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint32_t* src = colorStaging_.data() + (h - 1 - y) * w;
    std::uint8_t* dst = out.color.rgba.data() + y * w * 4;
    std::uint8_t* cov = out.covered.data() + y * w;
    for (std::size_t x = 0; x < w; ++x) {
      const std::uint32_t p = src[x] | kAlpha;
      cov[x] = (src[x] & kAlpha) != 0 ? 1 : 0;
      std::memcpy(dst + 4 * x, &p, 4);
    }
  }
  if (withData_) {
    dataStaging_.resize(w * h);
    glNamedFramebufferReadBuffer(fbo_, GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, dataStaging_.data());
    out.data.resize(w * h);
    for (std::size_t y = 0; y < h; ++y)
      std::copy_n(dataStaging_.begin() + static_cast<long>((h - 1 - y) * w), w,
                  out.data.begin() + static_cast<long>(y * w));
  }
  return out;
}

}  // namespace ab
