// `attrblocks render`: a PNG of the requested size appears (and frames with --frames), bad scenes give one
// line `SCENE:LINE: ...` and exit 2 without an output file.
#include "run_cli.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

namespace ab::test {
namespace {

const std::string kExamples = std::string(AB_SOURCE_DIR) + "/examples/";

// Width and height from a PNG's IHDR chunk.
std::pair<int, int> pngSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), 24);
  if (!in || h[1] != 'P' || h[2] != 'N' || h[3] != 'G') return {0, 0};
  auto be = [&](int at) { return (h[at] << 24) | (h[at + 1] << 16) | (h[at + 2] << 8) | h[at + 3]; };
  return {be(16), be(20)};
}

std::string sceneText(const std::string& extra) {
  return std::string(R"({"surface": ")") + kExamples + R"(torus.obj", "attributes": [{"name": "K"}, {"name": "H"}],
  "layout": {"cells": [["K", "H"]]}, )" +
         extra + "}";
}

TEST(RenderCli, WritesAPngOfTheRequestedSize) {
  const auto dir = scratchDir();
  for (const char* backend : {"gl", "cpu"}) {
    const std::string out = (dir / (std::string(backend) + ".png")).string();
    const CliResult r = runCli({"render", kExamples + "torus_2x2.scene.json", "-o", out, "--width", "200", "--height",
                                "120", "--backend", backend});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(pngSize(out), std::make_pair(200, 120));
  }
}

// `render -v` says for every attribute which range the colours span and by which rule. The bare control
// mesh gets the control-mesh default scene (K, H, k1, k2), a NURBS file K, H, su, sv; ranges of a manual
// scene say "manual".
TEST(RenderCli, VerbosePrintsEachAttributesRangeAndRule) {
  const auto dir = scratchDir();
  auto rangeLines = [&](const std::string& input) {
    const CliResult r =
        runCli({"render", input, "-o", (dir / "v.png").string(), "--width", "160", "--height", "120", "-v"});
    EXPECT_EQ(r.status, 0) << r.err;
    std::vector<std::string> lines;
    std::size_t at = 0;
    while ((at = r.err.find("attribute ", at)) != std::string::npos) {
      const std::size_t end = r.err.find('\n', at);
      lines.push_back(r.err.substr(at, end - at));
      at = end;
    }
    return lines;
  };
  const std::vector<std::string> nurbs = rangeLines(kExamples + "torus.obj");
  ASSERT_EQ(nurbs.size(), 4u);
  const char* names[] = {"K", "H", "su", "sv"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(nurbs[i].rfind(std::string("attribute ") + names[i] + " range [", 0), 0u) << nurbs[i];
    EXPECT_NE(nurbs[i].find("] (auto 2-98%)"), std::string::npos) << nurbs[i];
  }
  const std::vector<std::string> mesh = rangeLines(kExamples + "quad_mesh.obj");
  ASSERT_EQ(mesh.size(), 4u);
  EXPECT_EQ(mesh[2].rfind("attribute k1 range [", 0), 0u) << mesh[2];
  EXPECT_EQ(mesh[3].rfind("attribute k2 range [", 0), 0u) << mesh[3];
  const std::string manual = writeFile(
      dir, "m.scene.json",
      std::string(R"({"surface": ")") + kExamples + R"(torus.obj", "attributes": [{"name": "K", "range": [-1, 2]}]})");
  const std::vector<std::string> m = rangeLines(manual);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "attribute K range [-1, 2] (manual)");
}

// One flat rule (issue 30): K = 1 on the unit sphere is constant up to the round-off of its evaluation (the float
// vertex values differ from 1 by ~1e-7), which spread beyond the old 1e-9 "collapsed" test, so the diverging
// ramp's symmetric range made it [-1, 1]. Every data-derived range within 1e-6 of its magnitude is flat now, and so
// are |Su| of the offset tube (93.6705 +- 5e-6) and |Sv| = 1 there, whose two faces are both exact.
TEST(RenderCli, ConstantAttributesPrintFlat) {
  const auto dir = scratchDir();
  auto verbose = [&](const std::string& input) {
    const CliResult r =
        runCli({"render", input, "-o", (dir / "f.png").string(), "--width", "160", "--height", "120", "-v"});
    EXPECT_EQ(r.status, 0) << r.err;
    return r.err;
  };
  const std::string sphere = verbose(kExamples + "sphere.obj");
  EXPECT_NE(sphere.find("attribute K range [1, 1] (flat)\n"), std::string::npos) << sphere;
  EXPECT_NE(sphere.find("attribute H range [-1, -1] (flat)\n"), std::string::npos) << sphere;
  const std::string tube = verbose(std::string(AB_SOURCE_DIR) + "/tests/data/bug23171_tube_surf.igs");
  EXPECT_NE(tube.find("exact: 2 of 2 faces (exact mode, double)\n"), std::string::npos) << tube;
  EXPECT_NE(tube.find("attribute su range [93.6705, 93.6705] (flat)\n"), std::string::npos) << tube;
  EXPECT_NE(tube.find("attribute sv range [1, 1] (flat)\n"), std::string::npos) << tube;
}

// AB_EGL_DEVICE puts EGL devices before Mesa's surfaceless platform (for GPUs beside llvmpipe). Without a
// GPU either path reaches llvmpipe, and the picture must not change.
TEST(RenderCli, EglDevicePreferenceStillRenders) {
  const auto dir = scratchDir();
  const std::string a = (dir / "default.png").string(), b = (dir / "device.png").string();
  const std::vector<std::string> args = {
      "render", kExamples + "torus_2x2.scene.json", "--width", "160", "--height", "120", "-o"};
  std::vector<std::string> first = args, second = args;
  first.push_back(a);
  second.push_back(b);
  const CliResult r1 = runCli(first);
  const CliResult r2 = runCliWith({"env", "AB_EGL_DEVICE=1"}, second);
  ASSERT_EQ(r1.status, 0) << r1.err;
  ASSERT_EQ(r2.status, 0) << r2.err;
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(a), bytes(b));
}

TEST(RenderCli, FramesAreNumbered) {
  const auto dir = scratchDir();
  const std::string scene = writeFile(dir, "s.scene.json", sceneText(R"("lens": {"crawl": [1, 0]})"));
  const CliResult r = runCli({"render", scene, "-o", (dir / "f.png").string(), "--frames", "3", "--fps", "2", "--width",
                              "64", "--height", "48"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"f_0000.png", "f_0001.png", "f_0002.png"})
    EXPECT_EQ(pngSize((dir / name).string()).first, 64) << name;
  // Crawl moves the lenses: half a cell per frame here, so consecutive frames differ.
  auto bytes = [&](const char* name) {
    std::ifstream in(dir / name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_NE(bytes("f_0000.png"), bytes("f_0001.png"));
}

TEST(RenderCli, BadScenesNameFileAndLine) {
  const auto dir = scratchDir();
  struct Bad {
    std::string extra, words;
  };
  const Bad cases[] = {
      {R"("lens": {"size": 0.5},
  "lightning": true)",
       "unknown key 'lightning'"},
      {R"("background": "temperature")",
       "background 'temperature' is not 'shaded', 'none' or an attribute of 'attributes' (K, H)"},
      {R"("tiling": {"space": "screen"})", "bad tiling space"},
      {R"("faces": [0, 7])", "face 7 out of range"},
  };
  for (const Bad& b : cases) {
    const std::string scene = writeFile(dir, "bad.scene.json", sceneText(b.extra));
    const std::string out = (dir / "bad.png").string();
    const CliResult r = runCli({"render", scene, "-o", out});
    EXPECT_EQ(r.status, 2) << b.extra;
    EXPECT_EQ(r.err.rfind(scene + ":", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(b.words), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  // The line of the offending key: "lightning" sits on line 3 of the generated scene.
  const std::string scene = writeFile(dir, "bad.scene.json", sceneText(cases[0].extra));
  EXPECT_EQ(runCli({"render", scene, "-o", (dir / "x.png").string()}).err.rfind(scene + ":3: ", 0), 0u);
}

}  // namespace
}  // namespace ab::test
