// `attrblocks view` under a virtual X display (xvfb-run): --screenshot writes the window (panel included)
// at the window's size and it is not blank, a pick at start prints the same record as `pick` for that pixel
// of the picture, and without a display the viewer stops with one line and exit status 2. These tests fail
// (never skip) when xvfb-run cannot provide a display.
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace ab::test {
namespace {

const std::string kExamples = std::string(AB_SOURCE_DIR) + "/examples/";
// -a finds a free display number; starting the search at a per-process number keeps tests that CTest runs in
// parallel from racing for the same one.
const std::vector<std::string> kXvfb = {
    "xvfb-run", "-a", "-n", std::to_string(100 + ::getpid() % 800), "-s", "-screen 0 1024x768x24"};
constexpr int kPanelWidth = 380;  // the viewer's sidebar (app/viewer/viewer_app.cpp)

TEST(ViewCli, ScreenshotHasTheWindowSizeAndShowsPanelAndSurface) {
  const auto dir = scratchDir();
  const std::string shot = (dir / "view.png").string();
  const CliResult r = runCliWith(kXvfb, {"view", kExamples + "torus_2x2.scene.json", "--width", "900", "--height",
                                         "600", "--screenshot", shot, "--frames", "2"});
  ASSERT_EQ(r.status, 0) << r.err;
  const Png png = readPng(shot);
  EXPECT_EQ(png.width, 900);
  EXPECT_EQ(png.height, 600);
  // Panel text, ramps and shading give thousands of colours; a blank or uniform window has one or two.
  EXPECT_GT(png.colours.size(), 500u);
}

// Issue 30: a CAD file opened with the Edit window open and one face's control net drawn over the part. By
// default a CAD part shows neither (the same window as with --hide-net), while an OBJ free-form surface,
// which is there to be edited, still shows its net.
TEST(ViewCli, CadInputOpensWithoutControlNetOrEditWindow) {
  const auto dir = scratchDir();
  const auto shot = [&](const std::string& file, const std::string& name, bool hideNet) {
    std::vector<std::string> args{
        "view", file, "--width", "900", "--height", "480", "--screenshot", (dir / name).string(), "--frames", "2"};
    if (hideNet) args.push_back("--hide-net");
    const CliResult r = runCliWith(kXvfb, args);
    EXPECT_EQ(r.status, 0) << r.err;
    return readPng((dir / name).string());
  };
  // The picture right of the sidebar (whose status line may say how long a frame took).
  const auto picture = [](const Png& png) {
    std::vector<unsigned> out;
    for (int y = 0; y < png.height; ++y)
      for (int x = kPanelWidth; x < png.width; ++x) out.push_back(png.pixels[static_cast<size_t>(y * png.width + x)]);
    return out;
  };
  const std::string cad = std::string(AB_TEST_DATA_DIR) + "/cad_sample.step";
  const Png plain = shot(cad, "cad.png", false), hidden = shot(cad, "cad_hidden.png", true);
  ASSERT_EQ(plain.width, 900);
  EXPECT_EQ(picture(plain), picture(hidden));
  const Png net = shot(kExamples + "bicubic.obj", "obj.png", false),
            none = shot(kExamples + "bicubic.obj", "n.png", true);
  ASSERT_EQ(net.width, 900);
  EXPECT_NE(picture(net), picture(none));
  // A small control mesh shows its cage; a dense one (2304 faces) opens without it, as with --hide-net.
  const Png cage = shot(kExamples + "quad_mesh.obj", "q.png", false),
            bare = shot(kExamples + "quad_mesh.obj", "qn.png", true);
  EXPECT_NE(picture(cage), picture(bare));
  std::ostringstream dense;
  for (int j = 0; j <= 48; ++j)
    for (int i = 0; i <= 48; ++i) dense << "v " << i << " " << j << " " << 0.2 * std::sin(0.3 * i + 0.2 * j) << "\n";
  for (int j = 0; j < 48; ++j)
    for (int i = 0; i < 48; ++i)
      dense << "f " << j * 49 + i + 1 << " " << j * 49 + i + 2 << " " << (j + 1) * 49 + i + 2 << " "
            << (j + 1) * 49 + i + 1 << "\n";
  const std::string denseMesh = writeFile(dir, "dense.obj", dense.str());
  EXPECT_EQ(picture(shot(denseMesh, "d.png", false)), picture(shot(denseMesh, "dn.png", true)));
}

TEST(ViewCli, PickAtStartPrintsWhatPickPrints) {
  const auto dir = scratchDir();
  const std::string shot = (dir / "view.png").string();
  const int pictureWidth = 900 - kPanelWidth, height = 600;
  for (const std::string& input : {kExamples + "torus_2x2.scene.json", kExamples + "sphere.obj"}) {
    SCOPED_TRACE(input);
    const CliResult v = runCliWith(kXvfb, {"view", input, "--width", "900", "--height", "600", "--screenshot", shot,
                                           "--frames", "1", "--pick", "120,350"});
    ASSERT_EQ(v.status, 0) << v.err;
    const CliResult p = runCli({"pick", input, "--width", std::to_string(pictureWidth), "--height",
                                std::to_string(height), "--pixel", "120,350"});
    ASSERT_EQ(p.status, 0) << p.err;
    const nlohmann::json viewed = nlohmann::json::parse(v.out), picked = nlohmann::json::parse(p.out);
    EXPECT_TRUE(picked["hit"].get<bool>());
    EXPECT_EQ(viewed, picked);
  }
}

TEST(ViewCli, PickListExportsWhatPickPrints) {
  const auto dir = scratchDir();
  const std::string csv = (dir / "picks.csv").string();
  const std::string input = kExamples + "torus_2x2.scene.json";
  const CliResult v = runCliWith(
      kXvfb, {"view", input, "--width", "900", "--height", "600", "--screenshot", (dir / "view.png").string(),
              "--frames", "1", "--pick", "120,350", "--pick", "260,300", "--pick", "2,2", "--save-picks", csv});
  ASSERT_EQ(v.status, 0) << v.err;
  const CliResult p = runCli({"pick", input, "--width", std::to_string(900 - kPanelWidth), "--height", "600", "--pixel",
                              "120,350", "--pixel", "260,300", "--pixel", "2,2", "--format", "csv"});
  ASSERT_EQ(p.status, 0) << p.err;
  std::ifstream in(csv);
  const std::string saved((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(saved, p.out);
  EXPECT_EQ(std::count(saved.begin(), saved.end(), '\n'), 4);  // header and three picks
}

TEST(ViewCli, SavedSceneRendersThePictureTheViewerShows) {
  const auto dir = scratchDir();
  const std::string scene = (dir / "saved.scene.json").string(), shown = (dir / "shown.png").string(),
                    rendered = (dir / "rendered.png").string();
  const CliResult v = runCliWith(
      kXvfb, {"view", kExamples + "bicubic_2x2.scene.json", "--width", "700", "--height", "400", "--screenshot",
              (dir / "window.png").string(), "--frames", "1", "--save-scene", scene, "--save-png", shown});
  ASSERT_EQ(v.status, 0) << v.err;
  // The saved scene has the picture's size, so `render` needs no --width/--height.
  const CliResult r = runCli({"render", scene, "-o", rendered});
  ASSERT_EQ(r.status, 0) << r.err;
  const Png a = readPng(shown), b = readPng(rendered);
  EXPECT_EQ(a.width, 700 - kPanelWidth);
  EXPECT_EQ(a.height, 400);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.pixels, b.pixels);
}

// Level of detail while the camera moves: a scripted orbit step makes frame 1 a moving frame, which shows
// the interpolated mode (--motion-lod interpolated, the default) or the scene's own exact picture (off);
// once the camera rests (--settle) the picture is the exact one again; half resolution shows 2 x 2 blocks. Each is
// compared pixel for pixel with `render` of the saved scene (the same camera), with "evaluation" set to what that frame
// should show; a pick during the motion is the exact `pick` record of that camera.
TEST(ViewCli, MovingCameraShowsTheInterpolatedPictureThenTheExactOne) {
  const auto dir = scratchDir();
  auto view = [&](const std::string& tag, std::vector<std::string> extra) {
    std::vector<std::string> args = {"view",         kExamples + "torus_2x2.scene.json",
                                     "--width",      "900",
                                     "--height",     "600",
                                     "--orbit",      "7",
                                     "--frames",     "1",
                                     "--screenshot", (dir / (tag + ".window.png")).string(),
                                     "--save-png",   (dir / (tag + ".png")).string(),
                                     "--save-scene", (dir / (tag + ".scene.json")).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = runCliWith(kXvfb, args);
    EXPECT_EQ(r.status, 0) << r.err;
    return r;
  };
  // `render` of a saved scene, with its evaluation mode replaced.
  auto render = [&](const std::string& tag, const std::string& evaluation) {
    const std::string scene = (dir / (tag + ".scene.json")).string();
    std::ifstream in(scene);
    nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["evaluation"], "exact");
    j["evaluation"] = evaluation;
    const std::string edited = writeFile(dir, tag + "." + evaluation + ".scene.json", j.dump(2));
    const std::string out = (dir / (tag + "." + evaluation + ".png")).string();
    const CliResult r = runCli({"render", edited, "-o", out});
    EXPECT_EQ(r.status, 0) << r.err;
    return readPng(out);
  };
  const CliResult moving = view("moving", {"--pick", "120,350"});
  view("settled", {"--settle"});
  view("off", {"--motion-lod", "off"});
  const Png shownMoving = readPng((dir / "moving.png").string()),
            shownSettled = readPng((dir / "settled.png").string()), shownOff = readPng((dir / "off.png").string());
  const Png interpolated = render("moving", "interpolated"), exact = render("settled", "exact"),
            exactOff = render("off", "exact");
  ASSERT_EQ(shownMoving.width, 900 - kPanelWidth);
  EXPECT_EQ(shownMoving.pixels, interpolated.pixels);
  EXPECT_EQ(shownSettled.pixels, exact.pixels);
  EXPECT_EQ(shownOff.pixels, exactOff.pixels);
  // The three runs saw one camera (one orbit step), and the moving frame was not the exact one.
  EXPECT_EQ(exact.pixels, exactOff.pixels);
  const auto differing = [](const Png& a, const Png& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i) n += a.pixels[i] != b.pixels[i];
    return n;
  };
  EXPECT_GT(differing(shownMoving, shownSettled), 100u);
  // Half resolution: every 2 x 2 block of the viewport one colour, the picture not the exact one; the legend
  // panel right of the viewport is the settled picture's in every mode (ranges do not change on refinement).
  view("half", {"--motion-lod", "half"});
  const Png half = readPng((dir / "half.png").string());
  ASSERT_EQ(half.pixels.size(), shownSettled.pixels.size());
  EXPECT_GT(differing(half, shownSettled), 100u);
  const int viewportWidth = 390;  // 520 px picture less the legend panel
  size_t unevenBlocks = 0;
  for (int y = 0; y + 1 < half.height; y += 2)
    for (int x = 0; x + 1 < viewportWidth; x += 2) {
      const unsigned* p = &half.pixels[static_cast<size_t>(y * half.width + x)];
      unevenBlocks += p[0] != p[1] || p[0] != p[half.width] || p[0] != p[half.width + 1];
    }
  EXPECT_EQ(unevenBlocks, 0u);
  for (const Png* shown : {&shownMoving, &half, &shownOff})
    for (int y = 0; y < shown->height; ++y)
      for (int x = viewportWidth; x < shown->width; ++x)
        ASSERT_EQ(shown->pixels[static_cast<size_t>(y * shown->width + x)],
                  shownSettled.pixels[static_cast<size_t>(y * shown->width + x)])
            << "legend pixel " << x << "," << y;
  // The pick of the moving frame: what `pick` prints for that pixel with the exact scene of that camera.
  const CliResult p = runCli({"pick", (dir / "moving.scene.json").string(), "--pixel", "120,350"});
  ASSERT_EQ(p.status, 0) << p.err;
  const nlohmann::json viewed = nlohmann::json::parse(moving.out), picked = nlohmann::json::parse(p.out);
  EXPECT_TRUE(picked["hit"].get<bool>());
  EXPECT_EQ(viewed, picked);
}

TEST(ViewCli, PickOutsideThePictureIsBadInput) {
  for (const std::string pick : {"520,10", "10,600", "1.5,3"}) {
    const CliResult r = runCliWith(kXvfb, {"view", kExamples + "sphere.obj", "--width", "900", "--height", "600",
                                           "--screenshot", (scratchDir() / "x.png").string(), "--pick", pick});
    EXPECT_EQ(r.status, 2) << pick;
    EXPECT_NE(r.err.find("--pick"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(ViewCli, NoDisplayIsOneLineAndStatus2) {
  const CliResult r = runCliWith({"env", "-u", "DISPLAY", "-u", "WAYLAND_DISPLAY"},
                                 {"view", kExamples + "sphere.obj", "--screenshot", (scratchDir() / "x.png").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("display"), std::string::npos) << r.err;
}

// The paper's planar bicubic "polygon" surface (7 x 7 net on an uneven rectangular grid in z = 0, knots
// 0 0 0 0 0.2 0.45 0.6 1 1 1 1 in u and v) and a scene with an explicit camera, so both runs see one view.
std::string writePolygonScene(const std::filesystem::path& dir) {
  std::ostringstream obj;
  const double xs[] = {0, 0.5, 1.5, 2, 3.5, 4, 5}, ys[] = {0, 1, 1.5, 2.5, 3, 4.5, 5};
  for (double y : ys)
    for (double x : xs) obj << "v " << x << " " << y << " 0\n";
  obj << "cstype bspline\ndeg 3 3\nsurf 0 1 0 1";
  for (int k = 1; k <= 49; ++k) obj << " " << k;
  obj << "\nparm u 0 0 0 0 0.2 0.45 0.6 1 1 1 1\nparm v 0 0 0 0 0.2 0.45 0.6 1 1 1 1\nend\n";
  writeFile(dir, "polygon.obj", obj.str());
  return writeFile(dir, "polygon.scene.json", R"({"surface": "polygon.obj",
    "attributes": ["suv", "su", "sv", "H"], "layout": {"cells": [["suv", "su"], ["sv", "H"]]},
    "tiling": {"blocks": [5, 5]}, "lens": {"size": 0.8},
    "camera": {"eye": [2.5, -3.5, 7.5], "target": [2.5, 2.3, 0], "fov": 40},
    "image": {"width": 520, "height": 420, "legend": false}})");
}

// A scripted drag of corner (0,0) and a move of corner (6,6) change the picture only where the moved basis
// functions N_0(u)N_0(v) (support [0, 0.2)^2) and N_6(u)N_6(v) (support (0.6, 1]^2) are non-zero: every
// changed pixel is picked (in the scene before or after the edit) at a (u,v) inside those supports.
TEST(ViewCli, ScriptedDragChangesThePictureOnlyInsideTheMovedSupport) {
  const auto dir = scratchDir();
  const std::string scene = writePolygonScene(dir);
  auto run = [&](const std::string& tag, std::vector<std::string> extra) {
    std::vector<std::string> args = {"view",
                                     scene,
                                     "--width",
                                     "900",
                                     "--height",
                                     "420",
                                     "--freeze-ranges",
                                     "--screenshot",
                                     (dir / (tag + ".window.png")).string(),
                                     "--frames",
                                     "1",
                                     "--save-png",
                                     (dir / (tag + ".png")).string(),
                                     "--save-scene",
                                     (dir / (tag + ".scene.json")).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = runCliWith(kXvfb, args);
    EXPECT_EQ(r.status, 0) << r.err;
  };
  run("before", {});
  run("after", {"--drag", "0,0,0,-70", "--move", "6,6,0,0,-0.8", "--save-obj", (dir / "after.obj").string()});
  const Png a = readPng((dir / "before.png").string()), b = readPng((dir / "after.png").string());
  ASSERT_EQ(a.width, 900 - kPanelWidth);
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  std::vector<std::string> changed;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const unsigned p = a.pixels[static_cast<size_t>(y * a.width + x)],
                     q = b.pixels[static_cast<size_t>(y * a.width + x)];
      int diff = 0;
      for (int shift : {0, 8, 16}) diff = std::max(diff, std::abs(int((p >> shift) & 255) - int((q >> shift) & 255)));
      if (diff > 0) changed.push_back(std::to_string(x) + "," + std::to_string(y));
    }
  std::cout << "[ changed  ] " << changed.size() << " of " << a.pixels.size() << " pixels\n";
  ASSERT_GT(changed.size(), 2000u);
  // At most ~4000 of them (evenly spread) keep the pick command line short.
  if (changed.size() > 4000) {
    std::vector<std::string> some;
    const size_t stride = (changed.size() + 3999) / 4000;
    for (size_t k = 0; k < changed.size(); k += stride) some.push_back(changed[k]);
    changed.swap(some);
  }
  // Every changed pixel, picked in both scenes (the after scene names the saved after.obj).
  auto picks = [&](const std::string& tag) {
    std::vector<std::string> args = {"pick", (dir / (tag + ".scene.json")).string()};
    for (const std::string& px : changed) args.insert(args.end(), {"--pixel", px});
    const CliResult r = runCli(args);
    EXPECT_EQ(r.status, 0) << r.err;
    std::vector<nlohmann::json> out;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) out.push_back(nlohmann::json::parse(line));
    return out;
  };
  const auto before = picks("before"), after = picks("after");
  ASSERT_EQ(before.size(), changed.size());
  ASSERT_EQ(after.size(), changed.size());
  constexpr double kMargin = 0.01;  // one pixel of (u,v) at this view, for edge antialiasing of lens borders
  auto inSupport = [&](const nlohmann::json& j) {
    if (!j["hit"].get<bool>()) return false;
    const double u = j["u"].get<double>(), v = j["v"].get<double>();
    return (u < 0.2 + kMargin && v < 0.2 + kMargin) || (u > 0.6 - kMargin && v > 0.6 - kMargin);
  };
  int outside = 0;
  for (size_t k = 0; k < changed.size(); ++k)
    if (!inSupport(before[k]) && !inSupport(after[k])) {
      if (++outside <= 5)
        ADD_FAILURE() << "pixel " << changed[k] << " changed outside the support: " << after[k].dump();
    }
  EXPECT_EQ(outside, 0);
}

}  // namespace
}  // namespace ab::test
