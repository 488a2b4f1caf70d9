// Ranges against closed forms on the torus (R = 3, r = 1: K = cos(phi) / (R + cos(phi)) in [-1/2, 1/4],
// extremes on knot lines), legend ticks, and the lens a rendered pixel shows against the shared header
// evaluated from the pixel's position (pixel space) or its read-back (u,v) (parameter space).
#include "render_fixtures.h"

#include "kernels/attribute_blocks.h"
#include "render/legend.h"
#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <tuple>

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

// Issue 30: the zebra's end caps came from its stand-in attribute's samples (a fixed [0, 1] range drew an
// above-range cap). Its values fill [0, 1): caps exactly where a range leaves part of that out.
TEST(Ranges, HighlightCapsFollowTheirOwnValueRange) {
  for (const auto& [range, low, high] : {std::tuple<std::string, bool, bool>{"", false, false},
                                         {R"(, "range": [0, 1])", false, false},
                                         {R"(, "range": [0.2, 0.8])", true, true},
                                         {R"(, "range": [0, 0.5])", false, true}}) {
    const Scene s = torusScene(R"({"name": "zebra")" + range + "}");
    const PreparedScene p = prepareScene(s, test::sceneModel(s));
    SCOPED_TRACE(range);
    EXPECT_EQ(p.displays[0].range().extendLow, low);
    EXPECT_EQ(p.displays[0].range().extendHigh, high);
  }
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

// Titles never end cut mid-word ("K: Gaussian curva.."): the full title, the same a little smaller, or two
// lines of whole words (issue 30: "force: distance to" lost the reference name and scale, "zebra: zebra
// (reflected light" a parenthesis); every line fits, and two lines together keep every word that fits.
TEST(Legend, TitlesWrapToTwoLinesOfWholeWords) {
  const Font font;
  const std::string full = "K: Gaussian curvature";
  LegendTitle t = wrapLegendTitle(font, "K", "Gaussian curvature", 14.0f, 1000);
  EXPECT_EQ(t.lines, std::vector<std::string>{full});
  EXPECT_EQ(t.px, 14.0f);
  t = wrapLegendTitle(font, "K", "Gaussian curvature", 14.0f, font.width(full, 14.0f * 0.85f));
  EXPECT_EQ(t.lines, std::vector<std::string>{full});
  EXPECT_LT(t.px, 14.0f);
  const std::string force = "distance to sheet_rest x 40";
  t = wrapLegendTitle(font, "force", force, 14.0f, font.width("force: distance to sheet_rest", 14.0f * 0.85f));
  EXPECT_EQ(t.lines, (std::vector<std::string>{"force: distance to sheet_rest", "x 40"}));
  t = wrapLegendTitle(font, "force", force, 14.0f, font.width("force: distance to", 14.0f * 0.85f));
  EXPECT_EQ(t.lines, (std::vector<std::string>{"force: distance to", "sheet_rest x 40"}));
  // A parenthesis group stays whole on one line.
  t = wrapLegendTitle(font, "zebra", "zebra (reflected light strips)", 14.0f,
                      font.width("zebra: zebra (reflected light", 14.0f * 0.85f));
  EXPECT_EQ(t.lines, (std::vector<std::string>{"zebra: zebra", "(reflected light strips)"}));
  for (const std::string& d : {std::string("Gaussian curvature"), force, std::string("|Su x Sv|, area element")}) {
    const int fullWidth = font.width("K: " + d, 14.0f);
    for (int w = font.width("K: " + d.substr(0, d.find(' ')), 14.0f); w < fullWidth + 20; w += 7) {
      t = wrapLegendTitle(font, "K", d, 14.0f, w);
      ASSERT_GE(t.lines.size(), 1u);
      ASSERT_LE(t.lines.size(), 2u);
      const std::string all = "K: " + d;
      for (const std::string& line : t.lines) {
        EXPECT_LE(font.width(line, t.px), w) << line;
        EXPECT_EQ(line.find(".."), std::string::npos) << line;
      }
      // The first line is a prefix of whole words; the second is the rest wherever the rest fits.
      ASSERT_EQ(all.rfind(t.lines[0], 0), 0u) << t.lines[0];
      std::string rest = all.substr(t.lines[0].size());
      rest.erase(0, rest.find_first_not_of(", "));
      if (t.lines.size() == 1) {
        EXPECT_EQ(rest, "") << w;
      } else if (font.width(rest, t.px) <= w) {
        EXPECT_EQ(t.lines[1], rest) << w;
      }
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
