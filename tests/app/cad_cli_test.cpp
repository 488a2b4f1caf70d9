// CLI on CAD files (tests/data/cad_sample.step, .igs; made by CadReader.DISABLED_WriteSampleFiles):
// `info` lists faces with type, degrees, poles, bounds and trimming; `probe` gives closed-form values on
// the analytic faces in their native parameters (angles); bad files are one-line errors with status 2.
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ab::test {
namespace {

const std::string kData = std::string(AB_SOURCE_DIR) + "/tests/data/";

TEST(CadCli, InfoListsFacesUnitAndTrimming) {
  // Face order differs between the two files (the IGES writer puts the B-spline face last).
  for (const char* name : {"cad_sample.step", "cad_sample.igs"}) {
    const CliResult r = runCli({"info", kData + name, "--no-knots"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;  // no skipped faces, no OCCT chatter
    for (const char* part : {"faces: 12\n", "unit: mm\n", "bounding box: [",
                             " (bspline): rational nurbs, degree 3 x 3, control points 5 x 4, domain u [0, 2] v "
                             "[1, 3], trimmed (2 loops)\n",
                             " (cylinder): rational nurbs (angular u), degree 2 x 1", ", untrimmed\n"})
      EXPECT_NE(r.out.find(part), std::string::npos) << name << " lacks '" << part << "' in\n" << r.out;
  }
}

TEST(CadCli, ProbeAnalyticFacesInNativeAngles) {
  // Face 7 is the hole: cylinder of radius 1 along z, u the angle. Face 8: sphere of radius 2 about
  // (-6,0,0) turned by 0.4 about the axis (0,1,1) through the origin.
  const auto dir = scratchDir();
  const std::string uv = writeFile(dir, "q.txt", "7 0.7 3.1\n8, 1.0, 0.5\n");
  const CliResult r = runCli({"probe", kData + "cad_sample.step", "--uv-file", uv});
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::string a, b;
  std::getline(lines, a);
  std::getline(lines, b);
  const auto cyl = nlohmann::json::parse(a), sph = nlohmann::json::parse(b);
  // In native angles |Su| is the radius everywhere; in the NURBS parameter it would vary along the arc.
  EXPECT_NEAR(cyl["su"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(cyl["suu"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(cyl["K"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(cyl["H"].get<double>()), 0.5, 1e-12);
  EXPECT_NEAR(std::hypot(cyl["point"][0].get<double>() - 3.0, cyl["point"][1].get<double>() - 2.0), 1.0, 1e-12);
  EXPECT_NEAR(std::atan2(cyl["point"][1].get<double>() - 2.0, cyl["point"][0].get<double>() - 3.0), 0.7, 1e-12);

  const double c = std::cos(0.4), s = std::sin(0.4), k = 1.0 / std::sqrt(2.0);
  // Rodrigues: (-6,0,0) about (0,k,k); the axis is perpendicular to x, so x' = -6 c, and the k x p part.
  const double centre[3] = {-6.0 * c, -6.0 * s * k, 6.0 * s * k};
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i) d2 += std::pow(sph["point"][i].get<double>() - centre[i], 2);
  EXPECT_NEAR(std::sqrt(d2), 2.0, 1e-12);
  EXPECT_NEAR(sph["K"].get<double>(), 0.25, 1e-12);
  EXPECT_NEAR(sph["sv"].get<double>(), 2.0, 1e-12);                  // latitude: |Sv| = R
  EXPECT_NEAR(sph["su"].get<double>(), 2.0 * std::cos(0.5), 1e-12);  // longitude: R cos(latitude)
}

TEST(CadCli, UvInATrimmedHoleIsNotInsideAndPointsProjectOntoTheTrimmedFace) {
  // Face 0: the rational B-spline patch with a round hole. A grid of --uv queries inside its domain (the
  // outer loop runs along the domain's edges, which are part of the face): those in the hole say
  // "inside": false; projecting their points with --point lands
  // somewhere else on the face (on the hole's rim), at a positive distance; points of inside queries come
  // back to themselves.
  std::vector<std::string> uvArgs;
  for (int j = 1; j < 12; ++j)
    for (int i = 1; i < 12; ++i) {
      uvArgs.push_back("--uv");
      uvArgs.push_back(std::to_string(2.0 * i / 12) + "," + std::to_string(1.0 + 2.0 * j / 12));
    }
  std::vector<std::string> args = {"probe", kData + "cad_sample.step", "--face", "0"};
  args.insert(args.end(), uvArgs.begin(), uvArgs.end());
  const CliResult r = runCli(args);
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<nlohmann::json> in, out;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    const auto j = nlohmann::json::parse(line);
    (j["inside"].get<bool>() ? in : out).push_back(j);
  }
  ASSERT_GT(in.size(), 20u);
  ASSERT_GT(out.size(), 3u);
  auto point = [](const nlohmann::json& j) {
    return std::to_string(j["point"][0].get<double>()) + "," + std::to_string(j["point"][1].get<double>()) + "," +
           std::to_string(j["point"][2].get<double>());
  };
  std::vector<std::string> pointArgs = {"probe", kData + "cad_sample.step", "--face", "0"};
  for (const auto* group : {&in, &out})
    for (const auto& j : *group) {
      pointArgs.push_back("--point");
      pointArgs.push_back(point(j));
    }
  const CliResult p = runCli(pointArgs);
  ASSERT_EQ(p.status, 0) << p.err;
  std::istringstream plines(p.out);
  std::size_t k = 0;
  for (std::string line; std::getline(plines, line); ++k) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_TRUE(j["inside"].get<bool>());
    if (k < in.size()) {
      EXPECT_LT(j["distance"].get<double>(), 1e-5) << line;  // the printed point has 6 decimals
    } else {
      const auto& q = out[k - in.size()];
      EXPECT_GT(j["distance"].get<double>(), 1e-3) << line;
      EXPECT_GT(std::hypot(j["u"].get<double>() - q["u"].get<double>(), j["v"].get<double>() - q["v"].get<double>()),
                1e-3);
    }
  }
  EXPECT_EQ(k, in.size() + out.size());
}

TEST(CadCli, BadCadFilesAreOneLineErrors) {
  const auto dir = scratchDir();
  for (const std::string& path :
       {writeFile(dir, "broken.step", "ISO-10303-21;\nHEADER;\n#1 = ((;\n"),
        writeFile(dir, "broken.igs", "S      1\nG      1\n"), writeFile(dir, "text.iges", "just some text\n")}) {
    const CliResult r = runCli({"info", path});
    EXPECT_EQ(r.status, 2) << path;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(r.err.rfind(path + ": reader failure", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const CliResult r = runCli({"probe", kData + "cad_sample.step", "--face", "12", "--uv", "0,0"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("out of range"), std::string::npos) << r.err;
}

// OpenCASCADE runs in a child process (io/isolated_call.h): its segfaults, memory blow-ups and endless
// work on malformed files (tests/data/bad/, found by mutating the sample files) become one-line refusals.
TEST(CadCli, ReaderCrashesMemoryAndTimeBecomeOneLineRefusals) {
  const std::string bad = kData + "bad/";
  struct Case {
    std::string file, env, message;
  } cases[] = {
      {"step_crash_face_bound.step", "", "OpenCASCADE's STEP reader crashed (signal 11)"},
      {"step_id_above_2e31.step", "", "OpenCASCADE's STEP reader crashed (signal 11)"},
      {"iges_crash_shell.igs", "", "OpenCASCADE's IGES reader crashed (signal 11)"},
      {"step_long_token_run.step", "AB_CAD_MEMORY_MB=256",
       "OpenCASCADE's STEP reader ran out of memory (limit 256 MiB; AB_CAD_MEMORY_MB sets it)"},
      {"step_long_reference_list.step", "AB_CAD_SECONDS=2",
       "OpenCASCADE's STEP reader took longer than 2 s (AB_CAD_SECONDS sets the limit)"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> prefix;
    if (!c.env.empty()) prefix = {"env", c.env};
    const CliResult r = runCliWith(prefix, {"info", bad + c.file});
    EXPECT_EQ(r.status, 2) << c.file;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(r.err, bad + c.file + ": " + c.message + "\n");
  }
}

TEST(CadCli, SkippedFaceWarningsComeOnlyAfterSuccess) {
  // tests/data/cad_skipped_face.step: cad_sample.step with three references changed (a mutant of the
  // fuzzing); face 6, a plane, comes out unbounded, so it cannot be converted and is skipped.
  const std::string path = kData + "cad_skipped_face.step";
  const CliResult ok = runCli({"probe", path, "--face", "0", "--uv", "1,-2"});
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(ok.err.rfind("warning: " + path + ": face 6 (plane) skipped: ", 0), 0u) << ok.err;
  const CliResult bad = runCli({"probe", path, "--face", "99", "--uv", "0,0"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  EXPECT_EQ(bad.err.rfind(path + ": ", 0), 0u) << bad.err;
}

}  // namespace
}  // namespace ab::test
