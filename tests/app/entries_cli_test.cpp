// The catalogue's derived attributes through the CLI: `probe SCENE.json` prints every scene entry the record
// does not hold under its label (draft with its pull direction, rmin, rmax, a relabelled entry), against the
// closed forms of the sphere and the torus; an infinite radius is null in JSON and inf in CSV; `pick` adds
// the same keys; `export SCENE.json` writes them as columns; a bad pull direction is one line, exit 2.
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace ab::test {
namespace {

const std::string kExamples = std::string(AB_SOURCE_DIR) + "/examples/";

std::string sceneWith(const std::string& surface, const std::string& entries, const std::string& rest = "") {
  return R"({"surface": ")" + kExamples + surface + R"(", "attributes": [)" + entries + "]" + rest + "}";
}

TEST(EntriesCli, ProbeSceneAddsEveryEntryUnderItsLabel) {
  const auto dir = scratchDir();
  const std::string scene = writeFile(
      dir, "s.scene.json", sceneWith("sphere.obj", R"("K", {"name": "draft", "pull": [0, 0, 5]}, "rmin", "rmax",
                 {"name": "draft", "label": "side", "pull": [1, 0, 0]})"));
  const CliResult r = runCli({"probe", scene, "--uv", "0.1,0.3", "--uv", "0.7,0.8"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<nlohmann::json> records = jsonRecords(r.out);
  ASSERT_EQ(records.size(), 2u);
  constexpr double kDegrees = 180.0 / std::numbers::pi;
  for (const nlohmann::json& j : records) {
    const std::vector<double> p = j["point"].get<std::vector<double>>();
    // The unit sphere with outward normal N = p: draft is the latitude against z, asin(x) against x.
    EXPECT_NEAR(j["draft"].get<double>(), kDegrees * std::asin(p[2]), 1e-6);
    EXPECT_NEAR(j["side"].get<double>(), kDegrees * std::asin(p[0]), 1e-6);
    EXPECT_NEAR(j["rmin"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(j["rmax"].get<double>(), 1.0, 1e-9);
    EXPECT_FALSE(j.contains("zebra"));
  }
}

TEST(EntriesCli, AnInfiniteRadiusIsNullInJsonAndInfInCsv) {
  const auto dir = scratchDir();
  // The torus's top circle (v = 0.25, u any) curves only around the tube: the parallel direction is flat.
  const std::string scene = writeFile(dir, "t.scene.json", sceneWith("torus.obj", R"("rmin", "rmax")"));
  const CliResult json = runCli({"probe", scene, "--uv", "0.1,0.25"});
  ASSERT_EQ(json.status, 0) << json.err;
  const nlohmann::json j = jsonRecords(json.out).at(0);
  EXPECT_TRUE(j["rmax"].is_null()) << json.out;
  EXPECT_NEAR(j["rmin"].get<double>(), 1.0, 1e-9);
  const CliResult csv = runCli({"probe", scene, "--uv", "0.1,0.25", "--format", "csv"});
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_NE(csv.out.find(",k2,rmin,rmax,"), std::string::npos) << csv.out;
  EXPECT_NE(csv.out.find(",inf,"), std::string::npos) << csv.out;
}

TEST(EntriesCli, PickAndExportCarryTheEntries) {
  const auto dir = scratchDir();
  const std::string scene = writeFile(dir, "s.scene.json",
                                      sceneWith("sphere.obj", R"({"name": "draft", "label": "up"}, "rmin")",
                                                R"(, "layout": {"cells": [["up"]]}, "lens": {"size": 1.0})"));
  const CliResult pick = runCli({"pick", scene, "--pixel", "300,250", "--width", "640", "--height", "480"});
  ASSERT_EQ(pick.status, 0) << pick.err;
  const nlohmann::json j = jsonRecords(pick.out).at(0);
  ASSERT_TRUE(j["hit"].get<bool>());
  const std::vector<double> p = j["point"].get<std::vector<double>>();
  EXPECT_NEAR(j["up"].get<double>(), 180.0 / std::numbers::pi * std::asin(p[2]), 1e-6);
  EXPECT_EQ(j["attribute"], "up");
  EXPECT_NEAR(j["shown"].get<double>(), j["up"].get<double>(), 1e-9) << "the shown value is the exact draft";
  const std::string csv = (dir / "grid.csv").string();
  const CliResult e = runCli({"export", scene, "-o", csv, "--grid", "3,3"});
  ASSERT_EQ(e.status, 0) << e.err;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_NE(header.find("up"), std::string::npos) << header;
  EXPECT_NE(header.find("rmin"), std::string::npos) << header;
}

TEST(EntriesCli, ABadPullDirectionIsOneLineExit2) {
  const auto dir = scratchDir();
  const std::string scene =
      writeFile(dir, "bad.scene.json", sceneWith("sphere.obj", R"({"name": "draft", "pull": [0, 0, 0]})"));
  const std::string png = (dir / "x.png").string();
  const CliResult r = runCli({"render", scene, "-o", png});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, scene + ":1: 'pull' must be a direction of finite, nonzero length\n");
  EXPECT_FALSE(std::filesystem::exists(png));
}

}  // namespace
}  // namespace ab::test
