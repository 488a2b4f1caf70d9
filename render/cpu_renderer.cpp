#include "render/cpu_renderer.h"

#include "render/raster_fragment.h"

#include "base/parallel_for.h"
#include "geometry/analysis/triangle_index.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ab {

struct CpuRenderer::Impl {
  std::unique_ptr<TriangleIndex> triangles;
  const PreparedScene* scene = nullptr;
};

CpuRenderer::CpuRenderer() : impl_(std::make_unique<Impl>()) {}

CpuRenderer::~CpuRenderer() = default;

void CpuRenderer::setScene(const PreparedScene& scene) {
  impl_->scene = &scene;
  impl_->triangles = std::make_unique<TriangleIndex>(renderedPositions(scene), scene.indices);
}

RenderResult CpuRenderer::render(const CameraView& view, const shared::UniformBlock& block, bool readData) {
  Impl& m = *impl_;
  if (!m.scene) throw std::logic_error("CpuRenderer::render without a scene");
  const PreparedScene& sc = *m.scene;
  const int w = view.width, h = view.height;
  RenderResult out;
  out.color = Image(w, h);
  out.covered.assign(static_cast<std::size_t>(w) * h, 0);
  if (readData) out.data.assign(static_cast<std::size_t>(w) * h, glm::vec4(0.0f, 0.0f, 0.0f, -2.0f));
  const shared::Context ctx = makeContext(sc, block);
  parallelFor(static_cast<std::size_t>(h), 0, [&](std::size_t row) {
    const int y = static_cast<int>(row);
    for (int x = 0; x < w; ++x) {
      glm::dvec3 origin, dir;
      pixelRay(view, x, y, origin, dir);
      const std::optional<ShadedHit> shaded = firstShadedHit(sc, ctx, *m.triangles, view, x, y, origin, dir);
      if (!shaded) continue;
      const std::size_t k = static_cast<std::size_t>(y) * w + x;
      out.covered[k] = 1;
      std::uint8_t* px = out.color.pixel(x, y);
      for (int c = 0; c < 3; ++c) px[c] = static_cast<std::uint8_t>(std::lround(shaded->color[c] * 255.0f));
      if (readData)
        out.data[k] = shared::packPixelData(shaded->value, shaded->fragment.uv, shaded->fragment.face, shaded->slot);
    }
  });
  return out;
}

}  // namespace ab
