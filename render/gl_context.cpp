#include "render/gl_context.h"

#include "render/gl_api.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace ab {

struct GlContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

namespace {

std::string eglErrorText() {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string("EGL error ") + code;
}

// Initializes `display` and creates an OpenGL 4.5 core context on it without a config or surface;
// returns an empty string on success, else what failed.
std::string tryDisplay(EGLDisplay display, EGLContext& context) {
  if (display == EGL_NO_DISPLAY) return "no display (" + eglErrorText() + ")";
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return "eglInitialize failed (" + eglErrorText() + ")";
  if (!eglBindAPI(EGL_OPENGL_API)) return "eglBindAPI(EGL_OPENGL_API) failed (" + eglErrorText() + ")";
  const EGLint attributes[] = {
      EGL_CONTEXT_MAJOR_VERSION,           4,       EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) return "eglCreateContext (OpenGL 4.5 core, no config) failed (" + eglErrorText() + ")";
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    context = EGL_NO_CONTEXT;
    return "eglMakeCurrent without a surface failed (" + eglErrorText() + ")";
  }
  return {};
}

}  // namespace

// Surfaceless first, then EGL devices, or the other way round (GlContextOptions).
GlContext::GlContext(GlContextOptions options) : impl_(std::make_unique<Impl>()) {
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay)
    throw std::runtime_error("cannot create a headless OpenGL 4.5 context: eglGetPlatformDisplayEXT is not available");
  std::string failures;
  auto trySurfaceless = [&] {
    if (impl_->context != EGL_NO_CONTEXT) return;
    impl_->display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    failures +=
        (failures.empty() ? "" : "; ") + std::string("surfaceless: ") + tryDisplay(impl_->display, impl_->context);
  };
  auto tryDevices = [&] {
    if (impl_->context != EGL_NO_CONTEXT) return;
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (!queryDevices || !queryDevices(8, devices, &count)) return;
    for (EGLint i = 0; i < count && impl_->context == EGL_NO_CONTEXT; ++i) {
      impl_->display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      failures += (failures.empty() ? "" : "; ") + std::string("device ") + std::to_string(i) + ": " +
                  tryDisplay(impl_->display, impl_->context);
    }
  };
  if (options.devicesFirst) {
    tryDevices();
    trySurfaceless();
  } else {
    trySurfaceless();
    tryDevices();
  }
  if (impl_->context == EGL_NO_CONTEXT)
    throw std::runtime_error("cannot create a headless OpenGL 4.5 context (" + failures +
                             "); Mesa's EGL (libegl-mesa0) with surfaceless support is required");
}

GlContext::~GlContext() {
  if (impl_->context != EGL_NO_CONTEXT) {
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(impl_->display, impl_->context);
  }
  // The display stays initialized: other contexts of this process may share it (eglTerminate would kill them).
}

void GlContext::makeCurrent() {
  if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context))
    throw std::runtime_error("eglMakeCurrent failed (" + eglErrorText() + ")");
}

std::string GlContext::description() const {
  auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_RENDERER) + ", " + str(GL_VERSION);
}

}  // namespace ab
