// Picker against independent checks: on every example scene the refined point of each hit pixel lies on
// that pixel's camera ray (to 1e-9 of the model size) and is S(u,v) of the printed location, the location
// is inside the face's domain and trims (or, on CAD faces meshed through their B-rep edges, within the
// chordal tolerance of the trim loops), and the colour is what the GL renderer drew at that pixel (>= 97%
// of hit pixels within 2/255). A control shows the colour comparison can fail.
#include "render_fixtures.h"

#include "render/picking.h"
#include "render/scene_renderer.h"

#include "geometry/brep/trim_region.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

namespace ab {
namespace {

constexpr int kWidth = 160, kHeight = 120;

struct PickStats {
  int covered = 0, hits = 0, refined = 0, agreeing = 0;
};

PickStats pickEveryPixel(const Scene& scene, const SurfaceModel& model, double phaseShift,
                         const PrepareOptions& options = {}) {
  SceneRenderer gl(scene, model, Backend::Gl, options);
  const RenderResult drawn = gl.renderViewport(kWidth, kHeight, 0.0);
  const PreparedScene& prepared = gl.prepared();
  const Picker picker(prepared, model);
  const CameraView view = renderCameraView(prepared, kWidth, kHeight);
  shared::UniformBlock block = makeUniformBlock(prepared, kWidth, kHeight, 0.0);
  block.params.phaseX += static_cast<float>(phaseShift);
  PickStats s;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * kWidth + x;
      s.covered += drawn.covered[k];
      const std::optional<PixelHit> hit = picker.pick(view, block, x, y);
      if (!hit) continue;
      ++s.hits;
      if (hit->refined) {
        ++s.refined;
        glm::dvec3 origin, dir;
        pixelRay(view, x, y, origin, dir);
        const glm::dvec3 q = hit->point - origin;
        const double offRay = glm::length(q - glm::dot(q, dir) / glm::dot(dir, dir) * dir);
        EXPECT_LE(offRay, 1e-9 * picker.modelSize()) << x << "," << y;
        EXPECT_LE(glm::length(origin + hit->rayT * dir - hit->point), 1e-9 * picker.modelSize());
        const ModelFace& f = model.faces.at(static_cast<std::size_t>(hit->location.face));
        EXPECT_EQ(f.surface->evaluate(hit->location.u, hit->location.v).p, hit->point);
        // Inside the trims, or (a CAD face meshed through its B-rep edges, whose boundary triangles follow the
        // edges' discretisation) within the default chordal tolerance (1e-3 of the size) of the trim loops.
        if (!insideTrimmedRegion(f, hit->location.u, hit->location.v)) {
          EXPECT_FALSE(f.boundary.empty()) << x << "," << y;
          const glm::dvec2 onLoop = closestTrimPoint(f, {hit->location.u, hit->location.v}, {1.0, 1.0});
          EXPECT_LE(glm::length(f.surface->evaluate(onLoop.x, onLoop.y).p - hit->point), 1e-3 * picker.modelSize())
              << x << "," << y;
        }
      }
      if (!drawn.covered[k]) continue;
      const std::uint8_t* px = drawn.color.pixel(x, y);
      bool same = true;
      for (int c = 0; c < 3; ++c) same = same && std::abs(hit->color[c] - static_cast<int>(px[c])) <= 2;
      s.agreeing += same ? 1 : 0;
    }
  return s;
}

class PickerOnExamples : public ::testing::TestWithParam<std::string> {};

TEST_P(PickerOnExamples, RefinedOnTheRayAndColouredAsRendered) {
  LoadedScene example = test::loadExample(GetParam());
  Scene& scene = example.scene;
  const SurfaceModel& model = example.model;
  if (scene.space == TilingSpace::Pixel) scene.blocks *= std::max(double(kWidth) / scene.width, 0.25);
  const PickStats s = pickEveryPixel(scene, model, 0.0, example.prepareOptions());
  std::cout << "[ info ] " << GetParam() << ": " << s.hits << " hits (" << s.covered << " covered), " << s.refined
            << " refined, " << s.agreeing << " colours within 2/255\n";
  EXPECT_GT(s.hits, 1000);
  EXPECT_LE(std::abs(s.hits - s.covered), s.covered / 100) << "the picker sees the pixels the renderer drew";
  EXPECT_GE(s.refined, 0.99 * s.hits);
  EXPECT_GE(s.agreeing, 0.97 * s.hits);
}

INSTANTIATE_TEST_SUITE_P(ExampleScenes, PickerOnExamples, ::testing::ValuesIn(test::exampleSceneNames()),
                         test::exampleSceneTestName);

TEST(PickerControl, ShiftedLensesDisagree) {
  const Scene scene = test::exampleScene("torus_2x2.scene.json");
  const PickStats s = pickEveryPixel(scene, test::sceneModel(scene), 1.0);
  EXPECT_LT(s.agreeing, 0.8 * s.hits);
}

}  // namespace
}  // namespace ab
