// Ranges against closed forms on the torus (R = 3, r = 1: K = cos(phi) / (R + cos(phi)) in [-1/2, 1/4],
// extremes on knot lines), legend ticks, and the lens a rendered pixel shows against the shared header
// evaluated from the pixel's position (pixel space) or its read-back (u,v) (parameter space).
#include "render_fixtures.h"

#include "kernels/attribute_blocks.h"
#include "render/legend.h"
#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <set>

namespace ab {
namespace {

Scene torusScene(const std::string& attributes) {
  return parseScene(R"({"surface": "torus.obj", "attributes": [)" + attributes + R"(], "image": {"legend": false}})",
                    test::examplePath("ranges.scene.json"));
}

TEST(Ranges, MinmaxIsTheExactExtremeRange) {
  const Scene s = torusScene(R"({"name": "K", "range": "minmax"})");
  const PreparedScene p = prepareScene(s, test::sceneModel(s));
  EXPECT_NEAR(p.displays[0].range().lo, -0.5, 1e-6);
  EXPECT_NEAR(p.displays[0].range().hi, 0.25, 1e-6);
}

TEST(Ranges, DivergingMinmaxIsSymmetricAboutTheCentre) {
  const Scene s = torusScene(R"({"name": "K", "ramp": "coolwarm", "center": 0.1, "range": "minmax"})");
  const PreparedScene p = prepareScene(s, test::sceneModel(s));
  EXPECT_NEAR(p.displays[0].range().lo, 0.1 - 0.6, 1e-6);
  EXPECT_NEAR(p.displays[0].range().hi, 0.1 + 0.6, 1e-6);
}

TEST(Ranges, ExplicitPercentileAndLog) {
  const Scene s = torusScene(R"({"name": "K", "range": [-2, 3]}, {"name": "H", "range": {"percentile": [0, 100]}},
      {"name": "su", "scale": "log"}, {"name": "sv", "range": {"percentile": [10, 90]}})");
  const PreparedScene p = prepareScene(s, test::sceneModel(s));
  EXPECT_EQ(p.displays[0].range().lo, -2.0);
  EXPECT_EQ(p.displays[0].range().hi, 3.0);
  // |H| = (R + 2 cos(phi)) / (2 (R + cos(phi))) (the sign depends on the normal's side): 5/8 at phi = 0,
  // 1/4 at phi = pi; the 0..100 percentiles of the vertex values, which include both, are the extremes.
  EXPECT_NEAR(std::min(std::abs(p.displays[1].range().lo), std::abs(p.displays[1].range().hi)), 1.0 / 4.0, 1e-6);
  EXPECT_NEAR(std::max(std::abs(p.displays[1].range().lo), std::abs(p.displays[1].range().hi)), 5.0 / 8.0, 1e-6);
  EXPECT_GT(p.displays[2].range().lo, 0.0);
  // 10..90 area-weighted percentiles of |Sv|: against a fine midpoint rule over the torus (area element
  // |Su x Sv| du dv, exact evaluation), about 10% of the area lies below lo and 10% above hi.
  const SurfaceModel model = test::sceneModel(s);
  const Surface& torus = *model.faces[0].surface;
  double below = 0.0, above = 0.0, total = 0.0;
  constexpr int kGrid = 300;
  for (int j = 0; j < kGrid; ++j)
    for (int i = 0; i < kGrid; ++i) {
      const GeometricAttributes g = computeAttributes(torus.evaluate((i + 0.5) / kGrid, (j + 0.5) / kGrid));
      total += g.n;
      below += g.sv < p.displays[3].range().lo ? g.n : 0.0;
      above += g.sv > p.displays[3].range().hi ? g.n : 0.0;
    }
  EXPECT_NEAR(below / total, 0.1, 0.03);
  EXPECT_NEAR(above / total, 0.1, 0.03);
  EXPECT_TRUE(p.displays[3].range().extendLow && p.displays[3].range().extendHigh);
  EXPECT_LT(p.displays[3].range().lo, p.displays[3].range().hi);
}

// Titles never end cut mid-word ("K: Gaussian curva.."): the full title, the same a little smaller, whole
// leading words, or the name alone, whichever fits first; and what is returned fits.
TEST(Legend, TitlesShortenByWholeWords) {
  const Font font;
  float px = 0;
  const std::string full = "K: Gaussian curvature";
  EXPECT_EQ(fitLegendTitle(font, "K", "Gaussian curvature", 14.0f, 1000, px), full);
  EXPECT_EQ(px, 14.0f);
  const int fullWidth = font.width(full, 14.0f);
  EXPECT_EQ(fitLegendTitle(font, "K", "Gaussian curvature", 14.0f, font.width(full, 14.0f * 0.85f), px), full);
  EXPECT_LT(px, 14.0f);
  EXPECT_EQ(fitLegendTitle(font, "K", "Gaussian curvature", 14.0f, fullWidth / 2 + 10, px), "K: Gaussian");
  EXPECT_EQ(px, 14.0f);
  EXPECT_EQ(fitLegendTitle(font, "n", "|Su x Sv|, area element", 14.0f, font.width("n: |Su x Sv|", 14.0f), px),
            "n: |Su x Sv|");
  EXPECT_EQ(fitLegendTitle(font, "K", "Gaussian curvature", 14.0f, 12, px), "K");
  for (int w = 10; w < fullWidth + 20; w += 7) {
    const std::string t = fitLegendTitle(font, "K", "Gaussian curvature", 14.0f, w, px);
    EXPECT_EQ(t.find(".."), std::string::npos) << t;
    if (t != "K") {
      EXPECT_LE(font.width(t, px), w) << t;
    }
  }
}

TEST(Legend, TicksAreRoundAndInsideTheRange) {
  const std::vector<double> t = legendTicks(-0.5, 0.5, false);
  EXPECT_GE(t.size(), 3u);
  EXPECT_NE(std::find(t.begin(), t.end(), 0.0), t.end());
  for (double x : t) EXPECT_TRUE(x >= -0.5 && x <= 0.5) << x;
  EXPECT_EQ(legendTicks(1.0, 1000.0, true), (std::vector<double>{1.0, 10.0, 100.0, 1000.0}));
  EXPECT_GE(legendTicks(5.71, 5.72, false).size(), 3u);
  EXPECT_GE(legendTicks(2.0, 3.0, true).size(), 3u);
}

// Every covered pixel shows the slot the shared header assigns to its own position.
void expectSlotsFollowTheLayout(const std::string& name, bool pixelSpace) {
  Scene s = test::exampleScene(name);
  const SurfaceModel model = test::sceneModel(s);
  for (Backend backend : {Backend::Gl, Backend::Cpu}) {
    SceneRenderer r(s, model, backend);
    const int w = 200, h = 150;
    const RenderResult out = r.renderViewport(w, h, 0.0, true);
    const shared::UniformBlock block = makeUniformBlock(r.prepared(), w, h, 0.0);
    const shared::Context ctx = makeContext(r.prepared(), block);
    const shared::FaceParams& face = r.prepared().faces[0];
    std::size_t checked = 0, mismatched = 0;
    std::set<int> seen;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t k = static_cast<std::size_t>(y) * w + x;
        if (!out.covered[k]) continue;
        const glm::vec4 d = out.data[k];
        glm::vec2 cell;
        if (pixelSpace) {
          cell = shared::pixelCellCoord(ctx, glm::vec2(x + 0.5f, y + 0.5f));
        } else {
          const glm::vec2 uv = shared::pixelUv(d);
          const glm::vec2 st((uv.x - face.u0) / (face.u1 - face.u0), (uv.y - face.v0) / (face.v1 - face.v0));
          cell = shared::parameterCellCoord(ctx, st);
        }
        ++checked;
        seen.insert(shared::pixelSlot(d));
        if (shared::lensSlot(ctx, cell) != shared::pixelSlot(d)) ++mismatched;
      }
    EXPECT_GT(checked, 3000u);
    EXPECT_LE(mismatched, checked / 500) << name << " backend " << static_cast<int>(backend);
    EXPECT_EQ(seen, (std::set<int>{-1, 0, 1, 2, 3})) << "all four lenses and the background appear";
  }
}

TEST(LensPlacement, PixelSpaceLensesAreScreenAligned) { expectSlotsFollowTheLayout("torus_pixel.scene.json", true); }
TEST(LensPlacement, ParameterSpaceLensesFollowUV) { expectSlotsFollowTheLayout("bicubic_2x2.scene.json", false); }

}  // namespace
}  // namespace ab
