// Non-geometric attributes (scene fields) in every output, through the CLI. The surface is the plane z = 0
// over [0,1]^2 (S(u,v) = (u,v,0)), so a sample's projection is its own (x,y) and the IDW value at (u,v) has
// a brute-force closed form written here, independent of the product's kd-tree and closest points. Checked:
// the lens colours `render` draws (GL and CPU) against that value mapped through the scene's two-colour ramp
// by hand, `pick`'s field key and `shown` value, and the exports' columns against `probe`.
#include "tests/app/run_cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

namespace ab::test {
namespace {

struct Sample {
  double x, y, t;
};

std::vector<Sample> makeSamples() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> at(0.05, 0.95);
  std::vector<Sample> s;
  for (int i = 0; i < 60; ++i) {
    const double x = at(rng), y = at(rng);
    s.push_back({x, y, 300.0 + 80.0 * std::sin(3.0 * x) * std::cos(2.0 * y) + 10.0 * x * y});
  }
  return s;
}

// Shepard with power 2 over all samples (the scene's default k is "all" below 256 samples).
double shepard(const std::vector<Sample>& samples, double u, double v) {
  double num = 0.0, den = 0.0;
  for (const Sample& s : samples) {
    const double d2 = (u - s.x) * (u - s.x) + (v - s.y) * (v - s.y);
    if (d2 == 0.0) return s.t;
    num += s.t / d2;
    den += 1.0 / d2;
  }
  return num / den;
}

struct FieldScene {
  std::filesystem::path dir = scratchDir();
  std::vector<Sample> samples = makeSamples();
  double lo = 1e300, hi = -1e300;
  std::string scene;

  FieldScene() {
    writeFile(dir, "plane.obj",
              "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\ncstype bspline\ndeg 1 1\nsurf 0 1 0 1 1 2 3 4\n"
              "parm u 0 0 1 1\nparm v 0 0 1 1\nend\n");
    std::ostringstream csv;
    csv.precision(17);
    csv << "x,y,z,T\n";
    for (const Sample& s : samples) {
      csv << s.x << "," << s.y << ",0," << s.t << "\n";
      lo = std::min(lo, s.t);
      hi = std::max(hi, s.t);
    }
    writeFile(dir, "temp.csv", csv.str());
    std::ostringstream j;
    j.precision(17);
    j << "{\"surface\": \"plane.obj\", \"attributes\": [\n"
      << "  {\"name\": \"T\", \"samples\": \"temp.csv\", \"colors\": [[0, 0, 1], [1, 1, 0]], \"range\": [" << lo << ", "
      << hi << "]},\n  \"K\"],\n"
      << " \"layout\": {\"cells\": [[\"T\", \"K\"]]}, \"tiling\": {\"space\": \"parameter\", \"blocks\": [3, 3]},\n"
      << " \"lens\": {\"size\": 0.9}, \"lighting\": false, \"camera\": {\"azimuth\": 20, \"elevation\": 70},\n"
      << " \"image\": {\"width\": 320, \"height\": 240, \"legend\": false}}\n";
    scene = writeFile(dir, "fields.scene.json", j.str());
  }

  // What the ramp draws for value x: the two colours mixed linearly over [lo, hi], 0..255.
  std::array<double, 3> colour(double x) const {
    const double t = std::clamp((x - lo) / (hi - lo), 0.0, 1.0);
    return {255.0 * t, 255.0 * t, 255.0 * (1.0 - t)};
  }
};

TEST(FieldsCli, RenderedLensColoursFollowTheInterpolatedSamples) {
  FieldScene f;
  const std::string gl = (f.dir / "gl.png").string(), cpu = (f.dir / "cpu.png").string();
  const CliResult r = runCli({"render", f.scene, "-o", gl, "-v"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("attribute T range ["), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(manual) interpolated from vertices\n"), std::string::npos) << r.err;
  ASSERT_EQ(runCli({"render", f.scene, "-o", cpu, "--backend", "cpu"}).status, 0);
  const Png images[2] = {readPng(gl), readPng(cpu)};
  ASSERT_EQ(images[0].width, 320);
  ASSERT_EQ(images[1].width, 320);

  std::vector<std::string> args = {"pick", f.scene};
  for (int y = 2; y < 240; y += 7)
    for (int x = 2; x < 320; x += 7) args.insert(args.end(), {"--pixel", std::to_string(x) + "," + std::to_string(y)});
  const CliResult picked = runCli(args);
  ASSERT_EQ(picked.status, 0) << picked.err;
  int checked = 0, close[2] = {0, 0};
  double worst[2] = {0.0, 0.0};
  for (const nlohmann::json& j : jsonRecords(picked.out)) {
    if (!j["hit"].get<bool>() || j["attribute"] != "T") continue;
    const double u = j["u"].get<double>(), v = j["v"].get<double>();
    const double want = shepard(f.samples, u, v);
    // pick's key is the field evaluated exactly at the refined point, and `shown` is that value.
    ASSERT_NEAR(j["T"].get<double>(), want, 1e-9 * (f.hi - f.lo)) << j.dump();
    ASSERT_EQ(j["shown"].get<double>(), j["T"].get<double>()) << j.dump();
    const std::array<double, 3> c = f.colour(want);
    const int x = j["pixel"][0].get<int>(), y = j["pixel"][1].get<int>();
    for (int b = 0; b < 2; ++b) {
      const unsigned p = images[b].pixels[static_cast<std::size_t>(y) * 320 + static_cast<std::size_t>(x)];
      const double got[3] = {double(p >> 16), double((p >> 8) & 0xff), double(p & 0xff)};
      double e = 0.0;
      for (int k = 0; k < 3; ++k) e = std::max(e, std::abs(got[k] - c[k]));
      worst[b] = std::max(worst[b], e);
      close[b] += e <= 3.0 ? 1 : 0;
    }
    ++checked;
  }
  // The lenses show the vertex values interpolated across triangles of at most 1/100 of the model size.
  ASSERT_GT(checked, 150);
  for (int b = 0; b < 2; ++b) {
    SCOPED_TRACE(b == 0 ? "gl" : "cpu");
    std::printf("%s: %d of %d lens pixels within 3/255 of the ramp colour of the brute-force IDW, worst %.0f/255\n",
                b == 0 ? "gl" : "cpu", close[b], checked, worst[b]);
    EXPECT_GE(close[b], checked * 97 / 100) << close[b] << " of " << checked << " within 3/255";
    EXPECT_LE(worst[b], 12.0);
  }
}

TEST(FieldsCli, PickAndExportReportWhatProbeReports) {
  FieldScene f;
  const CliResult picked = runCli({"pick", f.scene, "--pixel", "160,120", "--pixel", "100,150", "--format", "csv"});
  ASSERT_EQ(picked.status, 0) << picked.err;
  EXPECT_NE(picked.out.find(",k2,T,attribute,shown,"), std::string::npos) << picked.out;
  const std::vector<nlohmann::json> p = jsonRecords(runCli({"pick", f.scene, "--pixel", "160,120"}).out);
  ASSERT_EQ(p.size(), 1u);
  ASSERT_TRUE(p[0]["hit"].get<bool>());
  std::ostringstream uv;
  uv.precision(17);
  uv << p[0]["u"].get<double>() << "," << p[0]["v"].get<double>();
  const std::vector<nlohmann::json> probed = jsonRecords(runCli({"probe", f.scene, "--uv", uv.str()}).out);
  ASSERT_EQ(probed.size(), 1u);
  EXPECT_EQ(probed[0]["T"].get<double>(), p[0]["T"].get<double>());

  // CSV grid: the T column is probe's value at the grid point.
  const std::string csv = (f.dir / "grid.csv").string();
  const CliResult e = runCli({"export", f.scene, "-o", csv, "--grid", "5,4"});
  ASSERT_EQ(e.status, 0) << e.err;
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "face,u,v,x,y,z,K,T,inside");  // geometric columns first
  std::vector<std::string> uvs;
  std::vector<double> exported;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::istringstream cells(line);
    for (std::string s; std::getline(cells, s, ',');) c.push_back(s);
    ASSERT_EQ(c.size(), 9u) << line;
    uvs.push_back(c[1] + "," + c[2]);
    exported.push_back(std::stod(c[7]));
  }
  ASSERT_EQ(exported.size(), 20u);
  std::vector<std::string> args = {"probe", f.scene};
  for (const std::string& q : uvs) args.insert(args.end(), {"--uv", q});
  const std::vector<nlohmann::json> grid = jsonRecords(runCli(args).out);
  ASSERT_EQ(grid.size(), exported.size());
  for (std::size_t i = 0; i < grid.size(); ++i) EXPECT_DOUBLE_EQ(exported[i], grid[i]["T"].get<double>()) << uvs[i];

  // PLY: a float property T per vertex, the field at the vertex's (u,v); VTU: a point array T.
  const std::string ply = (f.dir / "mesh.ply").string(), vtu = (f.dir / "mesh.vtu").string();
  ASSERT_EQ(runCli({"export", f.scene, "-o", ply}).status, 0);
  ASSERT_EQ(runCli({"export", f.scene, "-o", vtu, "--attributes", "T"}).status, 0);
  std::ifstream vin(vtu, std::ios::binary);
  const std::string vtext((std::istreambuf_iterator<char>(vin)), std::istreambuf_iterator<char>());
  EXPECT_NE(vtext.find("Name=\"T\""), std::string::npos);
  EXPECT_EQ(vtext.find("Name=\"K\""), std::string::npos);
  std::ifstream pin(ply, std::ios::binary);
  std::size_t vertices = 0, stride = 0, offsetT = 0, offsetU = 0;
  for (std::string h; std::getline(pin, h) && h != "end_header";) {
    std::istringstream w(h);
    std::string a, type, name;
    w >> a >> type >> name;
    if (a == "element" && type == "vertex") vertices = std::stoul(name);
    if (a != "property" || type == "list") continue;
    if (name == "T") offsetT = stride;
    if (name == "u") offsetU = stride;
    stride += type == "double" ? 8 : 4;
  }
  ASSERT_GT(vertices, 3u);
  ASSERT_GT(offsetT, 0u);
  std::vector<char> data(vertices * stride);
  pin.read(data.data(), static_cast<std::streamsize>(data.size()));
  for (std::size_t k = 0; k < vertices; ++k) {
    double u, v;
    float t;
    std::memcpy(&u, &data[k * stride + offsetU], 8);
    std::memcpy(&v, &data[k * stride + offsetU + 8], 8);
    std::memcpy(&t, &data[k * stride + offsetT], 4);
    ASSERT_NEAR(t, shepard(f.samples, u, v), 1e-6 * f.hi) << "vertex " << k;
  }
}

TEST(FieldsCli, SceneWithOnlyFieldsAndTheReferenceDistanceRenders) {
  FieldScene f;
  writeFile(f.dir, "rest.obj",
            "v 0 0 0.25\nv 1 0 0.25\nv 0 1 0.25\nv 1 1 0.25\ncstype bspline\ndeg 1 1\nsurf 0 1 0 1 1 2 3 4\n"
            "parm u 0 0 1 1\nparm v 0 0 1 1\nend\n");
  const std::string scene = writeFile(f.dir, "gap.scene.json",
                                      "{\"surface\": \"plane.obj\", \"attributes\": [\n"
                                      "  {\"name\": \"gap\", \"reference\": \"rest.obj\", \"scale\": 2}],\n"
                                      " \"image\": {\"width\": 160, \"height\": 120, \"legend\": false}}\n");
  const CliResult r = runCli({"render", scene, "-o", (f.dir / "gap.png").string(), "-v", "--backend", "cpu"});
  ASSERT_EQ(r.status, 0) << r.err;
  // A constant field: flat at 2 * (0 - 0.25).
  EXPECT_NE(r.err.find("attribute gap range [-0.5, -0.5] (flat) interpolated from vertices"), std::string::npos)
      << r.err;
  const std::vector<nlohmann::json> p = jsonRecords(runCli({"pick", scene, "--pixel", "80,60"}).out);
  ASSERT_EQ(p.size(), 1u);
  ASSERT_TRUE(p[0]["hit"].get<bool>()) << p[0].dump();
  EXPECT_NEAR(p[0]["gap"].get<double>(), -0.5, 1e-12);
}

TEST(FieldsCli, PlySamplesGiveTheCsvValuesAndBadOnesExitTwo) {
  FieldScene f;
  std::ostringstream ply;
  ply.precision(17);
  ply << "ply\nformat ascii 1.0\nelement vertex " << f.samples.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nproperty double T\nend_header\n";
  for (const Sample& s : f.samples) ply << s.x << " " << s.y << " 0 " << s.t << "\n";
  writeFile(f.dir, "temp.ply", ply.str());
  std::ifstream in(f.scene);
  std::string scene((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  scene.replace(scene.find("temp.csv"), 8, "temp.ply");
  const std::string plyScene = writeFile(f.dir, "ply.scene.json", scene);
  const std::vector<nlohmann::json> a = jsonRecords(runCli({"probe", f.scene, "--uv", "0.3,0.7"}).out);
  const std::vector<nlohmann::json> b = jsonRecords(runCli({"probe", plyScene, "--uv", "0.3,0.7"}).out);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  // OpenMesh's PLY reader hands vertex coordinates over in float precision: the same field to ~1e-7.
  EXPECT_NEAR(a[0]["T"].get<double>(), b[0]["T"].get<double>(), 1e-6 * f.hi);
  EXPECT_NEAR(b[0]["T"].get<double>(), shepard(f.samples, 0.3, 0.7), 1e-9 * f.hi);

  writeFile(f.dir, "temp.ply",
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
            "property double z\nproperty double S\nend_header\n0.5 0.5 0 1\n");
  const CliResult bad = runCli({"render", plyScene, "-o", (f.dir / "x.png").string()});
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err.rfind((f.dir / "temp.ply").string() + ": no column 'T'", 0), 0u) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(f.dir / "x.png"));
}

TEST(FieldsCli, BadFieldNamesAreRefused) {
  FieldScene f;
  for (const std::string name : {"u", "two words", "1x"}) {
    const std::string scene = writeFile(f.dir, "bad.scene.json",
                                        "{\"surface\": \"plane.obj\", \"attributes\": [\"K\",\n"
                                        "  {\"name\": \"" +
                                            name + "\", \"samples\": \"temp.csv\", \"column\": \"T\"}]}\n");
    const CliResult r = runCli({"probe", scene, "--uv", "0.5,0.5"});
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_NE(r.err.find("bad.scene.json:2: attribute name '" + name + "'"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace ab::test
