// Headless frames (EGL surfaceless; Mesa llvmpipe here, a GPU where one is present) of the rational torus
// with a kr x kr lens array in parameter space: exact mode (the fragment stage evaluates the attribute from
// the control points) and interpolated mode (per-vertex values), for 1, 4, 9 (the 3 x 3 array) and 16
// lens cells, exact in float and in double. There are ten geometric attributes, so 16 cells show each at least once and
// six twice. Only the viewport is timed (no legends), including the read-back of the colour image. No OCCT peer; the
// control BM_RenderFrame/fill is a bare frame on the same kind of EGL context: glClear, two full-screen
// triangles with 16 interpolated varyings, glReadPixels into a preallocated buffer. So frame/fill is the
// cost of our fragment stage and of turning the pixels into an image over the rasterizer's fill rate and
// the transfer, measured side by side.
#include "benchmarks/bench_common.h"
#include "benchmarks/render_cases.h"
#include "render/auto_range.h"
#include "render/gl_context.h"
#include "render/gl_framebuffer.h"
#include "render/gl_program.h"
#include "render/gl_renderer.h"
#include "render/picking.h"
#include "render/prepared_scene.h"
#include "render/scene_renderer.h"
#include "tests/geometry/test_surfaces.h"

#include <algorithm>
#include <memory>
#include <random>
#include <string>
#include <string_view>

namespace ab::bench {
namespace {

// Process CPU time per frame (llvmpipe's rasterizer threads included): on a shared machine the wall time
// also counts waiting for the cores, this does not.
void reportCpuPerFrame(benchmark::State& state, double cpu0) {
  state.counters["cpu_ms"] =
      1e3 * (processCpuSeconds() - cpu0) / static_cast<double>(std::max<int64_t>(state.iterations(), 1));
}

}  // namespace

std::unique_ptr<GlContext> openContext(benchmark::State& state, const char* what) {
  try {
    return std::make_unique<GlContext>(GlContextOptions{eglDevicesFirst()});
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    reportMismatch(std::string(what) + ": no GL context: " + e.what());
    return nullptr;
  }
}

std::string sceneText(int side, bool exact, bool inFloat) {
  const int cells = side * side, distinct = std::min(cells, kAttributeCount);
  std::string attrs, rows;
  for (int k = 0; k < distinct; ++k)
    attrs += std::string(k ? "," : "") + "{\"name\": \"" + std::string(attributeName(kAllAttributes[k])) + "\"}";
  for (int r = 0; r < side; ++r) {
    rows += r ? ",[" : "[";
    for (int c = 0; c < side; ++c)
      rows += std::string(c ? "," : "") + "\"" + std::string(attributeName(kAllAttributes[(r * side + c) % distinct])) +
              "\"";
    rows += "]";
  }
  return "{\"surface\": \"torus.obj\", \"attributes\": [" + attrs + "], \"layout\": {\"cells\": [" + rows +
         "]}, \"evaluation\": \"" + (exact ? "exact" : "interpolated") + "\", \"precision\": \"" +
         (inFloat ? "float" : "double") + "\", \"image\": {\"legend\": false}}";
}

void renderFrame(benchmark::State& state, int width, int height, const SurfaceModel& model) {
  const bool exact = state.range(0) == 1;
  const int side = static_cast<int>(state.range(1));
  const bool inFloat = state.range(2) == 1;
  Scene scene = parseScene(sceneText(side, exact, inFloat), "bench.scene.json");
  scene.evaluation = exact ? Evaluation::Exact : Evaluation::Interpolated;
  std::unique_ptr<SceneRenderer> renderer;
  try {
    renderer = std::make_unique<SceneRenderer>(scene, model, Backend::Gl, PrepareOptions{},
                                               GlContextOptions{eglDevicesFirst()});
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    reportMismatch(std::string("render: no GL backend: ") + e.what());
    return;
  }
  renderer->renderViewport(width, height);  // llvmpipe compiles the shaders at the first draw
  const double cpu0 = processCpuSeconds();
  for (auto _ : state) {
    RenderResult r = renderer->renderViewport(width, height);
    benchmark::DoNotOptimize(r.color.rgba.data());
  }
  reportCpuPerFrame(state, cpu0);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * width * height);  // pixels
  state.counters["attrs"] = side * side;
  state.SetLabel(renderer->backendDescription());
}

namespace {

// The viewer's crawling frame: the same scenes with GlRenderer's value cache on, the camera fixed and the
// lenses moving every frame (0.05 s of crawl per frame), so each timed frame shades from the cached values
// that one values pass (in the warm-up frame) wrote.
void cachedFrame(benchmark::State& state, int width, int height, const SurfaceModel& model) {
  const int side = static_cast<int>(state.range(1));
  const bool inFloat = state.range(2) == 1;
  Scene scene = parseScene(sceneText(side, true, inFloat), "bench.scene.json");
  scene.crawl = glm::dvec2(0.5, 0.25);
  const std::unique_ptr<GlContext> context = openContext(state, "render cached");
  if (!context) return;
  const PreparedScene prepared = prepareScene(scene, model);
  GlRenderer renderer(*context);
  renderer.setValueCache(true);
  renderer.setScene(prepared);
  const CameraView view = renderCameraView(prepared, width, height);
  double seconds = 0.0;
  renderer.render(view, makeUniformBlock(prepared, width, height, seconds));  // compiles, fills the cache
  const double cpu0 = processCpuSeconds();
  for (auto _ : state) {
    seconds += 0.05;
    RenderResult r = renderer.render(view, makeUniformBlock(prepared, width, height, seconds));
    benchmark::DoNotOptimize(r.color.rgba.data());
  }
  reportCpuPerFrame(state, cpu0);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * width * height);
  state.counters["attrs"] = side * side;
  state.SetLabel(context->description());
}

constexpr std::string_view kFillVert = R"(
out vec4 vA; out vec4 vB; out vec4 vC; out vec4 vD;
void main() {
  // Two triangles over the whole viewport; 16 varyings that change across the screen.
  const vec2 corners[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
  vec2 p = corners[gl_VertexID];
  vA = vec4(p, p.yx) * 0.5 + 0.5; vB = vA.wzyx; vC = vA * vA; vD = vB * 0.25;
  gl_Position = vec4(p, 0.5, 1.0);
})";
constexpr std::string_view kFillFrag = R"(
in vec4 vA; in vec4 vB; in vec4 vC; in vec4 vD;
layout(location = 0) out vec4 outColor;
void main() { outColor = vec4(clamp(0.25 * (vA.xyz + vB.xyz + vC.xyz + vD.xyz), 0.0, 1.0), 1.0); }
)";

}  // namespace

void fillFrame(benchmark::State& state, int width, int height) {
  const std::unique_ptr<GlContext> context = openContext(state, "render fill");
  if (!context) return;
  context->makeCurrent();
  GlProgram program({{GL_VERTEX_SHADER, kFillVert}, {GL_FRAGMENT_SHADER, kFillFrag}});
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  // The renderer's kind of target (RGBA8 and depth), but none of its read-back: glReadPixels straight into
  // a buffer allocated once (GL_COLOR_ATTACHMENT0 is a framebuffer object's default read buffer).
  GlFramebuffer target(width, height, false);
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * height * 4);
  auto frame = [&] {
    target.bindAndClear();
    glEnable(GL_DEPTH_TEST);
    glUseProgram(program.id());
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  };
  frame();  // compiles the shaders
  const double cpu0 = processCpuSeconds();
  for (auto _ : state) {
    frame();
    benchmark::DoNotOptimize(pixels.data());
  }
  reportCpuPerFrame(state, cpu0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteVertexArrays(1, &vao);
  if (glGetError() != GL_NO_ERROR) state.SkipWithError("OpenGL error in the fill control");
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * width * height);
  state.SetLabel(context->description());
}

namespace {

// The automatic range (area-weighted 2nd-98th percentiles, render/auto_range.h) of n samples: heavy-tailed
// values (a pole's curvature) with random area weights, as prepareScene resolves it per attribute.
void autoRange(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<WeightedValue> samples(n);
  for (WeightedValue& x : samples) x = {std::tan(3.1 * (unit(rng) - 0.5)), unit(rng) + 1e-3};
  AttributeSpec spec;
  spec.name = "H";
  spec.attribute = Attribute::H;
  spec.diverging = true;
  for (auto _ : state) {
    const ResolvedRange r = resolveAttributeRange(spec, samples, 1e-9, "bench.scene.json");
    benchmark::DoNotOptimize(r.hi);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(n));
}

constexpr int kBenchDegrees[] = {3, 7, 11, 25};

}  // namespace

void registerRenderBenchmarks(const BenchConfig& config) {
  benchmark::RegisterBenchmark("BM_AutoRange/ours", autoRange)
      ->Arg(config.smoke ? 1000 : 1'000'000)
      ->ArgNames({"samples"})
      ->Unit(benchmark::kMillisecond);
  const int w = config.smoke ? 64 : 1920, h = config.smoke ? 36 : 1080;
  static const SurfaceModel torus = [] {
    SurfaceModel m;
    m.addFace(std::make_shared<NurbsSurface>(test::makeTorus()));
    return m;
  }();
  auto* b =
      benchmark::RegisterBenchmark("BM_RenderFrame/ours", [w, h](benchmark::State& s) { renderFrame(s, w, h, torus); });
  b->ArgNames({"exact", "side", "float"})->UseRealTime()->Unit(benchmark::kMillisecond);
  for (int side : {1, 2, 3, 4}) {
    b->Args({0, side, 0});
    b->Args({1, side, 1});  // exact in float: what "precision": "auto" picks for the torus (degree 2)
    b->Args({1, side, 0});  // exact in double
  }
  // Catmull-Clark limit of a cube-sphere cage with 2 x 2 quads per side: every face touches an
  // extraordinary vertex, so exact mode evaluates all 24 through OpenSubdiv's patch table and GLSL patch
  // basis (kernels/patch_eval.h) instead of one Bezier patch per face.
  static const SurfaceModel sphere = buildSubdivModel(cubeSphere(2), SubdivScheme::Catmark);
  auto* p = benchmark::RegisterBenchmark("BM_RenderFrame/subdiv_patches",
                                         [w, h](benchmark::State& s) { renderFrame(s, w, h, sphere); });
  p->ArgNames({"exact", "side", "float"})->UseRealTime()->Unit(benchmark::kMillisecond);
  p->Args({0, 2, 0})->Args({1, 2, 1})->Args({1, 2, 0});
  // Exact frame cost against degree: one Bezier patch of degree d x d (a rational jittered grid, d + 1
  // control points per direction), |Su| over the whole patch in double, the program compiled for degree d.
  static const std::vector<SurfaceModel> patches = [] {
    std::vector<SurfaceModel> v;
    for (int d : kBenchDegrees) {
      test::RandomSurfaceSpec spec;
      spec.degreeU = spec.degreeV = d;
      spec.countU = spec.countV = d + 1;
      SurfaceModel m;
      m.addFace(std::make_shared<NurbsSurface>(test::makeRandomSurface(7, spec)));
      v.push_back(std::move(m));
    }
    return v;
  }();
  for (std::size_t i = 0; i < patches.size(); ++i)
    benchmark::RegisterBenchmark(("BM_RenderFrame/degree" + std::to_string(kBenchDegrees[i])).c_str(),
                                 [w, h, i](benchmark::State& s) { renderFrame(s, w, h, patches[i]); })
        ->ArgNames({"exact", "side", "float"})
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond)
        ->Args({0, 1, 0})
        ->Args({1, 1, 0});
  auto* c = benchmark::RegisterBenchmark("BM_RenderFrame/cached",
                                         [w, h](benchmark::State& s) { cachedFrame(s, w, h, torus); });
  c->ArgNames({"exact", "side", "float"})->UseRealTime()->Unit(benchmark::kMillisecond);
  c->Args({1, 1, 1})->Args({1, 4, 1})->Args({1, 4, 0});
  benchmark::RegisterBenchmark("BM_RenderFrame/fill", [w, h](benchmark::State& s) { fillFrame(s, w, h); })
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
}

}  // namespace ab::bench
