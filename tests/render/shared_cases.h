#pragma once
// The compute-shader harness of shaders/shared_test.comp without GoogleTest, so that both tests/render and
// attrblocks_bench (the GPU accuracy mode of scripts/run-gpu.sh) run the shared kernels on the GPU the same
// way: cases in, one vec4 per case out. Also the scale an attribute's error is judged relative to.
#include "kernels/gpu_layout.h"
#include "render/gl_program.h"
#include "render/prepared_scene.h"

#include "geometry/model/attributes.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ab::test {

// One case of shaders/shared_test.comp: mode.x picks the function, args and mode.yz are its inputs.
struct SharedCase {
  glm::vec4 args;
  glm::ivec4 mode;
};

// Runs cases through shared_test.comp on the GL context current on the calling thread, compiling one
// program per precision on first use (compiling takes a while on llvmpipe). `inFloat` compiles the kernels'
// float evaluation path (AB_EXACT_FLOAT 1; knots and control points go up in float). Patch faces
// (kernels/patch_eval.h) need a PreparedScene's patchFaces, subPatches and patchPoints. Throws std::runtime_error on a
// GL error. Destroy it while its context is still current.
class SharedCaseRunner {
 public:
  std::vector<glm::vec4> run(const shared::UniformBlock& block, const std::vector<SharedCase>& cases,
                             const std::vector<shared::FaceParams>& faces, const std::vector<double>& knots,
                             const std::vector<glm::dvec4>& controlPoints, bool inFloat = false,
                             const std::vector<shared::PatchFace>& patchFaces = {},
                             const std::vector<shared::SubPatch>& subPatches = {},
                             const std::vector<int>& patchPoints = {});

 private:
  std::map<std::string, std::unique_ptr<GlProgram>> programs_;
};

// The face data (faces, knots, control points, patch tables) of `model` as the fragment stage gets them,
// prepared with the coarsest tessellation (only the face data matter to the kernels); `name` names the
// scene in errors.
PreparedScene prepareFaceData(const SurfaceModel& model, const std::string& name);

// The scale an attribute's error is relative to: its family's magnitude at that point (so a component
// that is zero up to rounding, e.g. Suv on a surface of revolution, is not judged relative to itself).
double attributeScale(Attribute a, const GeometricAttributes& g);

}  // namespace ab::test
