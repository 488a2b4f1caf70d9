// `attrblocks pick`: the record at a pixel equals `probe` at the (face, u, v) it reports, its point projects
// back onto the pixel through an independently built camera, background and legend pixels hit nothing, and
// pixels outside the image are bad input (one line, exit status 2).
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ab::test {
namespace {

using Json = nlohmann::json;

const std::string kExamples = std::string(AB_SOURCE_DIR) + "/examples/";
constexpr int kWidth = 240, kHeight = 180;
constexpr double kFov = 35.0;

// A scene looking from `eye` at `target` (z up); lens size 1 so every surface pixel shows an attribute.
std::string sceneText(const std::string& surface, const std::string& eye, const std::string& target, bool legend) {
  return R"({"surface": ")" + kExamples + surface + R"(", "attributes": ["K", "H"], "layout": {"cells": [["K", "H"]]},
    "tiling": {"blocks": [3, 3]}, "lens": {"size": 1.0}, "camera": {"eye": )" +
         eye + R"(, "target": )" + target + R"(, "fov": 35}, "image": {"width": 240, "height": 180, "legend": )" +
         (legend ? "true" : "false") + "}}";
}

std::vector<Json> jsonLines(const std::string& text) {
  std::vector<Json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(Json::parse(line));
  return out;
}

// Pixel coordinates (from the top-left corner, pixel centres at +0.5) of `p` seen from eye toward target.
glm::dvec2 projectToPixel(const glm::dvec3& p, const glm::dvec3& eye, const glm::dvec3& target) {
  const glm::dmat4 clipFromWorld = glm::perspective(glm::radians(kFov), double(kWidth) / kHeight, 0.1, 100.0) *
                                   glm::lookAt(eye, target, glm::dvec3(0.0, 0.0, 1.0));
  const glm::dvec4 c = clipFromWorld * glm::dvec4(p, 1.0);
  return {(c.x / c.w + 1.0) * 0.5 * kWidth, (1.0 - c.y / c.w) * 0.5 * kHeight};
}

glm::dvec3 vec3(const Json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

struct Case {
  std::string surface;
  glm::dvec3 eye, target;
};

TEST(PickCli, CentrePixelEqualsProbeAndProjectsBack) {
  const auto dir = scratchDir();
  const Case cases[] = {{"sphere.obj", {4.0, 1.5, 2.0}, {0.0, 0.0, 0.0}},
                        {"torus.obj", {9.0, 4.0, 6.0}, {3.0, 0.0, 0.0}}};
  auto text = [](const glm::dvec3& v) {
    return "[" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + "]";
  };
  for (const Case& c : cases) {
    const std::string scene =
        writeFile(dir, c.surface + ".scene.json", sceneText(c.surface, text(c.eye), text(c.target), false));
    for (const char* backend : {"gl", "cpu"}) {
      SCOPED_TRACE(c.surface + " " + backend);
      const CliResult r = runCli({"pick", scene, "--pixel", "120,90", "--backend", backend});
      ASSERT_EQ(r.status, 0) << r.err;
      const std::vector<Json> records = jsonLines(r.out);
      ASSERT_EQ(records.size(), 1u);
      const Json& rec = records[0];
      ASSERT_TRUE(rec["hit"].get<bool>()) << rec.dump();
      EXPECT_EQ(rec["pixel"], Json::array({120, 90}));
      // The same record as probe at the reported location, bit for bit.
      const CliResult p = runCli({"probe", kExamples + c.surface, "--face", rec["face"].dump(), "--uv",
                                  rec["u"].dump() + "," + rec["v"].dump()});
      ASSERT_EQ(p.status, 0) << p.err;
      const Json probe = jsonLines(p.out).at(0);
      for (const auto& [key, value] : probe.items()) {
        if (key != "inside") {  // inside: probe's key for --uv queries only
          EXPECT_EQ(rec[key], value) << key;
        }
      }
      EXPECT_TRUE(rec["refined"].get<bool>());
      EXPECT_TRUE(rec["span"].is_array());  // NURBS faces have knot spans
      // The exact point lies under the pixel.
      const glm::dvec2 px = projectToPixel(vec3(rec["point"]), c.eye, c.target);
      EXPECT_NEAR(px.x, 120.5, 1.0);
      EXPECT_NEAR(px.y, 90.5, 1.0);
      // The lens shows K or H, and the value its ramp maps (float, per pixel) is that attribute's exact value.
      const std::string attribute = rec["attribute"].get<std::string>();
      ASSERT_TRUE(attribute == "K" || attribute == "H") << attribute;
      EXPECT_NEAR(rec["shown"].get<double>(), rec[attribute].get<double>(),
                  1e-5 * (1.0 + std::abs(rec[attribute].get<double>())));
      if (c.surface == "sphere.obj") {
        EXPECT_NEAR(rec["K"].get<double>(), 1.0, 1e-9);  // unit sphere
      }
    }
  }
}

TEST(PickCli, BackgroundAndLegendPixelsHitNothing) {
  const auto dir = scratchDir();
  const std::string scene = writeFile(dir, "s.scene.json", sceneText("sphere.obj", "[4, 1.5, 2]", "[0, 0, 0]", true));
  const CliResult r =
      runCli({"pick", scene, "--pixel", "0,0", "--pixel", "239,90", "--pixel", "60,90", "--format", "json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<Json> records = jsonLines(r.out);
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0], Json::parse(R"({"pixel":[0,0],"hit":false})"));
  EXPECT_EQ(records[1], Json::parse(R"({"pixel":[239,90],"hit":false})"));  // legend panel
  EXPECT_TRUE(records[2]["hit"].get<bool>());                               // the sphere, left of the panel
}

TEST(PickCli, SurfaceFileGetsTheDefaultBlock) {
  const CliResult r = runCli(
      {"pick", kExamples + "torus.obj", "--width", "320", "--height", "240", "--pixel", "120,150", "--format", "csv"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream in(r.out);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header,
            "pixel_x,pixel_y,hit,face,u,v,x,y,z,nx,ny,nz,su,sv,suv,suu,svv,n,K,H,k1,k2,attribute,shown,r,g,b,span_i,"
            "span_j,refined");
  EXPECT_EQ(row.rfind("120,150,", 0), 0u) << row;
}

// Every stride-th pixel of the picture `render` writes (legend panel included: it hits nothing).
std::vector<std::string> pixelGridArgs(int width, int height, int stride) {
  std::vector<std::string> args;
  for (int y = 1; y < height; y += stride)
    for (int x = 1; x < width; x += stride) {
      args.push_back("--pixel");
      args.push_back(std::to_string(x) + "," + std::to_string(y));
    }
  return args;
}

struct ColourAgreement {
  int hits = 0, agreeing = 0, refined = 0, withSpan = 0;
};

// Picks a grid of pixels of `scene` and compares each hit's "color" with the PNG `render` wrote at the same
// size (GL backend), channel by channel within 2/255.
ColourAgreement compareWithRender(const std::string& scene, int width, int height,
                                  const std::vector<std::string>& env) {
  const auto dir = scratchDir();
  const std::string png = (dir / "render.png").string();
  const std::string w = std::to_string(width), h = std::to_string(height);
  const CliResult render = runCli({"render", scene, "-o", png, "--width", w, "--height", h});
  EXPECT_EQ(render.status, 0) << render.err;
  const Png image = readPng(png);
  EXPECT_EQ(image.width, width);
  std::vector<std::string> args = {"pick", scene, "--width", w, "--height", h};
  for (const std::string& a : pixelGridArgs(width, height, 5)) args.push_back(a);  // one shell line < 128 KiB
  const CliResult pick = env.empty() ? runCli(args) : runCliWith(env, args);
  EXPECT_EQ(pick.status, 0) << pick.err;
  ColourAgreement out;
  for (const Json& rec : jsonLines(pick.out)) {
    if (!rec["hit"].get<bool>()) continue;
    ++out.hits;
    out.refined += rec["refined"].get<bool>() ? 1 : 0;
    out.withSpan += rec["span"].is_array() ? 1 : 0;
    const int x = rec["pixel"][0].get<int>(), y = rec["pixel"][1].get<int>();
    const unsigned drawn = image.pixels.at(static_cast<std::size_t>(y) * width + x);
    bool same = true;
    for (int c = 0; c < 3; ++c)
      same = same && std::abs(rec["color"][c].get<int>() - static_cast<int>((drawn >> (16 - 8 * c)) & 0xff)) <= 2;
    out.agreeing += same ? 1 : 0;
  }
  return out;
}

TEST(PickCli, ColourIsWhatRenderDraws) {
  // Parameter and pixel tiling, see-through background with polygon edges, exact mode with span lines on a
  // trimmed STEP part, a subdivision surface, a bicubic patch with knot lines.
  for (const char* name : {"torus_2x2.scene.json", "torus_pixel.scene.json", "torus_see_through.scene.json",
                           "cad_sample.scene.json", "quad_mesh_curvature.scene.json", "bicubic_h_spans.scene.json"}) {
    SCOPED_TRACE(name);
    const ColourAgreement a = compareWithRender(kExamples + name, 320, 240, {});
    ASSERT_GT(a.hits, 150);
    EXPECT_GE(a.agreeing, 0.97 * a.hits) << a.agreeing << " of " << a.hits;
    EXPECT_GE(a.refined, 0.99 * a.hits) << a.refined << " of " << a.hits;
    // Knot spans on NURBS faces (every face of these scenes), none on the subdivision surface.
    EXPECT_EQ(a.withSpan, std::string(name) == "quad_mesh_curvature.scene.json" ? 0 : a.hits);
  }
}

// Issue 30: on a flat face the white K and H lenses (K = H = 0) were barely lighter than the shaded grey
// between the lenses (1.47x on this plane seen at a slant). Both are lit alike there: the lenses must stay
// clearly lighter.
TEST(PickCli, WhiteLensesStandApartFromTheShadedBackgroundOnAFlatFace) {
  std::vector<std::string> args{"pick", kExamples + "polygon.obj"};
  for (int x = 100; x < 860; x += 3) args.insert(args.end(), {"--pixel", std::to_string(x) + ",480"});
  const CliResult r = runCli(args);
  ASSERT_EQ(r.status, 0) << r.err;
  double lensMin = 1e9, backgroundMax = 0.0;
  int lens = 0, background = 0;
  for (const Json& j : jsonLines(r.out)) {
    if (!j["hit"].get<bool>()) continue;
    const double luminance = 0.2126 * j["color"][0].get<double>() + 0.7152 * j["color"][1].get<double>() +
                             0.0722 * j["color"][2].get<double>();
    if (j["attribute"].is_null()) {
      backgroundMax = std::max(backgroundMax, luminance), ++background;
    } else if (j["attribute"] == "K" || j["attribute"] == "H") {
      lensMin = std::min(lensMin, luminance), ++lens;
    }
  }
  ASSERT_GT(lens, 20);
  ASSERT_GT(background, 10);
  EXPECT_GE(lensMin, 1.7 * backgroundMax) << lensMin << " against " << backgroundMax;
}

TEST(PickCli, NeedsNoGlContext) {
  // Without any EGL vendor library (libglvnd finds none) `render` cannot start its GL backend; `pick`
  // prints the same records as with one.
  const std::vector<std::string> noEgl = {"env", "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/none.json",
                                          "__EGL_VENDOR_LIBRARY_DIRS=/nonexistent", "LIBGL_ALWAYS_SOFTWARE=1"};
  const auto dir = scratchDir();
  const std::string scene = kExamples + "torus_2x2.scene.json";
  const CliResult render =
      runCliWith(noEgl, {"render", scene, "-o", (dir / "x.png").string(), "--width", "160", "--height", "120"});
  EXPECT_NE(render.status, 0) << "EGL still worked: the test would prove nothing";
  std::vector<std::string> args = {"pick", scene, "--width", "160", "--height", "120", "--backend", "gl"};
  for (const std::string& a : pixelGridArgs(160, 120, 7)) args.push_back(a);
  const CliResult with = runCli(args), without = runCliWith(noEgl, args);
  ASSERT_EQ(without.status, 0) << without.err;
  EXPECT_EQ(without.out, with.out);
  EXPECT_NE(without.out.find("\"hit\":true"), std::string::npos);
}

TEST(PickCli, PixelsOutsideTheImageAreBadInput) {
  for (const std::string& pixel :
       {std::string("240,0"), std::string("0,180"), std::string("-1,5"), std::string("1.5,2"), std::string("3")}) {
    const CliResult r =
        runCli({"pick", kExamples + "sphere.obj", "--width", "240", "--height", "180", "--pixel", pixel});
    EXPECT_EQ(r.status, 2) << pixel;
    EXPECT_TRUE(r.out.empty()) << pixel;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace ab::test
