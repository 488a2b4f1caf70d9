// The default scene of a bare surface file: attributes per kind of model (control meshes K, H, k1, k2;
// NURBS K, H, su, sv), one diverging ramp orientation for all curvatures, and lens cells that are square
// on the surface (closed forms of the torus and of long flat strips) and a few pixels or more on screen.
#include "render_fixtures.h"

#include "render/camera.h"
#include "render/default_scene.h"
#include "render/legend.h"
#include "render/prepared_scene.h"
#include "render/ramps.h"

#include "geometry/nurbs/nurbs_surface.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <regex>
#include <string>

namespace ab {
namespace {

void expectOneDivergingOrientation(const Scene& s) {
  for (const AttributeSpec& a : s.attributes)
    if (a.attribute == Attribute::K || a.attribute == Attribute::H || a.attribute == Attribute::K1 ||
        a.attribute == Attribute::K2) {
      EXPECT_TRUE(a.diverging) << a.name;
      EXPECT_EQ(a.ramp, s.attributes[0].ramp) << a.name;
      EXPECT_TRUE(isDivergingRamp(a.ramp)) << a.name;
    }
}

std::vector<std::string> names(const Scene& s) {
  std::vector<std::string> n;
  for (const AttributeSpec& a : s.attributes) n.push_back(a.name);
  return n;
}

TEST(DefaultScene, AttributesFollowTheKindOfModel) {
  const std::string torusFile = test::examplePath("torus.obj"), meshFile = test::examplePath("quad_mesh.obj");
  Scene probe = defaultScene(torusFile);
  const Scene torus = defaultScene(torusFile, test::sceneModel(probe));
  EXPECT_EQ(names(torus), (std::vector<std::string>{"K", "H", "su", "sv"}));
  expectOneDivergingOrientation(torus);
  probe = defaultScene(meshFile);
  const Scene mesh = defaultScene(meshFile, test::sceneModel(probe));
  EXPECT_EQ(names(mesh), (std::vector<std::string>{"K", "H", "k1", "k2"}));
  expectOneDivergingOrientation(mesh);
  // An all-triangle mesh (Loop faces: only s + t <= 1 exists, the face extent must not need the rest).
  const std::string octahedron = (std::filesystem::temp_directory_path() / "ab_default_scene_octahedron.off").string();
  std::ofstream(octahedron) << "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
                               "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";
  const Scene loop = defaultScene(octahedron, test::sceneModel(defaultScene(octahedron)));
  EXPECT_EQ(names(loop), (std::vector<std::string>{"K", "H", "k1", "k2"}));
  std::filesystem::remove(octahedron);
}

TEST(DefaultScene, TorusLensCellsAreSquareOnTheSurface) {
  // R = 3, r = 1: the mean parallel is 2 pi R long, the tube circle 2 pi r; cells are those lengths over
  // the cell counts (blocks x layout columns / rows).
  const std::string file = test::examplePath("torus.obj");
  const Scene s = defaultScene(file, test::sceneModel(defaultScene(file)));
  ASSERT_EQ(s.space, TilingSpace::Parameter);
  EXPECT_EQ(s.blocks.x, std::round(s.blocks.x));
  EXPECT_EQ(s.blocks.y, std::round(s.blocks.y));
  const double cu = 2.0 * std::numbers::pi * 3.0 / (s.blocks.x * s.columns());
  const double cv = 2.0 * std::numbers::pi * 1.0 / (s.blocks.y * s.rows());
  EXPECT_GT(cu / cv, 0.75);
  EXPECT_LT(cu / cv, 1.33);
}

// A flat strip `length` x 1 along u as a bilinear NURBS.
SurfaceModel strip(double length) {
  SurfaceModel m;
  m.addFace(
      std::make_shared<NurbsSurface>(1, 1, std::vector<double>{0, 0, 1, 1}, std::vector<double>{0, 0, 1, 1}, 2, 2,
                                     std::vector<glm::dvec3>{{0, 0, 0}, {length, 0, 0}, {0, 1, 0}, {length, 1, 0}}));
  return m;
}

TEST(DefaultScene, LongFacesGetSquareCellsNotSlivers) {
  for (double length : {1.0, 3.0, 10.0, 30.0}) {
    const Scene s = defaultScene("strip.obj", strip(length));
    const double cu = length / (s.blocks.x * s.columns()), cv = 1.0 / (s.blocks.y * s.rows());
    SCOPED_TRACE(length);
    EXPECT_GT(cu / cv, 0.6);
    EXPECT_LT(cu / cv, 1.7);
  }
}

TEST(DefaultScene, ManyFacesTileInPixelsSizedFromTheFaces) {
  // A part of many faces: pixel tiling, cells of a third of a small face on screen, within 12..32 px.
  SurfaceModel many;
  for (int i = 0; i < 40; ++i) {
    const double x = i % 8, y = i / 8;
    many.addFace(std::make_shared<NurbsSurface>(
        1, 1, std::vector<double>{0, 0, 1, 1}, std::vector<double>{0, 0, 1, 1}, 2, 2,
        std::vector<glm::dvec3>{{x, y, 0}, {x + 1, y, 0}, {x, y + 1, 0}, {x + 1, y + 1, 0}}));
  }
  const Scene s = defaultScene("part.step", many);
  EXPECT_EQ(s.space, TilingSpace::Pixel);
  const double cell = s.blocks.x / s.columns();
  EXPECT_EQ(s.blocks.y / s.rows(), cell);
  // The bounding box diagonal is sqrt(8^2 + 5^2): a unit face spans about height / (2.2 * 4.72) px.
  const double facePx = s.camera.zoom * s.height / (2.2 * 0.5 * std::hypot(8.0, 5.0));
  EXPECT_NEAR(cell, std::clamp(std::round(facePx / 3.0), kPixelCellMin, kPixelCellMax), 1.0);
  EXPECT_GE(cell, 12.0);
  EXPECT_LE(cell, 32.0);
}

TEST(DefaultScene, FacesOfDifferentShapesTileInPixelsNotSlivers) {
  // Two faces: a unit square and a 10 x 1 strip beside it. One block count would give the strip cells 10x
  // longer than wide (or the square 10x narrower): pixel tiling instead, square cells of one size.
  SurfaceModel m = strip(10.0);
  m.addFace(std::make_shared<NurbsSurface>(1, 1, std::vector<double>{0, 0, 1, 1}, std::vector<double>{0, 0, 1, 1}, 2, 2,
                                           std::vector<glm::dvec3>{{0, 2, 0}, {1, 2, 0}, {0, 3, 0}, {1, 3, 0}}));
  const Scene s = defaultScene("two.obj", m);
  EXPECT_EQ(s.space, TilingSpace::Pixel);
  EXPECT_EQ(s.blocks.x / s.columns(), s.blocks.y / s.rows());
  // Alike faces keep parameter tiling.
  SurfaceModel alike = strip(1.0);
  alike.addFace(std::make_shared<NurbsSurface>(1, 1, std::vector<double>{0, 0, 1, 1}, std::vector<double>{0, 0, 1, 1},
                                               2, 2,
                                               std::vector<glm::dvec3>{{0, 2, 0}, {1, 2, 0}, {0, 3, 0}, {1.2, 3, 0}}));
  EXPECT_EQ(defaultScene("alike.obj", alike).space, TilingSpace::Parameter);
}

TEST(DefaultScene, CameraZoomsUntilTheBoxFillsTheView) {
  // A long strip: the bounding sphere leaves it small, the zoomed camera still shows all of it (every
  // corner inside the viewport of the renderers' own camera) and fills more of the picture.
  for (double length : {1.0, 30.0}) {
    SCOPED_TRACE(length);
    const Scene s = defaultScene("strip.obj", strip(length));
    EXPECT_GE(s.camera.zoom, 1.0);
    const glm::dvec3 lo(0.0), hi(length, 1.0, 0.0), center = 0.5 * (lo + hi);
    const int w = std::max(s.width - legendPanelWidth(s, s.width), 16), h = s.height;
    const CameraView view = makeCameraView(s.camera, center, 0.5 * glm::length(hi - lo), w, h);
    double reach = 0.0;
    for (int c = 0; c < 4; ++c) {
      const glm::dvec4 clip = view.clipFromWorld * glm::dvec4(c & 1 ? length : 0.0, c & 2 ? 1.0 : 0.0, 0.0, 1.0);
      ASSERT_GT(clip.w, 0.0);
      const double x = clip.x / clip.w, y = clip.y / clip.w;
      EXPECT_LE(std::abs(x), 1.0);
      EXPECT_LE(std::abs(y), 1.0);
      reach = std::max({reach, std::abs(x), std::abs(y)});
    }
    EXPECT_GT(reach, 0.6) << "the part fills the view";
    if (length > 10.0) {
      EXPECT_GE(s.camera.zoom, 1.2);
    }
  }
}

// Every example scene (and so every gallery picture) shows its signed attributes with diverging ramps of one
// orientation (blue below the centre in all of them), and the colour of the centre (zero) is not a grey
// near the shaded background's, where a lens showing 0 would read as a gap in the lens array.
TEST(DefaultScene, ExampleScenesUseOneDivergingOrientationAndAZeroUnlikeTheBackground) {
  int diverging = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(test::examplePath("torus.obj")).parent_path())) {
    const std::string path = entry.path().string();
    if (path.size() < 11 || path.substr(path.size() - 11) != ".scene.json") continue;
    SCOPED_TRACE(path);
    const Scene s = loadScene(path);
    PreparedScene prepared;
    prepared.scene = s;
    const glm::vec4 base = makeUniformBlock(prepared, 64, 64, 0.0).params.baseColor;
    int orientation = 0;
    for (const AttributeSpec& a : s.attributes) {
      if (!a.diverging) continue;
      ++diverging;
      const shared::RampParams r = makeRampParams(a, -1.0, 1.0, rampAttributeCode(a));
      ASSERT_GE(r.stopCount, 3);
      const glm::vec4 low = r.stops[0], high = r.stops[r.stopCount - 1];
      const int o = low.b > low.r && high.r > high.b ? 1 : low.r > low.b && high.b > high.r ? -1 : 0;
      EXPECT_NE(o, 0) << a.name << ": " << a.ramp;
      if (orientation == 0) orientation = o;
      EXPECT_EQ(o, orientation) << a.name << ": " << a.ramp << " against the scene's other diverging ramps";
      glm::vec4 mid = r.stops[0];
      for (int k = 0; k < r.stopCount; ++k)
        if (std::abs(r.stops[k].w - 0.5f) < std::abs(mid.w - 0.5f)) mid = r.stops[k];
      const float grey = std::max({mid.r, mid.g, mid.b}) - std::min({mid.r, mid.g, mid.b});
      const float lightness = (mid.r + mid.g + mid.b) / 3.0f, baseLightness = (base.r + base.g + base.b) / 3.0f;
      EXPECT_FALSE(grey < 0.05f && std::abs(lightness - baseLightness) < 0.25f)
          << a.name << ": " << a.ramp << " centre (" << mid.r << ", " << mid.g << ", " << mid.b << ")";
    }
  }
  EXPECT_GT(diverging, 10);
}

// Issue 30: the README said "more than 16 faces, 20-64 px cells" while 6- and 8-face CAD parts got pixel
// tiling with 32 px cells. Its rule must name the code's face count, size/aspect factor and cell limits.
TEST(DefaultScene, ReadmeStatesThePixelTilingRuleOfTheCode) {
  std::ifstream in(std::string(AB_SOURCE_DIR) + "/README.md");
  std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::replace(readme.begin(), readme.end(), '\n', ' ');
  std::smatch m;
  ASSERT_TRUE(std::regex_search(readme, m,
                                std::regex(R"(Models of more than (\d+) faces[^.]*more than 2x larger or\s+)"
                                           R"(smaller, or more than 2x more or less elongated[^.]*)"
                                           R"(tiled in pixel space[^.]*at least (\d+) and at most (\d+) px)")));
  EXPECT_EQ(std::stoul(m[1].str()), kDefaultSceneMaxParameterTiledFaces);
  EXPECT_EQ(std::stod(m[2].str()), kPixelCellMin);
  EXPECT_EQ(std::stod(m[3].str()), kPixelCellMax);
  // The factor 2 of the rule: a face 2.5x larger than the others makes a 3-face model tile in pixels.
  SurfaceModel three = strip(1.0);
  for (double x : {2.0, 4.0}) {
    const double w = x == 4.0 ? 2.5 : 1.0;
    three.addFace(
        std::make_shared<NurbsSurface>(1, 1, std::vector<double>{0, 0, 1, 1}, std::vector<double>{0, 0, 1, 1}, 2, 2,
                                       std::vector<glm::dvec3>{{x, 0, 0}, {x + w, 0, 0}, {x, w, 0}, {x + w, w, 0}}));
  }
  EXPECT_EQ(defaultScene("three.obj", three).space, TilingSpace::Pixel);
}

}  // namespace
}  // namespace ab
