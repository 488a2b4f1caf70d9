#pragma once
// WindowContext: an on-screen window with an OpenGL 4.5 core context (GLFW on X11; Xvfb with Mesa in CI),
// the interactive counterpart of the headless GlContext. The context is current on the creating thread, so
// GlRenderer() renders into it; drawImage() puts a rendered picture into the window's back buffer and
// readFramebuffer() takes the whole window (UI included) back for screenshots. One window per process.
#include "render/image.h"

#include <memory>
#include <stdexcept>
#include <string>

struct GLFWwindow;

namespace ab {

// No display to open (no $DISPLAY, no X server) or no OpenGL 4.5 core context on it.
class WindowError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class WindowContext {
 public:
  // Throws WindowError with what failed (GLFW's own description included).
  WindowContext(int width, int height, const std::string& title);
  ~WindowContext();
  WindowContext(const WindowContext&) = delete;
  WindowContext& operator=(const WindowContext&) = delete;

  GLFWwindow* handle() const;  // for the UI toolkit's GLFW backend and input callbacks
  bool shouldClose() const;
  void requestClose();
  // Framebuffer size in pixels (may differ from the window size in screen coordinates on HiDPI screens).
  void framebufferSize(int& width, int& height) const;
  // Screen coordinates to framebuffer pixels (cursor positions are in screen coordinates).
  double pixelScale() const;

  // Clears the back buffer and draws `image` (top row first) 1:1 with its top-left corner `left` pixels
  // from the window's top-left corner.
  void drawImage(const Image& image, int left = 0);
  // The back buffer as it is now (call before swapBuffers), top row first.
  Image readFramebuffer() const;
  void swapBuffers();
  // Processes window events; `wait` blocks until one arrives (idle viewer, no animation) or
  // `timeoutSeconds` have passed.
  void pollEvents(bool wait, double timeoutSeconds = 0.25);
  // "llvmpipe (...), 4.5 (Core Profile) Mesa ..."
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ab
