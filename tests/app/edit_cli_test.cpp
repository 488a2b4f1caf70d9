// `attrblocks edit`: scripted edits change the surface as the closed form of the moved basis function says
// (probe on the output), apply in command-line order, keep the shape under knot insertion, and bad input
// gets one line `FILE: message`, exit status 2 and no output file.
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ab::test {
namespace {

const std::string kBicubic = std::string(AB_SOURCE_DIR) + "/examples/bicubic.obj";

nlohmann::json probe(const std::string& file, double u, double v, int face = 0) {
  CliResult r =
      runCli({"probe", file, "--face", std::to_string(face), "--uv", std::to_string(u) + "," + std::to_string(v)});
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// examples/bicubic.obj: 5 x 5 bicubic, knots 0 0 0 0 1 2 2 2 2, so N_0(t) = (1 - t)^3 on [0, 1) and 0 beyond.
TEST(EditCli, MovedCornerFollowsItsBasisFunctionAndInsertionKeepsTheShape) {
  const auto dir = scratchDir();
  const std::string out = (dir / "edited.obj").string();
  CliResult r = runCli(
      {"edit", kBicubic, "--move", "0,0,0,0,0.5", "--insert-knot", "u,0.5", "--insert-knot", "v,1.5", "-o", out});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (auto [u, v] : {std::pair{0.25, 0.25}, {0.5, 0.8}, {0.9, 0.1}}) {
    auto a = probe(kBicubic, u, v), b = probe(out, u, v);
    const double n0 = std::pow(1 - u, 3) * std::pow(1 - v, 3);
    EXPECT_NEAR(b["point"][2].get<double>() - a["point"][2].get<double>(), 0.5 * n0, 1e-12) << u << "," << v;
    EXPECT_NEAR(b["point"][0].get<double>(), a["point"][0].get<double>(), 1e-12);
  }
  for (auto [u, v] : {std::pair{1.5, 0.3}, {0.3, 1.7}, {1.2, 1.9}}) {
    auto a = probe(kBicubic, u, v), b = probe(out, u, v);
    for (const char* key : {"point", "su", "sv", "suu", "suv", "svv"}) {
      const double x = a[key].is_array() ? a[key][2].get<double>() : a[key].get<double>();
      const double y = b[key].is_array() ? b[key][2].get<double>() : b[key].get<double>();
      EXPECT_NEAR(x, y, 1e-12 * std::max(1.0, std::abs(x))) << key << " at " << u << "," << v;
    }
  }
  const std::string text = slurp(out);
  EXPECT_NE(text.find("parm u 0 0 0 0 0.5 1 2 2 2 2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("parm v 0 0 0 0 1 1.5 2 2 2 2\n"), std::string::npos) << text;
}

TEST(EditCli, EditsApplyInCommandLineOrder) {
  const auto dir = scratchDir();
  const std::string a = (dir / "a.obj").string(), b = (dir / "b.obj").string();
  ASSERT_EQ(runCli({"edit", kBicubic, "--move", "1,0,0,0,1", "--insert-knot", "u,0.5", "-o", a}).status, 0);
  ASSERT_EQ(runCli({"edit", kBicubic, "--insert-knot", "u,0.5", "--move", "1,0,0,0,1", "-o", b}).status, 0);
  // Moving point 1 before the insertion moves the original N_1; after it, the new (narrower) N_1.
  EXPECT_NE(probe(a, 0.8, 0.1)["point"][2].get<double>(), probe(b, 0.8, 0.1)["point"][2].get<double>());
}

TEST(EditCli, WeightMakesTheSurfaceRationalAndPullsItToThePoint) {
  const auto dir = scratchDir();
  const std::string out = (dir / "w.obj").string();
  ASSERT_EQ(runCli({"edit", kBicubic, "--weight", "2,2,50", "-o", out}).status, 0);
  EXPECT_NE(slurp(out).find("cstype rat bspline"), std::string::npos);
  auto before = probe(kBicubic, 1.0, 1.0), after = probe(out, 1.0, 1.0);
  // The centre point (0, 0, 0) attracts S(1,1); with weight 50 it is much closer than before.
  EXPECT_LT(std::abs(after["point"][2].get<double>()), 0.2 * std::abs(before["point"][2].get<double>()) + 1e-9);
}

void expectRejected(const std::vector<std::string>& args, const std::string& out, const std::string& file,
                    const std::string& part) {
  CliResult r = runCli(args);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind(file + ":", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << out;
}

TEST(EditCli, BadInputIsOneLineAndWritesNothing) {
  const auto dir = scratchDir();
  const std::string out = (dir / "out.obj").string();
  expectRejected({"edit", kBicubic, "--move", "5,0,0,0,1", "-o", out}, out, kBicubic, "outside the 5 x 5 net");
  expectRejected({"edit", kBicubic, "--move", "0,0,0,0,1", "--weight", "1,1,0", "-o", out}, out, kBicubic,
                 "not positive");
  expectRejected({"edit", kBicubic, "--insert-knot", "u,2", "-o", out}, out, kBicubic, "not inside the domain");
  expectRejected({"edit", kBicubic, "--insert-knot", "w,1", "-o", out}, out, kBicubic, "must be u or v");
  expectRejected({"edit", kBicubic, "--move", "0,0,1", "-o", out}, out, kBicubic, "--move");
  expectRejected({"edit", kBicubic, "--remove-knot", "u,1", "-o", out}, out, kBicubic, "cannot be removed");
  const std::string png = (dir / "out.png").string();
  expectRejected({"edit", kBicubic, "-o", png}, png, png, "must be an OBJ file");
  // Two surfaces: --face chooses; without it the command refuses.
  const std::string two = (dir / "two.obj").string();
  ASSERT_EQ(runCli({"edit", kBicubic, "-o", two}).status, 0);
  std::string text = slurp(two);
  std::ofstream(two, std::ios::app) << text;  // the same 25 vertices and block again: indices 1..25 still valid
  expectRejected({"edit", two, "--move", "0,0,0,0,1", "-o", out}, out, two, "--face");
  CliResult r = runCli({"edit", two, "--face", "1", "--move", "0,0,0,0,1", "-o", out});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(probe(out, 0.0, 0.0, 0)["point"][2].get<double>(), 0.0);
  EXPECT_EQ(probe(out, 0.0, 0.0, 1)["point"][2].get<double>(), 1.0);
}

// The OBJ specification's Example 9 (vp, curv, curv2, sp, a trimmed rational surface) with a polygon face,
// a group and two more surfaces after it: one by absolute indices of vertices defined after the edited
// block (renumbered by the inserted points), one by relative indices of the edited face's own original
// vertices (renumbered the other way). Every statement edit does not change is kept; the other surfaces
// are the same surfaces.
TEST(EditCli, KeepsEveryStatementItDoesNotEdit) {
  const auto dir = scratchDir();
  std::string text = slurp(std::string(AB_SOURCE_DIR) + "/tests/data/obj_spec_example9.obj");
  text += "g extra\nf 6 7 8\nf -3 -2 -1\n";
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) text += "v " + std::to_string(5 + i) + " " + std::to_string(j) + " 0.5\n";
  text += "cstype bspline\ndeg 1 1\nsurf 0 1 0 1 15 16 17 18\nparm u 0 0 1 1\nparm v 0 0 1 1\nend\n";
  text +=
      "cstype rat bspline\ndeg 2 2\nsurf -1.0 2.5 -2.0 2.0 -13 -12 -11 -10 -9 -8 -7 -6 -5\n"
      "parm u -1.00 -1.00 -1.00 2.50 2.50 2.50\nparm v -2.00 -2.00 -2.00 2.00 2.00 2.00\nend\n";
  const std::string in = writeFile(dir, "example9.obj", text), out = (dir / "edited.obj").string();
  const CliResult r = runCli({"edit", in, "--face", "0", "--insert-knot", "u,0.5", "-o", out});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string written = slurp(out);
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("surf", 0) == 0 || line.rfind("parm", 0) == 0 ||
        line.rfind("f ", 0) == 0)
      continue;
    EXPECT_NE(written.find(line + "\n"), std::string::npos) << "lost: " << line;
  }
  EXPECT_NE(written.find("f 6 7 8\n"), std::string::npos) << written;        // before the inserted points
  EXPECT_NE(written.find("f -15 -14 -13\n"), std::string::npos) << written;  // still vertices 12..14
  for (double u : {-0.5, 1.0, 2.2})
    for (double v : {-1.5, 0.3})
      for (int face : {0, 2})
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(probe(out, u, v, face)["point"][k].get<double>(), probe(in, u, v, face)["point"][k].get<double>(),
                      1e-12);
  EXPECT_EQ(probe(out, 0.3, 0.6, 1)["point"], probe(in, 0.3, 0.6, 1)["point"]);
}

}  // namespace
}  // namespace ab::test
