#pragma once
// SceneRenderer: a scene bound to its model and a backend, rendering complete pictures (viewport plus
// legend panel) for any time, so crawl animations are frames at t = i / fps. The app and the tests use it;
// it owns the GL context (GL backend) or the Embree scene (CPU backend).
#include "render/gl_context.h"
#include "render/image.h"
#include "render/prepared_scene.h"

#include "geometry/model/surface_model.h"

#include <memory>
#include <string>

namespace ab {

enum class Backend { Gl, Cpu };

class SceneRenderer {
 public:
  // Prepares the scene (tessellation, ranges) and the backend. Throws InputError for scene/model
  // mismatches and std::runtime_error when the backend cannot start (no GL context).
  SceneRenderer(const Scene& scene, const SurfaceModel& model, Backend backend, const PrepareOptions& options = {},
                GlContextOptions gl = {});
  // A scene prepared already (prepareScene): the caller may drop the model before the backend starts (the
  // prepared scene holds the surfaces it evaluates per pixel), so a million-face model and the backend's copies
  // of the buffers are not in memory at once.
  SceneRenderer(PreparedScene prepared, Backend backend, GlContextOptions gl = {});
  // The same; with Backend::Gl and `release` the prepared scene's GPU arrays are emptied as they are uploaded
  // (GlRenderer::adoptScene), so prepared() keeps only the scene, ranges and legends' data and lensPixels() is
  // NaN: for a caller that renders frames and reads nothing else (the render command).
  enum class Arrays { Keep, ReleaseAfterUpload };
  SceneRenderer(PreparedScene prepared, Backend backend, GlContextOptions gl, Arrays arrays);
  ~SceneRenderer();

  // The whole picture, width x height pixels, legends included when the scene asks for them.
  Image render(int width, int height, double seconds = 0.0);
  // The viewport only (no legends), with coverage and, when asked, the float data per pixel.
  RenderResult renderViewport(int width, int height, double seconds = 0.0, bool readData = false);

  const PreparedScene& prepared() const;
  // Typical lens width in pixels in a width x height picture (render/lens_footprint.h); NaN if none visible.
  double lensPixels(int width, int height) const;
  static double lensPixels(const PreparedScene& prepared, int width, int height);
  // "llvmpipe (...), 4.5 (Core Profile) Mesa ..." or "cpu (embree)".
  std::string backendDescription() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ab
