// The GPU measurement suite of scripts/run-gpu.sh (attrblocks_bench --gpu-suite): BM_RenderFrame at
// 1920x1080 and 3840x2160, interpolated and exact in float and double, with a 4 x 4 lens array (every
// geometric attribute at least once) on three surface kinds, each beside the bare fill control at the same
// size: the rational torus (one NURBS face), a Catmull-Clark limit surface with irregular faces (hexagon,
// triangles around a valence-6 vertex, quads: exact mode goes through OpenSubdiv's patch table) and a real
// CAD part (tests/data/as1_pe_203.stp: 160 trimmed planes and cylinders). BM_ViewerFrame is the viewer's
// frame loop headless (EGL, offscreen): app/viewer's PictureRenderer with the camera orbiting or still and
// the lenses crawling (exact scenes in float); no window, no ImGui, no swap. A model that fails to load marks its cases
// skipped with the reason and the run goes on.
#include "app/viewer/viewer_picture.h"
#include "app/viewer/viewer_state.h"
#include "benchmarks/bench_common.h"
#include "benchmarks/render_cases.h"
#include "render/gl_renderer.h"
#include "render/prepared_scene.h"
#include "tests/geometry/test_surfaces.h"

#include "geometry/nurbs/nurbs_surface.h"
#include "io/model_loader.h"

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <utility>

namespace ab::bench {
namespace {

// A hexagonal prism cage: a hexagon below, six quads around, a fan of six triangles on top (its centre
// vertex has valence 6). Catmull-Clark makes none of its faces one regular bicubic patch.
ControlMesh irregularMesh() {
  ControlMesh m;
  for (double z : {-1.0, 1.0})
    for (int i = 0; i < 6; ++i) m.points.emplace_back(std::cos(i * M_PI / 3), std::sin(i * M_PI / 3), z);
  m.points.emplace_back(0.0, 0.0, 1.3);
  m.faceSizes.push_back(6);
  for (int i = 5; i >= 0; --i) m.faceVertices.push_back(i);
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    m.faceSizes.push_back(4);
    m.faceVertices.insert(m.faceVertices.end(), {i, j, 6 + j, 6 + i});
    m.faceSizes.push_back(3);
    m.faceVertices.insert(m.faceVertices.end(), {6 + i, 6 + j, 12});
  }
  return m;
}

// The models of the suite, built or loaded on first use; null with `error` set when loading failed.
struct SuiteModel {
  SuiteModel(std::string n, std::function<SurfaceModel()> f) : name(std::move(n)), make(std::move(f)) {}
  std::string name;
  std::function<SurfaceModel()> make;
  std::unique_ptr<SurfaceModel> model;
  std::string error;
  bool tried = false;

  const SurfaceModel* get() {
    if (!tried) {
      tried = true;
      try {
        model = std::make_unique<SurfaceModel>(make());
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    return model.get();
  }
};

std::vector<SuiteModel>& suiteModels(const BenchConfig& config) {
  static std::vector<SuiteModel> models = [&] {
    std::vector<SuiteModel> m;
    for (auto& [name, make] : gpuSuiteModels(config)) m.emplace_back(name, make);
    return m;
  }();
  return models;
}

}  // namespace

std::vector<std::pair<std::string, std::function<SurfaceModel()>>> gpuSuiteModels(const BenchConfig& config) {
  const std::string cad = config.dataDir + "/as1_pe_203.stp";
  return {{"torus",
           [] {
             SurfaceModel t;
             t.addFace(std::make_shared<NurbsSurface>(test::makeTorus()));
             return t;
           }},
          {"subdiv_irregular", [] { return buildSubdivModel(irregularMesh(), SubdivScheme::Catmark); }},
          {"cad_as1_pe_203", [cad] { return loadModel(cad); }}};
}

namespace {

// The viewer's frame loop without a window: PictureRenderer (app/viewer/viewer_picture.h) draws what the
// state shows, as viewer_app.cpp asks for it each frame. range(0) 1: the camera orbits 2 degrees a frame,
// so the picture is the moving one of the default motion level of detail (interpolated for an exact
// scene); 0: the camera stays and only the lenses crawl, so the exact picture re-shades from the value
// cache. The lenses crawl 1/60 s a frame in both.
void viewerFrame(benchmark::State& state, int width, int height, const SurfaceModel& model) {
  const bool moving = state.range(0) == 1;
  LoadedScene loaded;
  loaded.scene = parseScene(sceneText(4, true, true), "bench.scene.json");
  loaded.scene.crawl = glm::dvec2(0.5, 0.25);
  loaded.model = model;
  const std::unique_ptr<GlContext> context = openContext(state, "viewer frame");
  if (!context) return;
  context->makeCurrent();
  ViewerState viewer(std::move(loaded));
  viewer.crawling = true;
  PictureRenderer pictures(viewer);
  const PictureLayout layout = layoutPicture(viewer.prepared.scene, width, height);
  const Quality quality = moving ? movingQuality(viewer.motionLod, viewer.prepared.scene.evaluation) : Quality::Scene;
  auto frame = [&] {
    if (moving) {
      viewer.camera.orbit(4.0, 0.0);
      viewer.cameraMoved = true;
    }
    viewer.seconds += 1.0 / 60.0;
    return pictures.picture(layout, quality);
  };
  frame();  // compiles the programs (and fills the value cache)
  for (auto _ : state) {
    Image picture = frame();
    benchmark::DoNotOptimize(picture.rgba.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * width * height);
  state.SetLabel(context->description());
}

// Runs `body` with the suite model, or marks the case skipped with the reason it has none.
template <class Body>
void withModel(benchmark::State& state, SuiteModel& m, Body body) {
  if (const SurfaceModel* model = m.get())
    body(*model);
  else
    state.SkipWithError(("cannot load " + m.name + ": " + m.error).c_str());
}

// Order: 1920x1080 frames, the viewer loop, then 3840x2160 (so a run cut short by its time limit on a
// slow rasterizer loses the 4K frames first). The fill control comes first at each size (gpu_report.cpp
// divides by it).
void registerFrames(std::vector<SuiteModel>& models, int w, int h) {
  const std::string size = "/" + std::to_string(w) + "x" + std::to_string(h);
  benchmark::RegisterBenchmark(("BM_RenderFrame/fill" + size).c_str(),
                               [w, h](benchmark::State& s) { fillFrame(s, w, h); })
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  for (SuiteModel& m : models) {
    SuiteModel* mp = &m;
    benchmark::RegisterBenchmark(("BM_RenderFrame/" + m.name + size).c_str(),
                                 [w, h, mp](benchmark::State& s) {
                                   withModel(s, *mp, [&](const SurfaceModel& model) { renderFrame(s, w, h, model); });
                                 })
        ->ArgNames({"exact", "side", "float"})
        ->Args({0, 4, 0})
        ->Args({1, 4, 1})
        ->Args({1, 4, 0})
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace

void registerGpuSuite(const BenchConfig& config) {
  std::vector<SuiteModel>& models = suiteModels(config);
  registerFrames(models, 1920, 1080);
  for (SuiteModel& m : models) {
    SuiteModel* mp = &m;
    benchmark::RegisterBenchmark(("BM_ViewerFrame/" + m.name + "/1920x1080").c_str(),
                                 [mp](benchmark::State& s) {
                                   withModel(s, *mp,
                                             [&](const SurfaceModel& model) { viewerFrame(s, 1920, 1080, model); });
                                 })
        ->ArgNames({"moving"})
        ->Arg(1)
        ->Arg(0)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
  registerFrames(models, 3840, 2160);
}

}  // namespace ab::bench
