// One interactive edit of the viewer, end to end: a 20 x 20 bicubic surface (17 x 17 knot spans) gets a
// control point moved, the scene is prepared again (tessellation, attributes K H su sv, automatic ranges),
// uploaded to the GL renderer and one 900 x 800 frame is drawn in exact mode and read back: what the
// viewer does for each mouse move of a drag (app/viewer/edit_session.cpp). keep_grid: the tessellation
// reuses its grid (the viewer's point and weight edits); new_grid: it plans a new one (knot edits).
// EGL headless (llvmpipe here).
// No OCCT peer: OpenCASCADE has no counterpart of the attribute pipeline.
#include "benchmarks/bench_common.h"
#include "geometry/nurbs/nurbs_edit.h"
#include "render/camera.h"
#include "render/default_scene.h"
#include "render/gl_context.h"
#include "render/gl_renderer.h"
#include "render/prepared_scene.h"
#include "tests/geometry/test_surfaces.h"

#include <memory>
#include <optional>

namespace ab::bench {
namespace {

void editUpdate(benchmark::State& state, int count, int width, int height, bool keepGrid) {
  std::optional<GlContext> context;
  std::optional<GlRenderer> renderer;
  try {
    context.emplace(GlContextOptions{eglDevicesFirst()});
    renderer.emplace(*context);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    reportMismatch(std::string("edit: no GL backend: ") + e.what());
    return;
  }
  NurbsSurface surface = test::makeRandomSurface(
      20, {.degreeU = 3, .degreeV = 3, .countU = count, .countV = count, .rational = false, .maxMultiplicity = 1});
  const Scene scene = defaultScene("bench.obj");
  SurfaceModel model;
  model.addFace(std::make_shared<NurbsSurface>(surface));
  PrepareOptions first;
  first.keepGrids = true;  // as the viewer prepares
  PreparedScene prepared = prepareScene(scene, model, first);
  const CameraView view =
      makeCameraView(scene.camera, 0.5 * (prepared.boundsMin + prepared.boundsMax), prepared.radius, width, height);
  for (auto _ : state) {
    surface = withControlPointsMoved(surface, {{count / 3, count / 2}}, {0.0, 0.0, 0.01});
    model.faces[0].surface = std::make_shared<NurbsSurface>(surface);
    const std::vector<FaceGrid> grids = prepared.grids;
    PrepareOptions options;
    options.keepGrids = true;
    if (keepGrid) options.grids = &grids;
    prepared = prepareScene(scene, model, options);
    renderer->setScene(prepared);
    RenderResult r = renderer->render(view, makeUniformBlock(prepared, width, height, 0.0));
    benchmark::DoNotOptimize(r.color.rgba.data());
  }
  state.counters["triangles"] = static_cast<double>(prepared.indices.size() / 3);
}

}  // namespace

void registerEditBenchmarks(const BenchConfig& config) {
  const int count = config.smoke ? 4 : 20, w = config.smoke ? 64 : 900, h = config.smoke ? 36 : 800;
  for (bool keep : {true, false})
    benchmark::RegisterBenchmark(
        keep ? "BM_EditUpdate/ours/bicubic20x20/keep_grid" : "BM_EditUpdate/ours/bicubic20x20/new_grid",
        [=](benchmark::State& s) { editUpdate(s, count, w, h, keep); })
        ->Unit(benchmark::kMillisecond);
}

}  // namespace ab::bench
