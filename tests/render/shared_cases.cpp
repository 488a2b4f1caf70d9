#include "tests/render/shared_cases.h"

#include "shaders/embedded.h"
#include "tests/render/kernel_test_buffers.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace ab::test {

std::vector<glm::vec4> SharedCaseRunner::run(const shared::UniformBlock& block, const std::vector<SharedCase>& cs,
                                             const std::vector<shared::FaceParams>& faces,
                                             const std::vector<double>& knots, const std::vector<glm::dvec4>& cps,
                                             bool inFloat, const std::vector<shared::PatchFace>& patchFaces,
                                             const std::vector<shared::SubPatch>& subPatches,
                                             const std::vector<int>& patchPoints) {
  const std::string defines = inFloat ? "#define AB_EXACT_FLOAT 1\n" : "";
  std::unique_ptr<GlProgram>& program = programs_[defines];
  if (!program)
    program = std::make_unique<GlProgram>(
        std::vector<std::pair<GLenum, std::string_view>>{{GL_COMPUTE_SHADER, shaders::kSharedTestComp}}, defines);
  GlBuffer input(cs), output(std::vector<glm::vec4>(cs.size(), glm::vec4(-99.0f)));
  std::optional<KernelTestBuffers> buffers;
  if (inFloat)
    buffers.emplace(block, faces, std::vector<float>(knots.begin(), knots.end()),
                    std::vector<glm::vec4>(cps.begin(), cps.end()));
  else
    buffers.emplace(block, faces, knots, cps);
  GlBuffer patchFacesBuf(patchFaces), subPatchesBuf(subPatches),
      patchPointsBuf(patchPoints.empty() ? std::vector<int>{0} : patchPoints);
  patchFacesBuf.bindStorage(shared::kBindingPatchFaces);
  subPatchesBuf.bindStorage(shared::kBindingSubPatches);
  patchPointsBuf.bindStorage(shared::kBindingPatchPoints);
  glUseProgram(program->id());
  // Work-group counts are limited (65535 guaranteed): dispatch in chunks of buffer ranges (offsets stay
  // multiples of 256 bytes, the largest storage-buffer offset alignment in use).
  constexpr std::size_t kChunk = 32768;
  for (std::size_t first = 0; first < cs.size(); first += kChunk) {
    const std::size_t n = std::min(kChunk, cs.size() - first);
    glBindBufferRange(GL_SHADER_STORAGE_BUFFER, shared::kBindingTestInput, input.id(),
                      static_cast<GLintptr>(first * sizeof(SharedCase)),
                      static_cast<GLsizeiptr>(n * sizeof(SharedCase)));
    glBindBufferRange(GL_SHADER_STORAGE_BUFFER, shared::kBindingTestOutput, output.id(),
                      static_cast<GLintptr>(first * sizeof(glm::vec4)), static_cast<GLsizeiptr>(n * sizeof(glm::vec4)));
    glDispatchCompute(static_cast<GLuint>(n), 1, 1);
  }
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<glm::vec4> results(cs.size());
  glGetNamedBufferSubData(output.id(), 0, static_cast<GLsizeiptr>(results.size() * sizeof(glm::vec4)), results.data());
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) throw std::runtime_error("OpenGL error " + std::to_string(err) + " in shared_test.comp");
  return results;
}

PreparedScene prepareFaceData(const SurfaceModel& model, const std::string& name) {
  const Scene scene = parseScene(R"({"surface": "x", "attributes": ["K"]})", name + ".scene.json");
  PrepareOptions coarse;
  coarse.tolerance = 1e30;
  coarse.maxTriangles = 1000;
  return prepareScene(scene, model, coarse);
}

double attributeScale(Attribute a, const GeometricAttributes& g) {
  const double curvature = std::max({std::abs(g.k1), std::abs(g.k2), 1e-3});
  switch (a) {
    case Attribute::Su:
    case Attribute::Sv:
      return std::max(g.su, g.sv);
    case Attribute::Suv:
    case Attribute::Suu:
    case Attribute::Svv:
      return std::max({g.suu, g.suv, g.svv});
    case Attribute::N:
      return std::max(g.su, g.sv) * std::max(g.su, g.sv);
    case Attribute::K:
      return curvature * curvature;
    default:
      return curvature;
  }
}

}  // namespace ab::test
