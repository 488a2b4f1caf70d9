// `attrblocks export` as a user runs it: outputs appear with the requested data, and every kind of bad
// input exits with status 2, one line on stderr, no output file and no temporary file left behind (an
// existing output stays as it was).
#include "tests/app/run_cli.h"
#include "tests/geometry/batch_contract.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace ab::test {
namespace {

namespace fs = std::filesystem;

const std::string kTorus = std::string(AB_SOURCE_DIR) + "/examples/torus.obj";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> listDir(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The PLY header up to end_header.
std::string plyHeader(const fs::path& p) {
  const std::string text = slurp(p);
  return text.substr(0, text.find("end_header"));
}

TEST(ExportCli, WritesPlyVtuAndCsv) {
  const fs::path dir = scratchDir();
  CliResult r = runCli({"export", kTorus, "-o", (dir / "t.ply").string(), "--attributes", "K,H,su,sv"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const std::string header = plyHeader(dir / "t.ply");
  for (const char* p : {"property float x", "property int face", "property double u", "property double v",
                        "property float K", "property float H", "property float su", "property float sv"})
    EXPECT_NE(header.find(p), std::string::npos) << p;
  EXPECT_EQ(header.find("property float k1"), std::string::npos);

  r = runCli({"export", kTorus, "-o", (dir / "t.vtu").string(), "--tolerance", "0.05", "--threads", "2"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string vtu = slurp(dir / "t.vtu");
  EXPECT_EQ(vtu.rfind("<?xml", 0), 0u);
  for (const char* name : {"su", "sv", "suv", "suu", "svv", "n", "K", "H", "k1", "k2", "face", "u", "v", "Normals"})
    EXPECT_NE(vtu.find(std::string("Name=\"") + name + "\""), std::string::npos) << name;  // default: all

  r = runCli({"export", kTorus, "-o", (dir / "g.csv").string(), "--grid", "5,4", "--attributes", "K"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = slurp(dir / "g.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 5 * 4);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "face,u,v,x,y,z,K,inside");
  // (u,v) = (0,0) is the outer equator point (4,0,0), where K = 1/4.
  std::istringstream rows(csv);
  std::string row;
  std::getline(rows, row);
  std::getline(rows, row);
  EXPECT_EQ(row.rfind("0,0,0,4,0,0,", 0), 0u) << row;
  EXPECT_EQ(row.substr(row.rfind(',')), ",1") << row;  // untrimmed: on the surface
  row.resize(row.rfind(','));
  EXPECT_NEAR(std::stod(row.substr(row.rfind(',') + 1)), 0.25, 1e-14) << row;
  EXPECT_EQ(listDir(dir), (std::vector<std::string>{"g.csv", "t.ply", "t.vtu"}));
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  return cells;
}

// export --grid evaluates through the batch evaluator, probe point by point: the same rows, the numbers
// equal to the batch contract (tests/geometry/batch_contract.h).
TEST(ExportCli, CsvGridAgreesWithProbe) {
  const fs::path dir = scratchDir();
  const std::string bicubic = std::string(AB_SOURCE_DIR) + "/examples/bicubic.obj";
  const CliResult e = runCli({"export", bicubic, "-o", (dir / "g.csv").string(), "--grid", "4,3"});
  ASSERT_EQ(e.status, 0) << e.err;
  std::istringstream grid(slurp(dir / "g.csv"));
  std::string line;
  std::getline(grid, line);
  const std::vector<std::string> header = splitCsv(line);
  std::vector<std::vector<std::string>> rows;
  std::string uvText;
  while (std::getline(grid, line)) {
    rows.push_back(splitCsv(line));
    uvText += rows.back()[0] + " " + rows.back()[1] + " " + rows.back()[2] + "\n";
  }
  ASSERT_EQ(rows.size(), 12u);
  const CliResult p = runCli({"probe", bicubic, "--uv-file", writeFile(dir, "uv.txt", uvText), "--format", "csv"});
  ASSERT_EQ(p.status, 0) << p.err;
  std::istringstream probe(p.out);
  std::getline(probe, line);
  const std::vector<std::string> probeHeader = splitCsv(line);
  for (const auto& row : rows) {
    ASSERT_TRUE(std::getline(probe, line));
    const std::vector<std::string> want = splitCsv(line);
    ASSERT_EQ(header.back(), "inside");
    EXPECT_EQ(row.back(), "1");  // an untrimmed surface: every grid point is on it
    for (size_t c = 0; c + 1 < header.size(); ++c) {
      const size_t k =
          static_cast<size_t>(std::find(probeHeader.begin(), probeHeader.end(), header[c]) - probeHeader.begin());
      ASSERT_LT(k, probeHeader.size()) << header[c];
      if (row[c] == want[k]) continue;
      EXPECT_TRUE(
          test::agreesWithReference(std::strtod(row[c].c_str(), nullptr), std::strtod(want[k].c_str(), nullptr)))
          << header[c] << ": " << row[c] << " vs " << want[k];
    }
  }
}

TEST(ExportCli, SceneFileStandsForItsSurfacesAndAttributes) {
  const fs::path dir = scratchDir();
  const CliResult r =
      runCli({"export", std::string(AB_SOURCE_DIR) + "/examples/torus_2x2.scene.json", "-o", (dir / "s.ply").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string header = plyHeader(dir / "s.ply");
  for (const char* p : {"property float K", "property float H", "property float su", "property float sv"})
    EXPECT_NE(header.find(p), std::string::npos) << p;
  EXPECT_EQ(header.find("property float k1"), std::string::npos);
}

// Highlights and continuity entries are drawn per pixel: no column (a zebra came out as a second copy of n,
// named "n"), and a warning says why; the scene's vertex attributes are written as before.
TEST(ExportCli, SceneHighlightsAndContinuityHaveNoColumn) {
  const fs::path dir = scratchDir();
  const std::string scene = writeFile(dir, "z.scene.json",
                                      "{\"surface\": \"" + kTorus +
                                          "\", \"attributes\": [{\"name\": \"K\"}, {\"name\": \"zebra\"}, "
                                          "{\"name\": \"c1jump\"}, {\"name\": \"su\"}]}");
  const CliResult r = runCli({"export", scene, "-o", (dir / "z.ply").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string header = plyHeader(dir / "z.ply");
  EXPECT_NE(header.find("property float K"), std::string::npos) << header;
  EXPECT_NE(header.find("property float su"), std::string::npos) << header;
  EXPECT_EQ(header.find("property float n\n"), std::string::npos) << header;
  EXPECT_EQ(header.find("zebra"), std::string::npos) << header;
  EXPECT_NE(r.err.find("'zebra' is a highlight, drawn per pixel"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'c1jump' is drawn along knot lines"), std::string::npos) << r.err;
}

TEST(ExportCli, BadInputExitsTwoAndLeavesNoFile) {
  const fs::path dir = scratchDir();
  const std::string ply = (dir / "o.ply").string(), csv = (dir / "o.csv").string();
  const std::vector<std::vector<std::string>> cases = {
      {"export", kTorus, "-o", ply, "--attributes", "K,curvature"},  // unknown attribute
      {"export", kTorus, "-o", ply, "--attributes", "K,"},           // empty name
      {"export", kTorus, "-o", csv, "--grid", "1,5"},                // grid too small
      {"export", kTorus, "-o", csv, "--grid", "5"},                  // one number
      {"export", kTorus, "-o", csv, "--grid", "5,x"},                // not a number
      {"export", kTorus, "-o", csv, "--grid", "2.5,4"},              // not an integer
      {"export", kTorus, "-o", csv},                                 // CSV needs a grid
      {"export", kTorus, "-o", ply, "--grid", "5,5"},                // grid is for CSV
      {"export", kTorus, "-o", ply, "--tolerance", "-1"},            // bad tolerance
      {"export", kTorus, "-o", ply, "--tolerance", "0"},
      {"export", kTorus, "-o", ply, "--max-triangles", "1"},
      {"export", kTorus, "-o", ply, "--max-edge", "-0.5"},
      {"export", kTorus, "-o", (dir / "o.stl").string()},              // unknown extension
      {"export", kTorus, "-o", (dir / "missing" / "o.ply").string()},  // unwritable path
      {"export", kTorus, "-o", dir.string()},                          // a directory
      {"export", (dir / "nothing.obj").string(), "-o", ply},           // missing input
  };
  for (const auto& args : cases) {
    const CliResult r = runCli(args);
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_EQ(r.status, 2) << joined << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << joined << "\n" << r.err;
    EXPECT_EQ(r.out, "") << joined;
    EXPECT_TRUE(listDir(dir).empty()) << joined;
  }
}

TEST(ExportCli, ExistingOutputSurvivesAFailedExport) {
  const fs::path dir = scratchDir();
  const std::string out = writeFile(dir, "keep.vtu", "previous content");
  const CliResult r = runCli({"export", kTorus, "-o", out, "--attributes", "nope"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nope"), std::string::npos);
  EXPECT_EQ(slurp(out), "previous content");
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"keep.vtu"});
  // Read-only directory: nothing can be created there (skipped when running as root, which ignores it).
  const fs::path locked = dir / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  std::ofstream probe(locked / "probe");
  const bool enforced = !probe;
  probe.close();
  if (enforced) {
    const CliResult w = runCli({"export", kTorus, "-o", (locked / "o.ply").string()});
    EXPECT_EQ(w.status, 2) << w.err;
    EXPECT_TRUE(listDir(locked).empty());
  }
  fs::permissions(locked, fs::perms::owner_all);
}

// Issue 30: the summary line (on a terminal) printed the tolerance asked for as if it were the result; it
// gives the chordal error measured on the mesh written, below the tolerance and not equal to it.
TEST(ExportCli, TerminalSummaryGivesTheMeasuredChordalError) {
  if (std::system("command -v script > /dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1) for a terminal";
  const fs::path dir = scratchDir();
  // script(1) runs the command on a pseudo-terminal and keeps what it printed in a transcript.
  const std::string run = "script -qec '" + std::string(AB_EXECUTABLE) + " export " + kTorus + " -o " +
                          (dir / "t.ply").string() + " --tolerance 0.01' " + (dir / "typescript").string() +
                          " > /dev/null 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0);
  const std::string transcript = slurp(dir / "typescript");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(transcript, m, std::regex(R"(chordal error ([0-9.e+-]+) \(tolerance ([0-9.e+-]+)\))")))
      << transcript;
  const double error = std::stod(m[1].str()), tolerance = std::stod(m[2].str());
  EXPECT_EQ(tolerance, 0.01);
  EXPECT_LE(error, tolerance);
  EXPECT_GT(error, 0.05 * tolerance);
  EXPECT_NE(error, tolerance);
}

}  // namespace
}  // namespace ab::test
