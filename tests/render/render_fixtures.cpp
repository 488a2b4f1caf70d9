#include "render_fixtures.h"

#include "render/gl_program.h"
#include "shaders/embedded.h"

#include "io/model_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

namespace ab::test {

std::string examplePath(const std::string& name) { return std::string(AB_SOURCE_DIR) + "/examples/" + name; }

std::vector<std::string> exampleSceneNames() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(AB_SOURCE_DIR) + "/examples")) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 11 && name.ends_with(".scene.json")) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string exampleSceneTestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param.substr(0, info.param.size() - 11);
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

Scene exampleScene(const std::string& name) { return loadScene(examplePath(name)); }

LoadedScene loadExample(const std::string& name) { return loadSceneOrSurface(examplePath(name)); }

// As the CLI loads it (B-rep edges included).
SurfaceModel sceneModel(const Scene& scene) { return loadSceneSurfaces(scene); }

GlContext& testContext() {
  static std::unique_ptr<GlContext> context = std::make_unique<GlContext>();
  context->makeCurrent();
  return *context;
}

std::vector<glm::vec4> runSharedCases(const shared::UniformBlock& block, const std::vector<SharedCase>& cs,
                                      const std::vector<shared::FaceParams>& faces, const std::vector<double>& knots,
                                      const std::vector<glm::dvec4>& cps, bool inFloat,
                                      const std::vector<shared::PatchFace>& patchFaces,
                                      const std::vector<shared::SubPatch>& subPatches,
                                      const std::vector<int>& patchPoints) {
  testContext();
  static SharedCaseRunner runner;  // its programs live as long as the test context
  return runner.run(block, cs, faces, knots, cps, inFloat, patchFaces, subPatches, patchPoints);
}

ControlMesh cubeMesh() {
  ControlMesh m;
  m.points = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
  m.faceSizes = {4, 4, 4, 4, 4, 4};
  m.faceVertices = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6, 3, 0, 4, 7};
  return m;
}

// A pentagonal prism (a little irregular): pentagon bottom, five quads around, the top fanned into three
// triangles, so Catmull-Clark splits n = 5 and n = 3 faces into sub-faces.
ControlMesh ngonMesh() {
  ControlMesh m;
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < 5; ++k) {
      const double a = 2.0 * M_PI * k / 5.0;
      m.points.emplace_back(std::cos(a), std::sin(a) * (1.0 + 0.2 * k), z ? 1.3 : 0.0);
    }
  m.faceSizes = {5, 4, 4, 4, 4, 4, 3, 3, 3};
  m.faceVertices = {4, 3, 2, 1, 0,  // bottom pentagon (outward: clockwise seen from above)
                    0, 1, 6, 5, 1, 2, 7, 6, 2, 3, 8, 7, 3, 4, 9,
                    8, 4, 0, 5, 9, 5, 6, 7, 5, 7, 8, 5, 8, 9};  // top: three triangles
  return m;
}

ControlMesh octahedronMesh() {
  ControlMesh m;
  m.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1.3, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -0.8}};
  m.faceSizes = std::vector<int>(8, 3);
  m.faceVertices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  return m;
}

ImageAgreement compareImages(const RenderResult& a, const RenderResult& b, int tolerance) {
  ImageAgreement r;
  const int w = a.color.width, h = a.color.height;
  auto both = [&](int x, int y) {
    const std::size_t k = static_cast<std::size_t>(y) * w + x;
    return a.covered[k] && b.covered[k];
  };
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * w + x;
      // 1-pixel erosion: the pixel and its 4 neighbours must be covered in both images.
      const bool interior = both(x, y) && both(x - 1, y) && both(x + 1, y) && both(x, y - 1) && both(x, y + 1);
      if (!interior) {
        const bool anyA = a.covered[k], anyB = b.covered[k];
        const bool nearEdge = !(a.covered[k - 1] == anyA && a.covered[k + 1] == anyA && a.covered[k - w] == anyA &&
                                a.covered[k + w] == anyA);
        if (anyA != anyB && !nearEdge) ++r.coverageMismatch;
        continue;
      }
      ++r.compared;
      const std::uint8_t* pa = a.color.pixel(x, y);
      const std::uint8_t* pb = b.color.pixel(x, y);
      bool ok = true;
      for (int c = 0; c < 3; ++c) ok = ok && std::abs(int(pa[c]) - int(pb[c])) <= tolerance;
      if (ok) ++r.agreeing;
    }
  return r;
}

}  // namespace ab::test
