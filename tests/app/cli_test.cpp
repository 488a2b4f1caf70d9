// CLI contract tests: probe and info output, and for every class of bad input a one-line
// `FILE:LINE: message` on stderr, exit status 2 and nothing on stdout.
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace ab::test {
namespace {

const std::string kExamples = std::string(AB_SOURCE_DIR) + "/examples/";

// A biquadratic 3 x 3 B-spline patch; pieces can be replaced to make it malformed.
struct ObjPatch {
  std::string cstype = "cstype bspline";
  std::string deg = "deg 2 2";
  std::string parmU = "parm u 0 0 0 1 1 1";
  std::string parmV = "parm v 0 0 0 1 1 1";
  std::string indices = "1 2 3 4 5 6 7 8 9";
  std::string weight = "";  // appended to vertex 5

  std::string text() const {
    std::ostringstream s;
    s << "# test patch\n";
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        s << "v " << i << " " << j << " " << (i == 1 && j == 1 ? 1 : 0);
        if (i == 1 && j == 1) s << weight;
        s << "\n";
      }
    s << cstype << "\n" << deg << "\nsurf 0 1 0 1 " << indices << "\n" << parmU << "\n" << parmV << "\nend\n";
    return s.str();
  }
};

// Runs probe on a malformed file and checks the one-line error.
void expectBadInput(const std::string& text, const std::string& messagePart, int line) {
  auto dir = scratchDir();
  std::string path = writeFile(dir, "bad.obj", text);
  CliResult r = runCli({"probe", path, "--uv", "0.5,0.5"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  std::string prefix = path + (line > 0 ? ":" + std::to_string(line) + ":" : ":");
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << "stderr: " << r.err << " expected prefix " << prefix;
  EXPECT_NE(r.err.find(messagePart), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line: " << r.err;
}

TEST(ProbeCli, TorusMatchesClosedFormAtCentre) {
  CliResult r = runCli({"probe", kExamples + "torus.obj", "--uv", "0.5,0.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"face", "u", "v", "point", "normal", "su", "sv", "suv", "suu", "svv", "n", "K", "H", "k1", "k2"})
    EXPECT_TRUE(j.contains(key)) << key;
  // The inner equator of the torus R=3, r=1 (the example's comments state the parameterization).
  EXPECT_NEAR(j["point"][0].get<double>(), -2.0, 1e-14);
  EXPECT_NEAR(j["K"].get<double>(), -0.5, 1e-12);
  EXPECT_NEAR(j["H"].get<double>(), -0.25, 1e-12);
  EXPECT_NEAR(j["k1"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(j["k2"].get<double>(), -1.0, 1e-12);
}

TEST(ProbeCli, SpherePoleGivesNullCurvature) {
  CliResult r = runCli({"probe", kExamples + "sphere.obj", "--uv", "0.3,0", "--uv", "0.3,0.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::string pole, equator;
  std::getline(lines, pole);
  std::getline(lines, equator);
  auto p = nlohmann::json::parse(pole), e = nlohmann::json::parse(equator);
  EXPECT_TRUE(p["K"].is_null());
  EXPECT_TRUE(p["normal"][0].is_null());
  EXPECT_NEAR(e["K"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(e["H"].get<double>(), -1.0, 1e-12);
}

TEST(ProbeCli, UvFileAndCsvFormat) {
  auto dir = scratchDir();
  std::string uv = writeFile(dir, "q.txt", "# face u v\n0 0.25 0.5\n\n0.5, 0.75\n");
  CliResult r = runCli({"probe", kExamples + "torus.obj", "--uv-file", uv, "--format", "csv"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::string header, row;
  std::getline(lines, header);
  EXPECT_EQ(header, "face,u,v,x,y,z,nx,ny,nz,su,sv,suv,suu,svv,n,K,H,k1,k2,inside");
  int rows = 0;
  while (std::getline(lines, row)) ++rows;
  EXPECT_EQ(rows, 2);
}

TEST(ProbeCli, OutOfDomainIsAnErrorNamingTheDomain) {
  CliResult r = runCli({"probe", kExamples + "bicubic.obj", "--uv", "2.5,1"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("u in [0, 2]"), std::string::npos) << r.err;
}

TEST(ProbeCli, FaceOutOfRange) {
  CliResult r = runCli({"probe", kExamples + "torus.obj", "--face", "3", "--uv", "0.5,0.5"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("face 3 out of range"), std::string::npos) << r.err;
}

TEST(ProbeCli, BadUvValue) {
  CliResult r = runCli({"probe", kExamples + "torus.obj", "--uv", "0.5,abc"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("not a finite number"), std::string::npos) << r.err;
}

TEST(ProbeCli, BadUvFileLine) {
  auto dir = scratchDir();
  std::string uv = writeFile(dir, "q.txt", "0.1 0.2\n0.1 x\n");
  CliResult r = runCli({"probe", kExamples + "torus.obj", "--uv-file", uv});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind(uv + ":2:", 0), 0u) << r.err;
}

TEST(ObjErrors, UnknownCstype) {
  ObjPatch p;
  p.cstype = "cstype bezier";
  expectBadInput(p.text(), "unsupported cstype 'bezier'", 11);
}

TEST(ObjErrors, WrongKnotCount) {
  ObjPatch p;
  p.parmU = "parm u 0 0 0 0.5 1 1 1";
  expectBadInput(p.text(), "need 4 x 3 = 12", 13);
}

TEST(ObjErrors, DecreasingKnots) {
  ObjPatch p;
  p.parmV = "parm v 0 0 1 0.5 1 1";
  expectBadInput(p.text(), "decrease", 13);
}

TEST(ObjErrors, IndexOutOfRange) {
  ObjPatch p;
  p.indices = "1 2 3 4 5 6 7 8 10";
  expectBadInput(p.text(), "index 10 out of range", 13);
}

TEST(ObjErrors, NegativeIndexOutOfRange) {
  ObjPatch p;
  p.indices = "-9 -8 -7 -6 -5 -4 -3 -2 -10";
  expectBadInput(p.text(), "index -10 out of range", 13);
}

TEST(ObjErrors, ZeroWeight) {
  ObjPatch p;
  p.cstype = "cstype rat bspline";
  p.weight = " 0";
  expectBadInput(p.text(), "weight 0 of vertex 5 is not positive", 6);
}

TEST(ObjErrors, NegativeWeight) {
  ObjPatch p;
  p.cstype = "cstype rat bspline";
  p.weight = " -2";
  expectBadInput(p.text(), "is not positive", 6);
}

TEST(ObjErrors, NonNumericToken) {
  ObjPatch p;
  std::string text = p.text();
  text.replace(text.find("v 1 1 1\n"), 8, "v 1 one 1\n");
  expectBadInput(text, "'one' is not a number", 6);
}

TEST(ObjErrors, EmptyFile) { expectBadInput("", "empty file", 0); }

TEST(InputErrors, EmptyFileOfAnyTypeIsOneLineExitTwo) {
  auto dir = scratchDir();
  for (const char* ext : {".obj", ".step", ".igs", ".stl", ".off", ".ply"}) {
    std::string path = writeFile(dir, std::string("empty") + ext, "");
    CliResult r = runCli({"info", path});
    EXPECT_EQ(r.status, 2) << ext;
    EXPECT_EQ(r.err, path + ": empty file\n") << ext;
    EXPECT_TRUE(r.out.empty()) << ext;
  }
}

TEST(InputErrors, GarbageIsOneLineExitTwo) {
  auto dir = scratchDir();
  std::string junk;
  for (int i = 0; i < 4096; ++i) junk += static_cast<char>((i * 7919 + 13) % 251);
  for (const char* ext : {".obj", ".step", ".iges", ".stl", ".off", ".ply"}) {
    std::string path = writeFile(dir, std::string("junk") + ext, junk);
    CliResult r = runCli({"probe", path, "--uv", "0,0"});
    EXPECT_EQ(r.status, 2) << ext << ": " << r.err;
    EXPECT_EQ(r.err.rfind(path + ":", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << ext << ": " << r.out;
  }
}

TEST(ProbeCli, LoopTriangleDomainIsTheTriangle) {
  auto dir = scratchDir();
  // Octahedron: all triangles, so the control mesh is a Loop surface with (s,t) on s + t <= 1.
  std::string path = writeFile(dir, "octa.obj",
                               "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
                               "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n");
  CliResult inside = runCli({"probe", path, "--face", "2", "--uv", "0.25,0.5"});
  EXPECT_EQ(inside.status, 0) << inside.err;
  CliResult outside = runCli({"probe", path, "--face", "2", "--uv", "0.75,0.5"});
  EXPECT_EQ(outside.status, 2);
  EXPECT_NE(outside.err.find("outside the triangle of face 2"), std::string::npos) << outside.err;
  EXPECT_TRUE(outside.out.empty());
}

TEST(ObjErrors, MissingFile) {
  CliResult r = runCli({"probe", "/nonexistent/surface.obj", "--uv", "0,0"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "/nonexistent/surface.obj: no such file\n");
}

TEST(ObjErrors, UnclosedSurf) {
  ObjPatch p;
  std::string text = p.text();
  text.resize(text.rfind("end"));
  expectBadInput(text, "not closed by 'end'", 13);
}

TEST(InfoCli, ListsDegreesKnotsAndDomain) {
  CliResult r = runCli({"info", kExamples + "bicubic.obj"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("faces: 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("degree 3 x 3, control points 5 x 5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("knots u: 0 0 0 0 1 2 2 2 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("domain u [0, 2] v [0, 2]"), std::string::npos) << r.out;
}

TEST(HelpCli, EverySubcommandHasHelp) {
  for (const char* sub : {"probe", "info"}) {
    CliResult r = runCli({sub, "--help"});
    EXPECT_EQ(r.status, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub << ": " << r.out;
  }
}

TEST(HelpCli, UnknownOptionIsExitTwo) {
  CliResult r = runCli({"probe", kExamples + "torus.obj", "--frobnicate"});
  EXPECT_EQ(r.status, 2);
}

// A wavy quad grid of n x n faces as an OBJ control mesh (about 35 bytes a face).
std::string wavyGrid(int n) {
  std::ostringstream obj;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) obj << "v " << i << " " << j << " " << std::sin(0.3 * i) * std::cos(0.2 * j) << "\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i + 1;
      obj << "f " << a << " " << a + 1 << " " << a + n + 2 << " " << a + n + 1 << "\n";
    }
  return obj.str();
}

// The heap's huge pages (app/huge_pages.h) change no result: the same records, the same picture and the same
// error line whether attrblocks re-executes itself with glibc's tunable, is told not to, or the user chose.
TEST(HugePagesCli, SameOutputWithAndWithoutTheTunable) {
  const std::filesystem::path dir = scratchDir();
  const std::string mesh = writeFile(dir, "grid.obj", wavyGrid(48));
  ASSERT_GE(std::filesystem::file_size(mesh), 64u * 1024u);  // large enough to be re-executed
  const std::vector<std::vector<std::string>> environments = {{"env", "-u", "GLIBC_TUNABLES", "-u", "AB_NO_HUGEPAGES"},
                                                              {"env", "-u", "GLIBC_TUNABLES", "AB_NO_HUGEPAGES=1"},
                                                              {"env", "GLIBC_TUNABLES=glibc.malloc.hugetlb=0"}};
  std::vector<std::string> probes, pictures, errors;
  for (size_t k = 0; k < environments.size(); ++k) {
    const CliResult probe = runCliWith(environments[k], {"probe", mesh, "--face", "100", "--uv", "0.3,0.6"});
    ASSERT_EQ(probe.status, 0) << probe.err;
    probes.push_back(probe.out);
    const std::string png = (dir / ("p" + std::to_string(k) + ".png")).string();
    const CliResult render =
        runCliWith(environments[k], {"render", mesh, "-o", png, "--width", "96", "--height", "64"});
    ASSERT_EQ(render.status, 0) << render.err;
    std::ifstream in(png, std::ios::binary);
    pictures.emplace_back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const CliResult bad = runCliWith(environments[k], {"probe", mesh, "--face", "100000", "--uv", "0.5,0.5"});
    EXPECT_EQ(bad.status, 2);
    errors.push_back(bad.err);
  }
  for (size_t k = 1; k < environments.size(); ++k) {
    EXPECT_EQ(probes[k], probes[0]) << k;
    EXPECT_FALSE(pictures[0].empty());
    EXPECT_EQ(pictures[k], pictures[0]) << k;
    EXPECT_EQ(errors[k], errors[0]) << k;
  }
}

}  // namespace
}  // namespace ab::test
