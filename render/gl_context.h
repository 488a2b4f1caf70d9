#pragma once
// GlContext: a headless OpenGL 4.5 core context on an EGL surfaceless display (Mesa llvmpipe in CI, a GPU
// where one exists); no window system. Creating it throws std::runtime_error naming the failing EGL step,
// so tests fail with a clear message instead of skipping. Rendering goes to framebuffer objects.
#include <memory>
#include <string>

namespace ab {

// Which EGL displays a context tries first. Mesa's surfaceless platform (llvmpipe in CI, Mesa GPU drivers)
// comes first by default; EGL devices are how vendor drivers without surfaceless support (NVIDIA) offer
// headless contexts, so on a machine with both a GPU and llvmpipe `devicesFirst` lets the GPU win. The caller
// decides (the app from AB_EGL_DEVICE, app/cli_values.h); render reads no environment.
struct GlContextOptions {
  bool devicesFirst = false;
};

class GlContext {
 public:
  explicit GlContext(GlContextOptions options = {});
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes the context current on the calling thread.
  void makeCurrent();
  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ab
