// Non-geometric attributes through the CLI: `probe SCENE.json` adds one key per `samples` or `reference`
// entry, with values checked against closed forms (IDW exact at a sample, constant samples, the signed
// distance between parallel planes), and bad sample files give one-line FILE:LINE errors with exit 2.
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace ab::test {
namespace {

// Bilinear patch: the plane z = height over [0,1]^2, Su x Sv along +z.
std::string planeObj(double height) {
  std::ostringstream s;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) s << "v " << i << " " << j << " " << height << "\n";
  s << "cstype bspline\ndeg 1 1\nsurf 0 1 0 1 1 2 3 4\nparm u 0 0 1 1\nparm v 0 0 1 1\nend\n";
  return s.str();
}

struct Fixture {
  std::filesystem::path dir = scratchDir();
  std::string scene;
  Fixture(const std::string& samples, const std::string& column = "T") {
    writeFile(dir, "plane.obj", planeObj(0.0));
    writeFile(dir, "rest.obj", planeObj(0.25));
    writeFile(dir, "temp.csv", samples);
    scene = writeFile(dir, "s.scene.json",
                      "{\"surface\": \"plane.obj\", \"attributes\": [\"K\",\n"
                      "  {\"name\": \"T\", \"samples\": \"temp.csv\", \"column\": \"" +
                          column +
                          "\"},\n"
                          "  {\"name\": \"gap\", \"reference\": \"rest.obj\", \"scale\": 2.0}]}\n");
  }
};

TEST(SamplesCli, ProbeSceneAddsOneKeyPerNonGeometricAttribute) {
  Fixture f("x,y,z,T,S\n0.2,0.3,0.0,10,1\n0.8,0.3,0.0,20,1\n0.5,0.9,0.1,30,1\n");
  CliResult r = runCli({"probe", f.scene, "--uv", "0.2,0.3", "--uv", "0.5,0.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<nlohmann::json> rec = jsonRecords(r.out);
  ASSERT_EQ(rec.size(), 2u);
  EXPECT_DOUBLE_EQ(rec[0]["T"].get<double>(), 10.0);  // exact at a sample
  EXPECT_GT(rec[1]["T"].get<double>(), 10.0);
  EXPECT_LT(rec[1]["T"].get<double>(), 30.0);
  for (const auto& j : rec) EXPECT_NEAR(j["gap"].get<double>(), 2.0 * (0.0 - 0.25), 1e-12);
  EXPECT_FALSE(rec[0].contains("S"));  // only the columns the scene names

  CliResult csv = runCli({"probe", f.scene, "--uv", "0.2,0.3", "--format", "csv"});
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_NE(csv.out.find(",k2,T,gap,inside\n"), std::string::npos) << csv.out;
}

TEST(SamplesCli, ColumnSelectsTheValues) {
  Fixture f("x,y,z,T,S\n0.2,0.3,0.0,10,7\n0.8,0.3,0.0,20,7\n", "S");
  CliResult r = runCli({"probe", f.scene, "--point", "0.4,0.6,0.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["T"].get<double>(), 7.0);
  EXPECT_NEAR(j["distance"].get<double>(), 0.5, 1e-12);
}

TEST(SamplesCli, ParameterSamples) {
  Fixture f("face,u,v,T\n0,0.1,0.1,1\n0,0.9,0.9,3\n");
  CliResult r = runCli({"probe", f.scene, "--uv", "0.9,0.9", "--uv", "0.5,0.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::string a, b;
  std::getline(lines, a);
  std::getline(lines, b);
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(a)["T"].get<double>(), 3.0);
  EXPECT_NEAR(nlohmann::json::parse(b)["T"].get<double>(), 2.0, 1e-12);  // equidistant: the mean
}

void expectBadSamples(const std::string& csv, int line, const std::string& what, const std::string& column = "T") {
  Fixture f(csv, column);
  CliResult r = runCli({"probe", f.scene, "--uv", "0.5,0.5"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const std::string where = (f.dir / "temp.csv").string() + ":" + std::to_string(line) + ": ";
  EXPECT_EQ(r.err.rfind(where, 0), 0u) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(SamplesCli, BadSampleFilesGiveOneLineErrors) {
  expectBadSamples("x,y,z,S\n0,0,0,1\n", 1, "no column 'T'");
  expectBadSamples("x,y,z,T\n0,0,0,1\n0.5,0.5,0,warm\n", 3, "not a number: 'warm'");
  expectBadSamples("x,y,z,T\n# comment\n0,0,0,nan\n", 3, "not finite");
  expectBadSamples("x,y,z,T,T\n0,0,0,1,2\n", 1, "duplicated column 'T'");
  expectBadSamples("x,y,z,T\n0,0,0,1\n0,0,0\n", 3, "expected 4 fields, got 3");
  expectBadSamples("a,b,c,T\n0,0,0,1\n", 1, "header must start with x,y,z or face,u,v");
  expectBadSamples("face,u,v,T\n3,0.5,0.5,1\n", 2, "face 3 out of range");
}

TEST(SamplesCli, FarSampleWarnsWithTheProjectedDistance) {
  Fixture f("x,y,z,T\n0.5,0.5,0,1\n0.5,0.5,4,2\n");
  CliResult r = runCli({"probe", f.scene, "--uv", "0.5,0.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("temp.csv:3: warning: sample projected onto the surface from distance 4"), std::string::npos)
      << r.err;
  // The same sample written as a placed PLY and read back keeps its distance, and the warning.
  const std::string ply = (f.dir / "far.ply").string();
  const CliResult written = runCli({"samples", f.scene, "-o", ply});
  ASSERT_EQ(written.status, 0) << written.err;
  EXPECT_NE(written.err.find("temp.csv:3: warning"), std::string::npos) << written.err;
  const CliResult back = runCli({"samples", (f.dir / "plane.obj").string(), "--samples", ply, "-o", ply + "2"});
  ASSERT_EQ(back.status, 0) << back.err;
  EXPECT_NE(back.err.find(ply + ": vertex 1: warning: sample projected onto the surface from distance 4"),
            std::string::npos)
      << back.err;
}

// `samples SCENE -o projected.ply`: the scene's samples placed and written with OpenMesh; a scene that
// names the PLY instead of the CSV probes to the same values (the PLY's (face,u,v) are the projection's).
TEST(SamplesCli, SamplesCommandWritesAProjectedPlyThatScenesRead) {
  Fixture f("x,y,z,T,S\n0.2,0.3,0.125,10.123456789012345,1\n0.8,0.3,-0.5,20,2\n0.5,0.9,0.1,30,3\n");
  const std::string ply = (f.dir / "projected.ply").string();
  for (const std::vector<std::string>& extra : {std::vector<std::string>{}, {"--attribute", "T"}, {"--ascii"}}) {
    std::vector<std::string> args = {"samples", f.scene, "-o", ply};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = runCli(args);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["count"], 3);
    EXPECT_EQ(j["columns"], nlohmann::json::array({"T", "S"}));
    EXPECT_NEAR(j["max_distance"].get<double>(), 0.5, 1e-12);  // the plane z = 0
    EXPECT_NEAR(j["mean_distance"].get<double>(), (0.125 + 0.5 + 0.1) / 3.0, 1e-12);
  }
  std::string scene;
  {
    std::ifstream in(f.scene);
    scene.assign(std::istreambuf_iterator<char>(in), {});
  }
  scene.replace(scene.find("temp.csv"), 8, "projected.ply");
  const std::string plyScene = writeFile(f.dir, "ply.scene.json", scene);
  const std::vector<std::string> query = {"--uv", "0.2,0.3", "--uv", "0.5,0.5", "--uv", "0.75,0.125"};
  std::vector<std::string> a = {"probe", f.scene}, b = {"probe", plyScene};
  a.insert(a.end(), query.begin(), query.end());
  b.insert(b.end(), query.begin(), query.end());
  const CliResult fromCsv = runCli(a), fromPly = runCli(b);
  ASSERT_EQ(fromCsv.status, 0) << fromCsv.err;
  ASSERT_EQ(fromPly.status, 0) << fromPly.err;
  const std::vector<nlohmann::json> ra = jsonRecords(fromCsv.out), rb = jsonRecords(fromPly.out);
  ASSERT_EQ(ra.size(), 3u);
  ASSERT_EQ(rb.size(), 3u);
  EXPECT_EQ(ra[0]["T"].get<double>(), 10.123456789012345);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(ra[i]["T"], rb[i]["T"]) << i;

  // A surface file takes --samples; errors are one line with exit 2 and leave nothing behind.
  const std::string other = (f.dir / "other.ply").string();
  EXPECT_EQ(runCli({"samples", (f.dir / "plane.obj").string(), "--samples", (f.dir / "temp.csv").string(), "-o", other})
                .status,
            0);
  const CliResult noSamples = runCli({"samples", (f.dir / "plane.obj").string(), "-o", other + "2"});
  EXPECT_EQ(noSamples.status, 2);
  EXPECT_NE(noSamples.err.find("needs --samples FILE"), std::string::npos) << noSamples.err;
  const CliResult wrong = runCli({"samples", f.scene, "--attribute", "gap", "-o", other + "3"});
  EXPECT_EQ(wrong.status, 2);
  EXPECT_NE(wrong.err.find("no attribute 'gap' with \"samples\" (sample attributes: T)"), std::string::npos)
      << wrong.err;
  EXPECT_FALSE(std::filesystem::exists(other + "2"));
  EXPECT_FALSE(std::filesystem::exists(other + "3"));
}

}  // namespace
}  // namespace ab::test
