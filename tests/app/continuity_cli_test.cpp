// `attrblocks continuity`: the record keys of the CLI contract, two OBJ patches meeting at a prescribed
// tangent angle (g1angle recovered to 1e-9 degrees), a C1 double knot, CSV, and bad input (exit 2).
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace ab::test {
namespace {

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// Two bicubic patches: A over x in [-1, 0], B leaving the shared edge x = 0 (vertices 4, 8, 12, 16) along
// (cos a, 0, sin a). Interior rows carry a little wave so the patches are not planar.
std::string twoPatchObj(double degrees) {
  const double a = degrees * M_PI / 180.0;
  std::ostringstream s;
  s << "# two bicubic patches meeting at x = 0 with a tangent angle of " << degrees << " degrees\n";
  const double ys[] = {0.0, 0.3, 0.75, 1.0};
  for (int j = 0; j < 4; ++j)  // A: vertices 1..16
    for (double x : {-1.0, -0.6, -0.3, 0.0})
      s << "v " << number(x) << ' ' << number(ys[j]) << ' ' << number(x < -0.5 ? 0.1 * std::sin(3.0 * j + x) : 0.0)
        << '\n';
  for (int j = 0; j < 4; ++j)  // B: vertices 17..28, the rows' first point is A's last
    for (double t : {0.35, 0.7, 1.1})
      s << "v " << number(t * std::cos(a)) << ' ' << number(ys[j] + (t > 0.5 ? 0.05 * j : 0.0)) << ' '
        << number(t * std::sin(a) + (t > 0.5 ? 0.07 * std::cos(j + t) : 0.0)) << '\n';
  s << "cstype bspline\ndeg 3 3\nsurf 0 1 0 1";
  for (int i = 1; i <= 16; ++i) s << ' ' << i;
  s << "\nparm u 0 0 0 0 1 1 1 1\nparm v 0 0 0 0 1 1 1 1\nend\n";
  s << "surf 0 1 0 1";
  for (int j = 0; j < 4; ++j) {
    s << ' ' << 4 * (j + 1);
    for (int i = 0; i < 3; ++i) s << ' ' << 17 + 3 * j + i;
  }
  s << "\nparm u 0 0 0 0 1 1 1 1\nparm v 0 0 0 0 1 1 1 1\nend\n";
  return s.str();
}

std::vector<nlohmann::json> jsonLines(const std::string& out) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

TEST(ContinuityCli, TwoObjPatchesRecoverThePrescribedAngle) {
  const auto dir = scratchDir();
  for (double degrees : {0.0, 7.5, 33.0}) {
    const std::string file = writeFile(dir, "two.obj", twoPatchObj(degrees));
    const CliResult r = runCli({"continuity", file});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto lines = jsonLines(r.out);
    ASSERT_EQ(lines.size(), 2u) << r.out;  // the shared edge and the summary
    const nlohmann::json& e = lines[0];
    EXPECT_EQ(e["edge"], nlohmann::json::array({0, 1}));
    EXPECT_EQ(e["face"], 0);
    for (const char* key : {"multiplicity", "class", "c1jump", "c2jump", "c3jump", "g1angle", "g2jump", "where"})
      EXPECT_TRUE(e.contains(key)) << key;
    EXPECT_NEAR(e["g1angle"].get<double>(), degrees, 1e-9);
    EXPECT_EQ(e["orientation"], "same");
    EXPECT_NEAR(e["at"]["g1angle"][0].get<double>(), 1.0, 1e-12);  // on A's edge u = 1
    EXPECT_EQ(lines[1]["summary"], true);
    EXPECT_EQ(lines[1]["shared_edges"], 1);
    EXPECT_NEAR(lines[1]["g1angle"]["value"].get<double>(), degrees, 1e-9);
  }
}

TEST(ContinuityCli, DoubleKnotIsReportedC1WithKeysOfTheContract) {
  const auto dir = scratchDir();
  std::ostringstream s;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 6; ++i) s << "v " << i << ' ' << j << ' ' << ((i * 7 + j * 3) % 5) * 0.1 << '\n';
  s << "cstype bspline\ndeg 3 3\nsurf 0 2 0 1";
  for (int i = 1; i <= 24; ++i) s << ' ' << i;
  s << "\nparm u 0 0 0 0 1 1 2 2 2 2\nparm v 0 0 0 0 1 1 1 1\nend\n";
  const std::string file = writeFile(dir, "double.obj", s.str());
  const CliResult r = runCli({"continuity", file});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = jsonLines(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out;
  const nlohmann::json& k = lines[0];
  const char* keys[] = {"face",   "direction", "knot",    "multiplicity", "class", "c1jump",
                        "c2jump", "c3jump",    "g1angle", "g2jump",       "where"};
  for (const char* key : keys) EXPECT_TRUE(k.contains(key)) << key;
  EXPECT_EQ(k["direction"], "u");
  EXPECT_EQ(k["knot"], 1.0);
  EXPECT_EQ(k["multiplicity"], 2);
  EXPECT_EQ(k["class"], "C1");
  EXPECT_EQ(k["c1jump"], 0.0);
  EXPECT_GT(k["c2jump"].get<double>(), 1e-3);
  EXPECT_EQ(k["where"], k["at"]["c2jump"]);  // the leading defect is the second derivative's jump
  EXPECT_EQ(k["where"][0], 1.0);

  const CliResult csv = runCli({"continuity", file, "--format", "csv"});
  ASSERT_EQ(csv.status, 0) << csv.err;
  std::istringstream in(csv.out);
  std::string header, row, extra;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header,
            "face,other_face,direction,knot,multiplicity,class,c1jump,c2jump,c3jump,g1angle,g2jump,where_u,where_v");
  EXPECT_EQ(row.rfind("0,0,u,1,2,C1,0,", 0), 0u) << row;
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(header.begin(), header.end(), ','));
  EXPECT_FALSE(std::getline(in, extra));
}

TEST(ContinuityCli, CadFileReportsEachSharedBrepEdgeOnceAndFiltersByFace) {
  const std::string file = std::string(AB_TEST_DATA_DIR) + "/cad_sample.step";
  const CliResult r = runCli({"continuity", file});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = jsonLines(r.out);
  std::vector<int> edges;
  for (const nlohmann::json& j : lines) {
    if (!j.contains("brep_edge")) continue;
    edges.push_back(j["brep_edge"].get<int>());
    ASSERT_EQ(j["edge"].size(), 2u);
    EXPECT_LE(j["edge"][0].get<int>(), j["edge"][1].get<int>());
    EXPECT_EQ(j["face"], j["edge"][0]);
    EXPECT_TRUE(j.contains("where_other"));
    // 90 degrees (box edges, the cylinder through the box, the torus's caps) or 0 (seams).
    const double a = j["g1angle"].get<double>();
    EXPECT_TRUE(std::abs(a - 90.0) < 1e-6 || a < 1e-6) << j.dump();
  }
  std::sort(edges.begin(), edges.end());
  EXPECT_EQ(edges.size(), 19u);  // OCCT: 16 edges bound two faces, 3 are seams
  EXPECT_EQ(std::unique(edges.begin(), edges.end()), edges.end());
  EXPECT_EQ(lines.back()["shared_edges"], 16);
  EXPECT_EQ(lines.back()["seams"], 3);
  // Issue 30: info and continuity counted them differently (16 of 27 against 19): one definition, both.
  const CliResult info = runCli({"info", file, "--no-knots"});
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_NE(info.out.find("shared edges: 16 of 27 edges bound two faces (seams of one face: 3)"), std::string::npos)
      << info.out;
  // --face 9 (the torus): its knot lines and the edges it takes part in, in JSON and CSV alike.
  const CliResult f = runCli({"continuity", file, "--face", "9"});
  ASSERT_EQ(f.status, 0) << f.err;
  const auto only = jsonLines(f.out);
  ASSERT_GE(only.size(), 4u);
  for (std::size_t i = 0; i + 1 < only.size(); ++i) {
    const nlohmann::json& j = only[i];
    const bool touches = j["face"] == 9 || (j.contains("edge") && (j["edge"][0] == 9 || j["edge"][1] == 9));
    EXPECT_TRUE(touches) << j.dump();
  }
  const CliResult csv = runCli({"continuity", file, "--face", "9", "--format", "csv"});
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.out.begin(), csv.out.end(), '\n')), only.size());  // header + rows
}

TEST(ContinuityCli, BadInputExitsTwoWithOneLine) {
  const auto dir = scratchDir();
  const std::string file = writeFile(dir, "two.obj", twoPatchObj(10.0));
  const CliResult r = runCli({"continuity", file, "--face", "5"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  const CliResult missing = runCli({"continuity", (dir / "none.obj").string()});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("none.obj"), std::string::npos);
  const std::string bad = writeFile(dir, "bad.obj", "cstype bspline\ndeg 3 3\nsurf 0 1 0 1 1 2\nend\n");
  const CliResult b = runCli({"continuity", bad});
  EXPECT_EQ(b.status, 2);
  EXPECT_NE(b.err.find("bad.obj:"), std::string::npos) << b.err;
}

// Two separate C0 patches (degree 1 x 2, a double knot at v = 0.5): the first's row below the knot lies
// `gap` below the knot's row (in y only), so |Sv| there is 4 gap. With gap = 1e-7 that side is nearly degenerate (|Su x
// Sv| = 4e-7 (E + G)): the record is flagged and the summary's worst is the other patch's, which it recomputes here as
// the largest finite value of the records that are not degenerate.
std::string twoC0Patches(double gap) {
  std::ostringstream s;
  const double ys[] = {0.0, 0.25, 0.5, 0.75, 1.0}, zs[] = {0.0, 0.2, 0.3, 0.1, 0.0};
  for (int patch = 0; patch < 2; ++patch)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 2; ++i) {
        const int row = patch == 0 && j == 1 ? 2 : j;  // the row below the knot: `gap` from the knot's row
        s << "v " << number(5.0 * patch + i) << ' ' << number(patch == 0 && j == 1 ? 0.5 - gap : ys[j]) << ' '
          << number(zs[row] + 0.05 * i * row) << '\n';
      }
  s << "cstype bspline\ndeg 1 2\n";
  for (int patch = 0; patch < 2; ++patch) {
    s << "surf 0 1 0 1";
    for (int k = 1; k <= 10; ++k) s << ' ' << 10 * patch + k;
    s << "\nparm u 0 0 1 1\nparm v 0 0 0 0.5 0.5 1 1 1\nend\n";
  }
  return s.str();
}

TEST(ContinuityCli, SummaryWorstIsTheLargestFiniteValueOfRecordsThatAreNotDegenerate) {
  const auto dir = scratchDir();
  const CliResult r = runCli({"continuity", writeFile(dir, "c0.obj", twoC0Patches(1e-7))});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = jsonLines(r.out);
  ASSERT_EQ(lines.size(), 3u) << r.out;
  EXPECT_EQ(lines[0].value("degenerate", false), true) << lines[0];
  EXPECT_FALSE(lines[1].contains("degenerate")) << lines[1];
  const nlohmann::json& summary = lines[2];
  EXPECT_EQ(summary["degenerate"], 1);
  for (const char* m : {"c1jump", "c2jump", "g1angle", "g2jump"}) {
    SCOPED_TRACE(m);
    ASSERT_TRUE(summary[m].is_object()) << summary;
    ASSERT_TRUE(lines[1][m].is_number()) << lines[1];
    EXPECT_EQ(summary[m]["value"], lines[1][m]);
    EXPECT_EQ(summary[m]["face"], 1);
  }
  int undefined = 0;
  for (int k = 0; k < 2; ++k) undefined += lines[k]["c3jump"].is_null();
  EXPECT_EQ(summary["undefined"]["c3jump"], undefined);
  // Without the gap the first patch is an ordinary record and can be the worst again.
  const auto plain = jsonLines(runCli({"continuity", writeFile(dir, "plain.obj", twoC0Patches(0.25))}).out);
  ASSERT_EQ(plain.size(), 3u);
  EXPECT_FALSE(plain[0].contains("degenerate"));
  EXPECT_EQ(plain[2]["degenerate"], 0);
}

TEST(ContinuityCli, NegativeFaceIsRefused) {
  const auto dir = scratchDir();
  const CliResult r = runCli({"continuity", writeFile(dir, "two.obj", twoPatchObj(10.0)), "--face", "-1"});
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace ab::test
