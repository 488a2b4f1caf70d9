#pragma once
// Shared helpers of tests/render: example scenes and models, the GL context of the test binary (one per
// process: contexts are expensive on llvmpipe), image comparison.
#include "app/scene_model.h"
#include "kernels/gpu_layout.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "render/scene.h"
#include "tests/render/shared_cases.h"

#include "geometry/model/attributes.h"
#include "geometry/model/surface_model.h"
#include "geometry/subdiv/subdiv_surface.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ab::test {

std::string examplePath(const std::string& name);
// The file names of examples/*.scene.json, sorted, and a GoogleTest parameter name for each.
std::vector<std::string> exampleSceneNames();
std::string exampleSceneTestName(const ::testing::TestParamInfo<std::string>& info);
// Loads a scene from examples/ and its model (through io, like the app).
Scene exampleScene(const std::string& name);
// An example scene loaded as the CLI loads it: surfaces and its non-geometric fields (samples, references),
// with prepareOptions() that hand the fields to prepareScene.
LoadedScene loadExample(const std::string& name);
SurfaceModel sceneModel(const Scene& scene);

// The process-wide GL context for tests that drive GL directly. Throws (the test fails) without one.
GlContext& testContext();

// Runs the cases through shared_test.comp (tests/render/shared_cases.h) on the test context (llvmpipe in
// CI), one SharedCaseRunner for the whole test binary.
std::vector<glm::vec4> runSharedCases(const shared::UniformBlock& block, const std::vector<SharedCase>& cases,
                                      const std::vector<shared::FaceParams>& faces, const std::vector<double>& knots,
                                      const std::vector<glm::dvec4>& controlPoints, bool inFloat = false,
                                      const std::vector<shared::PatchFace>& patchFaces = {},
                                      const std::vector<shared::SubPatch>& subPatches = {},
                                      const std::vector<int>& patchPoints = {});

// Control meshes whose faces are not one polynomial patch (exact mode evaluates them through OpenSubdiv's
// patch table): a cube (extraordinary vertices at every corner), a pentagonal prism with a fanned top
// (Catmull-Clark n-gon sub-faces, n = 5 and 3) and an octahedron (Loop).
ControlMesh cubeMesh();
ControlMesh ngonMesh();
ControlMesh octahedronMesh();

struct ImageAgreement {
  std::size_t compared = 0;          // covered in both images, 1-pixel erosion of the silhouette applied
  std::size_t agreeing = 0;          // every channel within the tolerance
  std::size_t coverageMismatch = 0;  // covered in one image only, away from the silhouette
  double fraction() const { return compared ? static_cast<double>(agreeing) / compared : 0.0; }
};
ImageAgreement compareImages(const RenderResult& a, const RenderResult& b, int tolerance);

}  // namespace ab::test
