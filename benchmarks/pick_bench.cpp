// Latency of one pick (render/picking.h): camera ray through a pixel centre, Embree hit on the drawn
// triangles, Newton on the exact surface to 1e-12 of the model size, shading with the shared lens/ramp code.
// The rational torus tessellated to about 1M triangles, a 1920 x 1080 view, pixels drawn at random among
// those that show the surface. No GL context. No OCCT peer (OCCT has no equivalent of the lens shading; the
// ray-surface part alone would compare IntCurvesFace_ShapeIntersector, not done here).
//
// BM_PickVsRender (issue 25: `pick` of 3 pixels at most half a render): the default scene of a Catmull-Clark
// cube sphere (cubeSphere(k), 6 k^2 faces; the model built once, not timed), per iteration either
// everything `attrblocks pick` does after loading (pickPixels: the preparation a pick needs, the picker, three
// pixels) or everything `render` does after loading but the PNG file (a SceneRenderer on the GL backend:
// the whole preparation, GL context and upload, one frame with legends), at 960 x 640.
#include "app/pick_record.h"
#include "benchmarks/bench_common.h"
#include "render/default_scene.h"
#include "render/picking.h"
#include "render/scene_renderer.h"
#include "tests/geometry/test_surfaces.h"

#include <algorithm>
#include <map>
#include <memory>
#include <random>

namespace ab::bench {
namespace {

void pick(benchmark::State& state, bool smoke) {
  Scene scene = parseScene(R"({"surface": "torus.obj", "attributes": ["K", "H"], "layout": {"cells": [["K", "H"]]},
                               "evaluation": "exact", "image": {"legend": false}})",
                           "bench.scene.json");
  SurfaceModel model;
  model.addFace(std::make_shared<NurbsSurface>(test::makeTorus()));
  PrepareOptions options;
  options.tolerance = 1e-9;  // the cap decides: about maxTriangles triangles
  options.maxTriangles = smoke ? 20'000 : 1'000'000;
  const PreparedScene prepared = prepareScene(scene, model, options);
  const Picker picker(prepared, model);
  const int w = smoke ? 64 : 1920, h = smoke ? 36 : 1080;
  const CameraView view = renderCameraView(prepared, w, h);
  const shared::UniformBlock block = makeUniformBlock(prepared, w, h, 0.0);
  // Pixels that hit the surface, found once (not timed).
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> px(0, w - 1), py(0, h - 1);
  std::vector<std::pair<int, int>> pixels;
  int refined = 0;
  for (int tries = 0; tries < 100000 && pixels.size() < 4096; ++tries) {
    const int x = px(rng), y = py(rng);
    if (const std::optional<PixelHit> hit = picker.pick(view, block, x, y)) {
      pixels.emplace_back(x, y);
      refined += hit->refined ? 1 : 0;
    }
  }
  if (pixels.empty()) {
    state.SkipWithError("no pixel shows the surface");
    reportMismatch("pick: no pixel shows the surface");
    return;
  }
  if (refined < static_cast<int>(0.99 * static_cast<double>(pixels.size())))
    reportMismatch("pick: only " + std::to_string(refined) + " of " + std::to_string(pixels.size()) + " refined");
  std::size_t i = 0;
  for (auto _ : state) {
    const auto [x, y] = pixels[i++ % pixels.size()];
    std::optional<PixelHit> hit = picker.pick(view, block, x, y);
    benchmark::DoNotOptimize(hit);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["triangles"] = static_cast<double>(prepared.indices.size() / 3);
}

const LoadedScene& subdivSphere(int k) {
  static std::map<int, LoadedScene> scenes;
  auto [it, added] = scenes.try_emplace(k);
  if (added) {
    it->second.model = buildSubdivModel(cubeSphere(k), SubdivScheme::Catmark);
    it->second.scene = defaultScene("sphere.obj", it->second.model);
  }
  return it->second;
}

void pickVsRender(benchmark::State& state, bool pickOnly) {
  const LoadedScene& input = subdivSphere(static_cast<int>(state.range(0)));
  constexpr int kW = 960, kH = 640;
  const std::vector<std::pair<int, int>> pixels = {{kW / 3, kH / 2}, {kW / 3 + 40, kH / 2 - 30}, {kW / 4, kH / 3}};
  int hits = 0;
  for (auto _ : state) {
    if (pickOnly) {
      const std::vector<PickRecord> records = pickPixels(input, kW, kH, pixels);
      hits = static_cast<int>(std::count_if(records.begin(), records.end(), [](const PickRecord& r) { return r.hit; }));
    } else {
      SceneRenderer renderer(input.scene, input.model, Backend::Gl, input.prepareOptions(),
                             GlContextOptions{eglDevicesFirst()});
      const Image image = renderer.render(kW, kH);
      benchmark::DoNotOptimize(image.rgba.data());
    }
  }
  if (pickOnly && hits != static_cast<int>(pixels.size())) reportMismatch("BM_PickVsRender: a pixel missed the sphere");
  state.counters["faces"] = static_cast<double>(input.model.faces.size());
}

}  // namespace

void registerPickBenchmarks(const BenchConfig& config) {
  const bool smoke = config.smoke;
  benchmark::RegisterBenchmark("BM_Pick/ours", [smoke](benchmark::State& s) { pick(s, smoke); })
      ->UseRealTime()
      ->Unit(benchmark::kMicrosecond);
  // The smoke run skips the render: its EGL context alone takes seconds on a busy machine.
  for (bool pickOnly : {true, false}) {
    if (smoke && !pickOnly) continue;
    benchmark::RegisterBenchmark(pickOnly ? "BM_PickVsRender/pick" : "BM_PickVsRender/render",
                                 [pickOnly](benchmark::State& s) { pickVsRender(s, pickOnly); })
        ->Arg(smoke ? 4 : 60)
        ->Iterations(smoke ? 1 : 2)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace ab::bench
