// GL vs CPU: every example scene rendered by the EGL fragment stage and by the Embree reference renderer
// agrees on at least 99% of the covered pixels within 3/255 per channel (silhouette eroded by 1 pixel).
// The two share only the shaded logic (kernels/), not rasterization, interpolation or derivatives.
#include "render_fixtures.h"

#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace ab {
namespace {

class GlVsCpu : public ::testing::TestWithParam<std::string> {};

TEST_P(GlVsCpu, ImagesAgree) {
  LoadedScene example = test::loadExample(GetParam());
  Scene& scene = example.scene;
  const SurfaceModel& model = example.model;
  // Small images keep llvmpipe on 2 cores fast; pixel-space blocks shrink with the image.
  const double shrink = 160.0 / scene.width;
  if (scene.space == TilingSpace::Pixel) scene.blocks *= std::max(shrink, 0.25);
  PrepareOptions options = example.prepareOptions();
  options.maxTriangles = 60'000;
  SceneRenderer gl(scene, model, Backend::Gl, options);
  SceneRenderer cpu(scene, model, Backend::Cpu, options);
  const RenderResult a = gl.renderViewport(160, 120, 0.0);
  const RenderResult b = cpu.renderViewport(160, 120, 0.0);
  const test::ImageAgreement agreement = test::compareImages(a, b, 3);
  EXPECT_GT(agreement.compared, 1000u) << "the surface should cover a good part of the image";
  std::cout << "[ info ] " << GetParam() << ": " << agreement.agreeing << " of " << agreement.compared
            << " compared pixels agree within 3/255 (" << 100.0 * agreement.fraction() << "%)\n";
  EXPECT_GE(agreement.fraction(), 0.99) << agreement.agreeing << " of " << agreement.compared << " pixels agree";
  EXPECT_LE(agreement.coverageMismatch, agreement.compared / 100) << "coverage differs away from the silhouette";
}

INSTANTIATE_TEST_SUITE_P(ExampleScenes, GlVsCpu, ::testing::ValuesIn(test::exampleSceneNames()),
                         test::exampleSceneTestName);

// The comparison can fail: the same scene with the lens array shifted by one cell in the CPU image.
TEST(GlVsCpuControl, ShiftedPhaseDisagrees) {
  Scene scene = test::exampleScene("torus_2x2.scene.json");
  const SurfaceModel model = test::sceneModel(scene);
  SceneRenderer gl(scene, model, Backend::Gl);
  scene.phase.x += 1.0;
  SceneRenderer cpu(scene, model, Backend::Cpu);
  const test::ImageAgreement agreement =
      test::compareImages(gl.renderViewport(160, 120), cpu.renderViewport(160, 120), 3);
  EXPECT_LT(agreement.fraction(), 0.8);
}

// A scene adopted by the GPU backend (SceneRenderer::Arrays::ReleaseAfterUpload, what `render` does) draws
// the picture of a kept one, and its arrays are gone once uploaded.
TEST(GlAdoptedScene, DrawsTheSamePictureAndReleasesTheArrays) {
  LoadedScene example = test::loadExample("torus_2x2.scene.json");
  const PreparedScene prepared = prepareScene(example.scene, example.model, example.prepareOptions());
  ASSERT_FALSE(prepared.vertices.empty());
  ASSERT_FALSE(prepared.controlPoints.empty());
  SceneRenderer kept(prepared, Backend::Gl, {});
  SceneRenderer adopted(prepared, Backend::Gl, {}, SceneRenderer::Arrays::ReleaseAfterUpload);
  const PreparedScene& p = adopted.prepared();
  EXPECT_TRUE(p.vertices.empty() && p.values.empty() && p.indices.empty() && p.faces.empty());
  EXPECT_TRUE(p.controlPoints.empty() && p.knots.empty() && p.triangleSpans.empty());
  EXPECT_FALSE(kept.prepared().vertices.empty());
  const RenderResult a = kept.renderViewport(200, 150), b = adopted.renderViewport(200, 150);
  EXPECT_EQ(a.color.rgba, b.color.rgba);
  EXPECT_EQ(a.covered, b.covered);
  const long covered = std::count(a.covered.begin(), a.covered.end(), std::uint8_t(1));
  EXPECT_GT(covered, 2000) << "the torus should cover part of the picture";
}

TEST(GlContextTest, CreatesAHeadlessContext) {
  // A missing context must fail loudly: GlContext throws with the failing EGL step in the message.
  EXPECT_NO_THROW(test::testContext());
  EXPECT_NE(test::testContext().description().find("4.5"), std::string::npos) << test::testContext().description();
}

}  // namespace
}  // namespace ab
