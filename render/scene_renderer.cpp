#include "render/scene_renderer.h"

#include <utility>

#include "render/camera.h"
#include "render/cpu_renderer.h"
#include "render/gl_context.h"
#include "render/gl_renderer.h"
#include "render/legend.h"
#include "render/lens_footprint.h"
#include "render/picking.h"

#include <algorithm>
#include <optional>

namespace ab {

struct SceneRenderer::Impl {
  PreparedScene prepared;
  Backend backend;
  std::optional<GlContext> context;
  std::unique_ptr<ViewportRenderer> renderer;
  std::optional<Font> font;
};

SceneRenderer::SceneRenderer(const Scene& scene, const SurfaceModel& model, Backend backend,
                             const PrepareOptions& options, GlContextOptions gl)
    : SceneRenderer(prepareScene(scene, model, options), backend, gl) {}

SceneRenderer::SceneRenderer(PreparedScene prepared, Backend backend, GlContextOptions gl)
    : SceneRenderer(std::move(prepared), backend, gl, Arrays::Keep) {}

SceneRenderer::SceneRenderer(PreparedScene prepared, Backend backend, GlContextOptions gl, Arrays arrays)
    : impl_(std::make_unique<Impl>()) {
  impl_->prepared = std::move(prepared);
  impl_->backend = backend;
  if (backend == Backend::Gl) {
    impl_->context.emplace(gl);
    auto gpu = std::make_unique<GlRenderer>(*impl_->context);
    if (arrays == Arrays::ReleaseAfterUpload)
      gpu->adoptScene(impl_->prepared);
    else
      gpu->setScene(impl_->prepared);
    impl_->renderer = std::move(gpu);
  } else {
    impl_->renderer = std::make_unique<CpuRenderer>();
    impl_->renderer->setScene(impl_->prepared);
  }
}

SceneRenderer::~SceneRenderer() = default;

const PreparedScene& SceneRenderer::prepared() const { return impl_->prepared; }

std::string SceneRenderer::backendDescription() const {
  return impl_->context ? impl_->context->description() : std::string("cpu (embree)");
}

double SceneRenderer::lensPixels(int width, int height) const { return lensPixels(impl_->prepared, width, height); }

double SceneRenderer::lensPixels(const PreparedScene& p, int width, int height) {
  const int viewportWidth = std::max(width - legendPanelWidth(p.scene, width), 16);
  return typicalLensPixels(
      p, makeCameraView(p.scene.camera, 0.5 * (p.boundsMin + p.boundsMax), p.radius, viewportWidth, height));
}

RenderResult SceneRenderer::renderViewport(int width, int height, double seconds, bool readData) {
  const PreparedScene& p = impl_->prepared;
  const CameraView view = renderCameraView(p, width, height);
  const shared::UniformBlock block = makeUniformBlock(p, width, height, seconds);
  if (impl_->context) impl_->context->makeCurrent();
  return impl_->renderer->render(view, block, readData);
}

Image SceneRenderer::render(int width, int height, double seconds) {
  const int panel = legendPanelWidth(impl_->prepared.scene, width);
  const int viewportWidth = std::max(width - panel, 16);
  RenderResult r = renderViewport(viewportWidth, height, seconds, false);
  if (panel == 0) return std::move(r.color);
  Image image(width, height);
  for (int y = 0; y < height; ++y) std::copy_n(r.color.pixel(0, y), 4 * viewportWidth, image.pixel(0, y));
  if (!impl_->font) impl_->font.emplace();
  drawLegends(image, viewportWidth, width - viewportWidth, impl_->prepared, *impl_->font);
  return image;
}

}  // namespace ab
