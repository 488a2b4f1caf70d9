#pragma once
// GlRenderer: the Attribute Blocks fragment stage on the GPU (or llvmpipe). Uploads a PreparedScene into
// storage buffers once, then renders frames into an offscreen framebuffer (8-bit colour, plus a float target
// with the shown value, u, v and slot per pixel only when a frame asks for data) and reads them back. The
// fragment program is compiled per combination of frame-constant switches (tiling space, evaluation,
// background, lighting, overlays), so what a frame does not show costs nothing per pixel.
#include "render/gl_context.h"
#include "render/viewport_renderer.h"

#include <memory>

namespace ab {

class GlRenderer final : public ViewportRenderer {
 public:
  // The context must stay current. Programs are compiled by the first frame that needs them; render()
  // throws std::runtime_error on GLSL errors.
  explicit GlRenderer(GlContext& context);
  // Uses the OpenGL 4.5 core context current on the calling thread (e.g. a window's); it must stay current.
  GlRenderer();
  ~GlRenderer();

  void setScene(const PreparedScene& scene) override;
  // The same, and each of the scene's GPU arrays (vertices, values, indices, spans, faces, knots, control
  // points, patches, bands) is emptied right after its upload, so the driver's copy and ours are not in memory
  // at once (a million-face scene: about 0.6 GB less at the peak). Frames still render; what else reads those
  // arrays (CpuRenderer, typicalLensPixels, picking) must have read them before.
  void adoptScene(PreparedScene& scene);
  // Value cache (off by default; the viewer turns it on): an exact-mode frame first writes every slot's
  // value per pixel into float layers (one face evaluation per pixel), and frames that keep the camera, the
  // viewport, the slots' attributes and the highlight settings re-shade from those layers, so changing the
  // lenses (size, phase, crawl), layout, ramps, ranges or overlays costs about an interpolated frame. The
  // pictures are those of uncached frames (tests/render/value_cache_test.cpp). Not used with background
  // "none": a discarded fragment shows the one behind it, whose value the layers do not hold.
  void setValueCache(bool on);
  RenderResult render(const CameraView& view, const shared::UniformBlock& block, bool readData = false) override;
  // The patch faces' points (PreparedScene::patchPoints) are copied in patch order for the fragment stage where
  // the copies take at most this many bytes (one fetch per point), else read through the indices (each point of
  // the patch table once: a 124k-face Loop mesh's copies would take 830 MB). Default 64 MiB; for tests and
  // benchmarks, process-wide, from the next upload on. Returns the previous limit.
  static std::size_t setDirectPatchBytes(std::size_t bytes);

 private:
  void upload(const PreparedScene& scene, PreparedScene* adopted);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ab
