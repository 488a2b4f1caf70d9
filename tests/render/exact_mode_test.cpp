// Exact vs interpolated on a coarse tessellation of the rational torus: in exact mode the value read back
// from the float target equals the analytic H (geometry's NurbsSurface at the pixel's read-back (u,v)) to
// 1e-5 relative at every covered pixel; in interpolated mode the per-vertex blend misses it by far more.
#include "render_fixtures.h"

#include "render/scene_renderer.h"

#include "geometry/model/attributes.h"
#include "geometry/nurbs/nurbs_surface.h"
#include "io/model_loader.h"
#include "kernels/nurbs_eval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <tuple>
#include <utility>

namespace ab {
namespace {

const char* kScene = R"({
  "surface": "torus.obj",
  "attributes": [{"name": "H", "ramp": "viridis"}],
  "layout": {"cells": [["H"]]},
  "lens": {"size": 1.0},
  "camera": {"auto": true, "azimuth": 20, "elevation": 40},
  "image": {"legend": false}
})";

// Largest relative error of the shown value (slot 0 of face 0) against `value` of geometry's evaluation at
// each covered pixel's read-back (u,v), and how many pixels there were.
std::pair<double, std::size_t> worstPixelError(const RenderResult& r, const SurfaceModel& model,
                                               double (*value)(const GeometricAttributes&)) {
  double worst = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < r.covered.size(); ++k) {
    if (!r.covered[k]) continue;
    const glm::vec4 d = r.data[k];
    EXPECT_EQ(shared::pixelSlot(d), 0) << "every covered pixel shows slot 0";
    EXPECT_EQ(shared::pixelFace(d), 0);
    const double x = value(computeAttributes(model.faces[0].surface->evaluate(d.y, d.z)));
    const double e = std::abs(d.x - x) / std::abs(x);
    worst = std::isnan(e) ? std::numeric_limits<double>::infinity() : std::max(worst, e);
    ++n;
  }
  return {worst, n};
}

// Largest relative error of the shown value against H over all covered pixels, and how many there were.
std::pair<double, std::size_t> maxRelativeError(Backend backend, Evaluation evaluation,
                                                Precision precision = Precision::Auto) {
  Scene scene = parseScene(kScene, test::examplePath("exact_test.scene.json"));
  scene.evaluation = evaluation;
  scene.precision = precision;
  const SurfaceModel model = test::sceneModel(scene);
  PrepareOptions coarse;
  coarse.tolerance = 0.25;  // a few hundred triangles: linear blends are visibly off
  SceneRenderer renderer(scene, model, backend, coarse);
  EXPECT_LT(renderer.prepared().indices.size() / 3, 5000u);
  return worstPixelError(renderer.renderViewport(96, 72, 0.0, true), model,
                         [](const GeometricAttributes& a) { return a.H; });
}

TEST(ExactMode, GlShowsTheAnalyticValue) {
  const auto [exact, n] = maxRelativeError(Backend::Gl, Evaluation::Exact);
  EXPECT_GT(n, 1000u);
  EXPECT_LT(exact, 1e-5);
  const auto [interpolated, m] = maxRelativeError(Backend::Gl, Evaluation::Interpolated);
  EXPECT_GT(m, 1000u);
  EXPECT_GT(interpolated, 1e-3) << "a coarse mesh should make per-vertex values visibly inexact";
}

// The float program of a degree-2 scene whose triangles know their spans reads each triangle's control
// block as flat inputs from the vertex stage (GlRenderer, AB_FLAT_SPAN): the values stay those of the
// float evaluation (docs/gpu-precision.md: H to about 1e-5).
TEST(ExactMode, GlFloatShowsTheAnalyticValue) {
  const auto [exact, n] = maxRelativeError(Backend::Gl, Evaluation::Exact, Precision::Float);
  std::cout << "float exact H: worst relative error " << exact << " over " << n << " pixels\n";
  EXPECT_GT(n, 1000u);
  EXPECT_LT(exact, 1e-4);
}

// A degree-12 B-spline face (tests/data/OCC26138_Torus.igs, OpenCASCADE's test data): the GL program is
// compiled for the scene's degree (AB_MAX_DEGREE 12) and shows |Su| of geometry's evaluation at each pixel.
TEST(ExactMode, GlHighDegreeFaceShowsTheAnalyticValue) {
  Scene scene = parseScene(R"({"surface": "OCC26138_Torus.igs", "attributes": [{"name": "su"}],
    "layout": {"cells": [["su"]]}, "lens": {"size": 1.0}, "camera": {"auto": true}, "image": {"legend": false}})",
                           std::string(AB_TEST_DATA_DIR) + "/degree12.scene.json");
  scene.evaluation = Evaluation::Exact;
  const SurfaceModel model = test::sceneModel(scene);
  ASSERT_EQ(model.faces[0].surface->nurbsData()->surface->degreeU(), 12);
  SceneRenderer renderer(scene, model, Backend::Gl, PrepareOptions{});
  EXPECT_EQ(renderer.prepared().exactFaces, 1);
  const auto [worst, n] = worstPixelError(renderer.renderViewport(96, 72, 0.0, true), model,
                                          [](const GeometricAttributes& a) { return a.su; });
  EXPECT_GT(n, 1000u);
  EXPECT_LT(worst, 1e-5);
}

// The offset tube (tests/data/bug23171_tube_surf.igs, two offset surfaces of surfaces of revolution): both faces
// are kFaceOffset and every pixel shows geometry's OffsetSurface value at its read-back (face, u, v), in double
// (H) and in float (|Su|, which the precision table takes in float) on the GL program and on the CPU renderer.
TEST(ExactMode, OffsetTubeIsExactPerPixel) {
  struct Case {
    Backend backend;
    const char* attribute;
    bool inFloat;
    double tolerance;
  };
  for (const Case c : {Case{Backend::Gl, "H", false, 1e-5}, Case{Backend::Gl, "su", true, 1e-4},
                       Case{Backend::Cpu, "H", false, 1e-5}}) {
    SCOPED_TRACE(c.attribute);
    Scene scene =
        parseScene(std::string(R"({"surface": "bug23171_tube_surf.igs", "attributes": [{"name": ")") + c.attribute +
                       R"("}], "layout": {"cells": [[")" + c.attribute +
                       R"("]]}, "lens": {"size": 1.0}, "camera": {"auto": true}, "image": {"legend": false}})",
                   std::string(AB_TEST_DATA_DIR) + "/tube.scene.json");
    scene.evaluation = Evaluation::Exact;
    const SurfaceModel model = test::sceneModel(scene);
    SceneRenderer renderer(scene, model, c.backend, PrepareOptions{});
    const PreparedScene& p = renderer.prepared();
    ASSERT_EQ(p.faces.size(), 2u);
    EXPECT_EQ(p.exactFaces, 2);
    for (const shared::FaceParams& f : p.faces) EXPECT_EQ(f.kind, shared::kFaceOffset);
    if (c.backend == Backend::Gl) {
      EXPECT_EQ(p.exactInFloat, c.inFloat);
    }
    const Attribute a = *attributeFromName(c.attribute);
    const RenderResult r = renderer.renderViewport(96, 72, 0.0, true);
    double worst = 0.0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < r.covered.size(); ++k) {
      if (!r.covered[k]) continue;
      const glm::vec4 d = r.data[k];
      const auto face = static_cast<std::size_t>(shared::pixelFace(d));
      const double x = computeAttributes(model.faces[face].surface->evaluate(d.y, d.z)).value(a);
      const double e = std::abs(d.x - x) / std::abs(x);
      worst = std::isnan(e) ? std::numeric_limits<double>::infinity() : std::max(worst, e);
      ++n;
    }
    EXPECT_GT(n, 300u);  // a thin tube: about 460 of the 96 x 72 pixels
    EXPECT_LT(worst, c.tolerance);
  }
}

TEST(ExactMode, CpuShowsTheAnalyticValue) {
  const auto [exact, n] = maxRelativeError(Backend::Cpu, Evaluation::Exact);
  EXPECT_GT(n, 1000u);
  EXPECT_LT(exact, 1e-5);
  const auto [interpolated, m] = maxRelativeError(Backend::Cpu, Evaluation::Interpolated);
  EXPECT_GT(interpolated, 1e-3);
}

}  // namespace
}  // namespace ab

namespace ab {
namespace {

// Catmull-Clark: regular limit patches are bicubic polynomials, which exact mode evaluates per pixel as
// fitted Bezier patches; the read-back value equals OpenSubdiv's limit K at the pixel's (face, s, t).
// Largest |shown K - limit K| over the pixels on fitted (regular) faces, and max |K| there.
struct SubdivError {
  double worst = 0.0, scale = 0.0;
  std::size_t pixels = 0;
  int exactFaces = 0;
};

SubdivError subdivError(Backend backend, Evaluation evaluation) {
  Scene scene = test::exampleScene("quad_mesh_curvature.scene.json");
  scene.evaluation = evaluation;
  scene.lensSize = 1.0;
  scene.attributes.resize(1);  // K only
  scene.cells = {{0}};
  const SurfaceModel model = test::sceneModel(scene);
  PrepareOptions coarse;
  coarse.tolerance = 0.05;
  SceneRenderer renderer(scene, model, backend, coarse);
  SubdivError e;
  for (const auto& f : renderer.prepared().faces)
    e.exactFaces += f.kind == shared::kFaceNurbs;  // a bicubic Bezier patch
  const RenderResult r = renderer.renderViewport(96, 72, 0.0, true);
  for (std::size_t k = 0; k < r.covered.size(); ++k) {
    if (!r.covered[k]) continue;
    const glm::vec4 d = r.data[k];
    const int face = shared::pixelFace(d);
    if (renderer.prepared().faces[face].kind != shared::kFaceNurbs) continue;  // irregular faces stay per-vertex
    const double K = computeAttributes(model.faces[face].surface->evaluate(d.y, d.z)).K;
    e.worst = std::max(e.worst, std::abs(d.x - K));
    e.scale = std::max(e.scale, std::abs(K));
    ++e.pixels;
  }
  return e;
}

// Catmull-Clark: regular limit patches are bicubic polynomials, which exact mode evaluates per pixel as
// fitted Bezier patches; the read-back value equals OpenSubdiv's limit K at the pixel's (face, s, t).
TEST(ExactMode, SubdivisionLimitCurvatureMatchesOpenSubdiv) {
  for (Backend backend : {Backend::Gl, Backend::Cpu}) {
    const SubdivError exact = subdivError(backend, Evaluation::Exact);
    std::cout << "[ info ] " << exact.exactFaces << " faces evaluated per pixel, max |K| error " << exact.worst
              << " (max |K| " << exact.scale << ")\n";
    EXPECT_GT(exact.exactFaces, 12) << "most faces of the 5 x 5 grid mesh are regular";
    EXPECT_GT(exact.pixels, 1000u);
    EXPECT_LT(exact.worst, 1e-5 * exact.scale) << "backend " << static_cast<int>(backend);
    const SubdivError interpolated = subdivError(backend, Evaluation::Interpolated);
    EXPECT_GT(interpolated.worst, 1e-3 * interpolated.scale) << "per-vertex values on a coarse mesh are visibly off";
  }
}

// The fragment stage evaluates each triangle's NURBS in the knot spans PreparedScene::triangleSpans gives it
// (no per-pixel search). On every face type of exact mode (NURBS with several spans, fitted Bezier patches
// of Catmull-Clark quads, B-rep CAD faces meshed through CGAL with knot lines as constraints, half-angle
// maps included) every triangle has its spans, and they are the right ones: at the triangle's centroid the
// evaluation in them equals the searched one.
TEST(ExactMode, EveryTriangleKnowsTheKnotSpansItLiesIn) {
  const std::pair<std::string, int> cases[] = {
      {test::examplePath("torus.obj"), 8},
      {test::examplePath("continuity_demo.obj"), 2},
      {test::examplePath("quad_mesh.obj"), 1},
      {std::string(AB_TEST_DATA_DIR) + "/cad_sample.step", 2},
      {std::string(AB_TEST_DATA_DIR) + "/face_recognition_sample_part.stp", 2}};
  for (const auto& [path, minSpans] : cases) {
    const SurfaceModel model = loadModel(path);
    const Scene scene = parseScene(R"({"surface": "x.obj", "attributes": [{"name": "H"}], "image": {"legend": false}})",
                                   test::examplePath("spans.scene.json"));
    const PreparedScene sc = prepareScene(scene, model);
    EXPECT_EQ(sc.trianglesWithoutSpans, 0) << path;
    ASSERT_EQ(sc.triangleSpans.size(), sc.indices.size() / 3) << path;
    const shared::UniformBlock block = makeUniformBlock(sc, 64, 64, 0.0);
    const shared::Context ctx = makeContext(sc, block);
    std::set<std::tuple<int, int, int>> spans;
    std::size_t nurbsTriangles = 0;
    double worst = 0.0;
    for (std::size_t t = 0; t < sc.triangleSpans.size(); ++t) {
      const RenderVertex* v[3] = {&sc.vertices[sc.indices[3 * t]], &sc.vertices[sc.indices[3 * t + 1]],
                                  &sc.vertices[sc.indices[3 * t + 2]]};
      if (sc.faces[v[0]->face].kind != shared::kFaceNurbs) continue;
      ++nurbsTriangles;
      const glm::ivec2 span = sc.triangleSpans[t];
      spans.insert({v[0]->face, span.x, span.y});
      const double u = (double(v[0]->uv.x) + v[1]->uv.x + v[2]->uv.x) / 3.0;
      const double w = (double(v[0]->uv.y) + v[1]->uv.y + v[2]->uv.y) / 3.0;
      shared::SurfaceDerivs given, searched;
      ASSERT_TRUE(shared::evaluateFace(ctx, v[0]->face, u, w, span, given));
      ASSERT_TRUE(shared::evaluateFace(ctx, v[0]->face, u, w, glm::ivec2(-1), searched));
      const double scale = 1.0 + glm::length(searched.p) + glm::length(searched.su) + glm::length(searched.suu);
      for (const auto& [a, b] : {std::pair{given.p, searched.p},
                                 {given.su, searched.su},
                                 {given.sv, searched.sv},
                                 {given.suu, searched.suu},
                                 {given.suv, searched.suv},
                                 {given.svv, searched.svv}})
        worst = std::max(worst, glm::length(a - b) / scale);
    }
    std::cout << path << ": " << nurbsTriangles << " NURBS triangles, " << spans.size()
              << " distinct (face, span) pairs, worst relative difference " << worst << "\n";
    EXPECT_GT(nurbsTriangles, 0u) << path;
    EXPECT_GE(static_cast<int>(spans.size()), minSpans) << path;
    EXPECT_LT(worst, 1e-9) << path;
  }
}

}  // namespace
}  // namespace ab
