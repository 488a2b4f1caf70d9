#include "render/window_context.h"

#include "base/sanitizer.h"
#include "render/gl_api.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>

namespace ab {

namespace {

// GLFW reports errors through a callback; the last one explains a failed call.
thread_local std::string lastGlfwError;

void onGlfwError(int, const char* description) { lastGlfwError = description ? description : "unknown GLFW error"; }

std::string glString(GLenum e) {
  const GLubyte* s = glGetString(e);
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
}

}  // namespace

struct WindowContext::Impl {
  GLFWwindow* window = nullptr;
  GLuint texture = 0, framebuffer = 0;
  int textureWidth = 0, textureHeight = 0;
};

WindowContext::WindowContext(int width, int height, const std::string& title) : impl_(std::make_unique<Impl>()) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) throw WindowError("cannot open a display for the viewer window (" + lastGlfwError + ")");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  impl_->window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!impl_->window) {
    glfwTerminate();
    throw WindowError("cannot create an OpenGL 4.5 core window (" + lastGlfwError + ")");
  }
  glfwMakeContextCurrent(impl_->window);
  glfwSwapInterval(1);
  glCreateTextures(GL_TEXTURE_2D, 1, &impl_->texture);
  glCreateFramebuffers(1, &impl_->framebuffer);
}

WindowContext::~WindowContext() {
  glDeleteFramebuffers(1, &impl_->framebuffer);
  glDeleteTextures(1, &impl_->texture);
  glfwDestroyWindow(impl_->window);
#ifndef AB_ADDRESS_SANITIZER
  glfwTerminate();
#else
  // glfwTerminate unloads libGL and the X extension libraries GLFW opened; their one-time allocations
  // would then be reported as leaks of an unknown module that no suppression can name. The process
  // ends right after the viewer closes, so under the sanitizer the libraries stay loaded.
#endif
}

GLFWwindow* WindowContext::handle() const { return impl_->window; }
bool WindowContext::shouldClose() const { return glfwWindowShouldClose(impl_->window); }
void WindowContext::requestClose() { glfwSetWindowShouldClose(impl_->window, GLFW_TRUE); }
void WindowContext::framebufferSize(int& width, int& height) const {
  glfwGetFramebufferSize(impl_->window, &width, &height);
}

double WindowContext::pixelScale() const {
  int fw = 0, fh = 0, ww = 0, wh = 0;
  glfwGetFramebufferSize(impl_->window, &fw, &fh);
  glfwGetWindowSize(impl_->window, &ww, &wh);
  return ww > 0 ? static_cast<double>(fw) / ww : 1.0;
}

void WindowContext::drawImage(const Image& image, int left) {
  Impl& m = *impl_;
  if (image.width != m.textureWidth || image.height != m.textureHeight) {
    // Texture storage is immutable: a new size needs a new texture.
    glDeleteTextures(1, &m.texture);
    glCreateTextures(GL_TEXTURE_2D, 1, &m.texture);
    glTextureStorage2D(m.texture, 1, GL_RGBA8, image.width, image.height);
    glNamedFramebufferTexture(m.framebuffer, GL_COLOR_ATTACHMENT0, m.texture, 0);
    m.textureWidth = image.width;
    m.textureHeight = image.height;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(m.texture, 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  int w = 0, h = 0;
  framebufferSize(w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, w, h);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // The image's rows start at the top, the texture's at the bottom: blit with the y range flipped, the
  // image's top row to the window's top.
  glBlitNamedFramebuffer(m.framebuffer, 0, 0, 0, image.width, image.height, left, h, left + image.width,
                         h - image.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

Image WindowContext::readFramebuffer() const {
  int w = 0, h = 0;
  framebufferSize(w, h);
  Image out(w, h);
  std::vector<std::uint8_t> rows(out.rgba.size());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  for (int y = 0; y < h; ++y)
    std::copy_n(rows.data() + static_cast<std::size_t>(h - 1 - y) * w * 4, 4 * w, out.pixel(0, y));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) out.pixel(x, y)[3] = 255;
  return out;
}

void WindowContext::swapBuffers() { glfwSwapBuffers(impl_->window); }

void WindowContext::pollEvents(bool wait, double timeoutSeconds) {
  if (wait)
    glfwWaitEventsTimeout(timeoutSeconds);
  else
    glfwPollEvents();
}

std::string WindowContext::description() const { return glString(GL_RENDERER) + ", " + glString(GL_VERSION); }

}  // namespace ab
