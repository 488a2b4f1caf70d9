// What a new user hit (issue 15), one CLI test per item: subdivision tags in `info`, the OBJ
// specification's Example 9, every grid point in `export --grid` CSVs, a triangle cap that is a cap,
// bare file names for `view --save-scene`, PNG-only render outputs, a mistyped subcommand, option and scene
// messages, refused degenerate cameras, warnings for sub-pixel lenses and crawl-less frames, `render
// --scheme`, and the README's pick example landing on the surface.
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <unistd.h>

namespace ab::test {
namespace {

namespace fs = std::filesystem;
const std::string kExamples = std::string(AB_SOURCE_DIR) + "/examples/";
const std::string kData = std::string(AB_TEST_DATA_DIR) + "/";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int lineCount(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// The one-line bad-input contract: exit 2, one line on stderr containing `words`.
void expectOneLineError(const CliResult& r, const std::string& words) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
}

std::string torusScene(const std::string& extra) {
  return R"({"surface": ")" + kExamples + R"(torus.obj", "attributes": [{"name": "K"}, {"name": "H"}],
  "layout": {"cells": [["K", "H"]]}, "image": {"width": 160, "height": 120})" +
         (extra.empty() ? "" : ", " + extra) + "}";
}

TEST(NewUserCli, InfoCountsCreasesAndCornersAndWarnsOnUnsupportedTags) {
  const CliResult r = runCli({"info", kData + "catmark_cube_creases1.obj"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("creases: 12 edges\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("corners: 0 vertices\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("boundary: edges only\n"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const CliResult g = runCli({"info", kData + "catmark_grid_creases_corners.obj"});
  EXPECT_NE(g.out.find("creases: 4 edges\ncorners: 2 vertices\n"), std::string::npos) << g.out;

  const auto dir = scratchDir();
  const std::string quad = writeFile(dir, "tagged.obj",
                                     "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nt crease 2/1 0 1 4\n"
                                     "t facevaryingpropagatecorners 1/0 1\nt facevaryingpropagatecorners 1/0 0\n");
  const CliResult w = runCli({"info", quad});
  ASSERT_EQ(w.status, 0) << w.err;
  EXPECT_NE(w.out.find("creases: 1 edge\n"), std::string::npos) << w.out;
  EXPECT_EQ(w.err,
            "warning: " + quad + ":7: tag 'facevaryingpropagatecorners' ignored (face-varying data is not read)\n");
}

TEST(NewUserCli, CreasesChangeWhatProbeReports) {
  // The cube's top face centre: with the infinitely sharp (5.0 > the refinement depth) boundary creases of
  // its top face, the limit there is much closer to the flat control face (z = 1) than the smooth blob.
  const CliResult r = runCli({"probe", kData + "catmark_cube_creases1.obj", "--face", "0", "--uv", "0.5,0.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  const double z = nlohmann::json::parse(r.out)["point"][2].get<double>();
  EXPECT_GT(z, 0.9);
}

TEST(NewUserCli, ObjSpecExample9Reads) {
  const CliResult r = runCli({"probe", kData + "obj_spec_example9.obj", "--uv", "0.5,0"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lineCount(r.out), 1);
  const CliResult i = runCli({"info", kData + "obj_spec_example9.obj"});
  EXPECT_NE(i.out.find("faces: 1\n"), std::string::npos) << i.out;
}

TEST(NewUserCli, ExportGridWritesEveryPointWithAnInsideColumn) {
  const auto dir = scratchDir();
  const std::string csv = (dir / "g.csv").string();
  const CliResult r = runCli({"export", kData + "cad_sample.step", "-o", csv, "--grid", "5,4"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line.substr(line.rfind(',') + 1), "inside") << line;
  std::map<int, int> rowsPerFace;
  int inside = 0, outside = 0;
  while (std::getline(in, line)) {
    ++rowsPerFace[std::stoi(line.substr(0, line.find(',')))];
    const std::string flag = line.substr(line.rfind(',') + 1);
    ASSERT_TRUE(flag == "0" || flag == "1") << line;
    (flag == "1" ? inside : outside)++;
  }
  const CliResult info = runCli({"info", kData + "cad_sample.step", "--no-knots"});
  const int faces = std::stoi(info.out.substr(info.out.find("faces: ") + 7));
  ASSERT_EQ(static_cast<int>(rowsPerFace.size()), faces);
  for (const auto& [face, rows] : rowsPerFace) EXPECT_EQ(rows, 20) << "face " << face;
  EXPECT_GT(inside, 0);
  EXPECT_GT(outside, 0) << "a trimmed CAD part has grid points outside its trims";
}

// The face count of a binary PLY, from its header.
long plyFaces(const fs::path& p) {
  const std::string text = slurp(p);
  const size_t at = text.find("element face ");
  return at == std::string::npos ? -1 : std::stol(text.substr(at + 13));
}

TEST(NewUserCli, MaxTrianglesIsACap) {
  const auto dir = scratchDir();
  for (const char* cap : {"100", "500", "2000"}) {
    const fs::path ply = dir / (std::string(cap) + ".ply");
    const CliResult r = runCli({"export", kExamples + "torus.obj", "-o", ply.string(), "--max-triangles", cap});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_LE(plyFaces(ply), std::stol(cap));
    EXPECT_GT(plyFaces(ply), std::stol(cap) / 4) << "the cap should not coarsen far below itself";
  }
  const fs::path tiny = dir / "tiny.ply";
  const CliResult r = runCli({"export", kExamples + "torus.obj", "-o", tiny.string(), "--max-triangles", "10"});
  expectOneLineError(r, "--max-triangles: a cap of 10 triangles is below the ");
  EXPECT_FALSE(fs::exists(tiny));
}

TEST(NewUserCli, ViewSavesASceneUnderABareFileName) {
  const auto dir = scratchDir();
  const std::vector<std::string> xvfb = {"env",
                                         "-C",
                                         dir.string(),
                                         "xvfb-run",
                                         "-a",
                                         "-n",
                                         std::to_string(900 + ::getpid() % 90),
                                         "-s",
                                         "-screen 0 1024x768x24"};
  const CliResult v = runCliWith(xvfb, {"view", kExamples + "torus.obj", "--screenshot", "shot.png", "--frames", "1",
                                        "--save-scene", "rel.scene.json"});
  ASSERT_EQ(v.status, 0) << v.err;
  ASSERT_TRUE(fs::exists(dir / "rel.scene.json"));
  const CliResult r = runCli({"render", (dir / "rel.scene.json").string(), "-o", (dir / "rel.png").string(), "--width",
                              "160", "--height", "120"});
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST(NewUserCli, RenderRefusesOutputsThatAreNotPng) {
  const auto dir = scratchDir();
  for (const std::string name : {"x.jpg", "x"}) {
    const fs::path out = dir / name;
    const CliResult r = runCli({"render", kExamples + "torus.obj", "-o", out.string()});
    expectOneLineError(r, out.string() + ": ");
    EXPECT_NE(r.err.find("expected .png"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  EXPECT_EQ(
      runCli({"render", kExamples + "torus.obj", "-o", (dir / "X.PNG").string(), "--width", "64", "--height", "48"})
          .status,
      0);
}

TEST(NewUserCli, UnknownSubcommandIsNamedWithTheClosestOne) {
  const CliResult r = runCli({"probee", kExamples + "torus.obj"});
  expectOneLineError(r, "unknown subcommand 'probee' (did you mean 'probe'?)");
  const CliResult far = runCli({"frobnicate"});
  expectOneLineError(far, "unknown subcommand 'frobnicate'");
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
}

TEST(NewUserCli, OptionAndSceneMessagesAreShortAndSpecific) {
  const auto dir = scratchDir();
  const CliResult fps =
      runCli({"render", kExamples + "torus.obj", "-o", (dir / "f.png").string(), "--frames", "2", "--fps", "0"});
  expectOneLineError(fps, "--fps: expected a positive number of frames per second, got '0'");
  EXPECT_LT(fps.err.size(), 160u) << fps.err;

  const CliResult uv = runCli({"probe", kExamples + "torus.obj", "--uv-file", dir.string()});
  expectOneLineError(uv, dir.string() + ": is a directory");

  const std::string black = writeFile(dir, "black.scene.json", torusScene(R"("background": "black")"));
  expectOneLineError(runCli({"render", black, "-o", (dir / "b.png").string()}),
                     "background 'black' is not 'shaded', 'none' or an attribute of 'attributes' (K, H)");

  const std::string ramp = writeFile(
      dir, "ramp.scene.json",
      R"({"surface": ")" + kExamples + R"(torus.obj", "attributes": [{"name": "K", "ramp": "viridis", "center": 0}]})");
  expectOneLineError(runCli({"render", ramp, "-o", (dir / "r.png").string()}), "BuRd");

  const std::string face = writeFile(dir, "face.scene.json", torusScene(R"("faces": [3])"));
  expectOneLineError(runCli({"render", face, "-o", (dir / "c.png").string()}), "(the model has 1 face)");
}

TEST(NewUserCli, DegenerateCameraIsRefused) {
  const auto dir = scratchDir();
  const std::string scene =
      writeFile(dir, "cam.scene.json", torusScene(R"("camera": {"eye": [1, 2, 3], "target": [1, 2, 3]})"));
  const CliResult r = runCli({"render", scene, "-o", (dir / "cam.png").string()});
  expectOneLineError(r, "'target' equals 'eye': the camera has no view direction");
  EXPECT_FALSE(fs::exists(dir / "cam.png"));
}

TEST(NewUserCli, SubPixelLensesAndCrawlLessFramesWarnOnce) {
  const auto dir = scratchDir();
  const std::string fine = writeFile(dir, "fine.scene.json", torusScene(R"("tiling": {"blocks": 100000})"));
  const CliResult r = runCli({"render", fine, "-o", (dir / "fine.png").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("warning: " + fine + ": lenses are about ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("px wide in a 160 x 120 picture (below a pixel"), std::string::npos) << r.err;

  const std::string normal = writeFile(dir, "normal.scene.json", torusScene(""));
  const CliResult quiet = runCli({"render", normal, "-o", (dir / "n.png").string()});
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_TRUE(quiet.err.empty()) << quiet.err;

  const CliResult frames = runCli({"render", normal, "-o", (dir / "fr.png").string(), "--frames", "3"});
  ASSERT_EQ(frames.status, 0) << frames.err;
  EXPECT_EQ(frames.err, "warning: " + normal +
                            ": --frames 3 without lens crawl ('lens': {'crawl': [cu, cv]}) writes identical frames\n");
  EXPECT_TRUE(fs::exists(dir / "fr_0002.png"));
}

TEST(NewUserCli, RenderTakesTheSchemeOption) {
  const auto dir = scratchDir();
  const std::string mesh = kExamples + "quad_mesh.obj";
  const fs::path a = dir / "catmark.png", b = dir / "bilinear.png";
  ASSERT_EQ(runCli({"render", mesh, "-o", a.string(), "--width", "160", "--height", "120"}).status, 0);
  const CliResult r =
      runCli({"render", mesh, "-o", b.string(), "--width", "160", "--height", "120", "--scheme", "bilinear"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(slurp(a), slurp(b)) << "a bilinear limit surface looks different from Catmull-Clark";
  EXPECT_EQ(runCli({"render", mesh, "-o", b.string(), "--scheme", "butterfly"}).status, 2);
}

// The README's pick example must land on the surface (it once hit the torus hole).
TEST(NewUserCli, ReadmePickExampleHitsTheSurface) {
  const std::string readme = slurp(std::string(AB_SOURCE_DIR) + "/README.md");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(readme, m, std::regex(R"(pick examples/torus\.obj --pixel (\d+),(\d+))")));
  const CliResult r = runCli({"pick", kExamples + "torus.obj", "--pixel", m[1].str() + "," + m[2].str()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::parse(r.out)["hit"].get<bool>()) << r.out;
}

}  // namespace
}  // namespace ab::test
