// attrblocks_bench --accuracy DIR: how far the GPU's exact per-pixel evaluation (the shared kernels run in a
// compute shader, shaders/shared_test.comp, compiled in float and in double) is from geometry's double
// evaluation on the CPU (Surface::evaluate + computeAttributes, what probe prints), for every geometric
// attribute, over 1000 seeded random points per surface kind of the GPU suite (gpu_bench.cpp). The error
// of one point is |gpu - cpu| / attributeScale (the attribute family's magnitude at that point,
// tests/render/shared_cases.h); a point the GPU calls undefined where the CPU has a value counts as an
// infinite error. Writes DIR/accuracy.json and DIR/accuracy.md (one row per kind and precision); a kind that
// fails is recorded with its error and the others still run.
#include "benchmarks/bench_common.h"
#include "benchmarks/render_cases.h"
#include "render/gl_context.h"
#include "render/prepared_scene.h"
#include "tests/render/shared_cases.h"

#include "geometry/model/attributes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

namespace ab::bench {
namespace {

constexpr int kPoints = 1000;

struct KindErrors {
  std::string name, error;
  int points = 0, faces = 0;
  double worst[2][kAttributeCount] = {};  // [float, double][attribute]
};

KindErrors measureKind(const std::string& name, const SurfaceModel& model, test::SharedCaseRunner& runner) {
  KindErrors out;
  out.name = name;
  const PreparedScene p = test::prepareFaceData(model, name);
  std::vector<int> exactFaces;
  for (std::size_t f = 0; f < model.faces.size(); ++f)
    if (p.faces[f].kind != shared::kFaceInterpolated) exactFaces.push_back(static_cast<int>(f));
  out.faces = static_cast<int>(exactFaces.size());
  if (exactFaces.empty()) throw std::runtime_error("no face is evaluated exactly");
  std::mt19937_64 rng(20261225);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<test::SharedCase> cases;
  std::vector<GeometricAttributes> want;
  for (int i = 0; i < kPoints; ++i) {
    const int f = exactFaces[rng() % exactFaces.size()];
    const ParamDomain& d = model.faces[static_cast<std::size_t>(f)].domain;
    // The fragment stage sees float (u,v): the reference is taken at the same point.
    const float u = static_cast<float>(d.u0 + unit(rng) * (d.u1 - d.u0));
    const float v = static_cast<float>(d.v0 + unit(rng) * (d.v1 - d.v0));
    want.push_back(computeAttributes(model.faces[static_cast<std::size_t>(f)].surface->evaluate(u, v)));
    for (Attribute a : kAllAttributes) cases.push_back({{u, v, 0.0f, 0.0f}, {4, f, static_cast<int>(a), 0}});
  }
  out.points = kPoints;
  const shared::UniformBlock block = makeUniformBlock(p, 64, 64, 0.0);
  for (int precision = 0; precision < 2; ++precision) {
    const std::vector<glm::vec4> got =
        runner.run(block, cases, p.faces, p.knots, p.controlPoints, precision == 0, p.patchFaces, p.subPatches);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const Attribute a = kAllAttributes[static_cast<std::size_t>(cases[i].mode.z)];
      const GeometricAttributes& g = want[i / kAttributeCount];
      const double ref = g.value(a);
      if (!std::isfinite(ref)) continue;
      const double x = static_cast<double>(got[i].x) + static_cast<double>(got[i].y);
      const double err =
          std::isfinite(x) && got[i].w == 1.0f ? std::abs(x - ref) / test::attributeScale(a, g) : HUGE_VAL;
      double& w = out.worst[precision][cases[i].mode.z];
      w = std::max(w, err);
    }
  }
  return out;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
  }
  return out + "\"";
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, std::isinf(x) ? "inf" : x == 0.0 ? "0" : "%.1e", x);
  return buf;
}

void writeReports(const std::string& dir, const std::string& device, const std::vector<KindErrors>& kinds) {
  std::ostringstream md, js;
  md << "| surface (" << kPoints << " points) | precision |";
  for (Attribute a : kAllAttributes) md << " " << attributeName(a) << " |";
  md << "\n|---|---|";
  for (int a = 0; a < kAttributeCount; ++a) md << "---|";
  md << "\n";
  js << "{\"device\": " << jsonString(device) << ", \"points_per_kind\": " << kPoints << ", \"kinds\": [";
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    const KindErrors& e = kinds[k];
    js << (k ? ", " : "") << "{\"surface\": \"" << e.name << "\", \"faces\": " << e.faces;
    if (!e.error.empty()) {
      md << "| " << e.name << " | FAILED: " << e.error << " |\n";
      js << ", \"error\": " << jsonString(e.error) << "}";
      continue;
    }
    for (int precision = 0; precision < 2; ++precision) {
      md << "| " << e.name << " | " << (precision == 0 ? "float" : "double") << " |";
      js << ", \"" << (precision == 0 ? "float" : "double") << "\": {";
      for (int a = 0; a < kAttributeCount; ++a) {
        md << " " << number(e.worst[precision][a]) << " |";
        const double x = e.worst[precision][a];
        js << (a ? ", " : "") << "\"" << attributeName(kAllAttributes[a])
           << "\": " << (std::isinf(x) ? "null" : number(x));
      }
      md << "\n";
      js << "}";
    }
    js << "}";
  }
  js << "]}\n";
  std::ofstream(dir + "/accuracy.md") << md.str();
  std::ofstream(dir + "/accuracy.json") << js.str();
  std::fputs(md.str().c_str(), stdout);
}

}  // namespace

int runAccuracy(const BenchConfig& config, const std::string& dir) {
  std::vector<KindErrors> kinds;
  GlContext context(GlContextOptions{eglDevicesFirst()});
  context.makeCurrent();
  bool ok = true;
  {
    test::SharedCaseRunner runner;
    for (const auto& [name, make] : gpuSuiteModels(config)) {
      try {
        kinds.push_back(measureKind(name, make(), runner));
      } catch (const std::exception& e) {
        kinds.emplace_back();
        kinds.back().name = name;
        kinds.back().error = e.what();
        ok = false;
      }
    }
  }
  writeReports(dir, context.description(), kinds);
  return ok ? 0 : 1;
}

}  // namespace ab::bench
