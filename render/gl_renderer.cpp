#include "render/gl_renderer.h"

#include "render/gl_framebuffer.h"
#include "render/gl_program.h"
#include "shaders/embedded.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace ab {

namespace {

// The frame-constant switches of shadeFragment (kernels/glsl_compat.h) of one parameter block.
std::array<int, 9> switchesOf(const shared::BlockParams& p) {
  return {p.space,
          p.evaluation,
          p.background,
          p.lighting,
          p.edges,
          p.spans,
          p.isolines > 0 ? 1 : 0,
          p.spanDashes > 0 ? 1 : 0,
          p.bandSlot >= 0 ? 1 : 0};
}

std::string switchDefines(const std::array<int, 9>& v) {
  static const char* const names[] = {"SPACE", "EVAL",     "BACKGROUND", "LIGHTING", "EDGES",
                                      "SPANS", "ISOLINES", "DASHES",     "BANDS"};
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i)
    s += "#define AB_SWITCH_" + std::string(names[i]) + " " + std::to_string(v[i]) + "\n";
  return s;
}

}  // namespace

struct GlRenderer::Impl {
  // One program per combination of switches, compiled when a frame first needs it.
  std::map<std::array<int, 9>, std::unique_ptr<GlProgram>> programs;
  std::string sceneDefines;  // exact evaluation: loop bound (largest degree) and precision of the scene
  GLuint vao = 0;
  const PreparedScene* scene = nullptr;
  std::optional<GlBuffer> params, faces, breaks, knots, controlPoints, vertices, values, indices, bandLines,
      bandSamples, patchFaces, subPatches;
  std::unique_ptr<GlFramebuffer> target;  // kept while frames keep its size and data choice

  Impl() { glCreateVertexArrays(1, &vao); }
  const GlProgram& program(const shared::BlockParams& p) {
    const std::array<int, 9> key = switchesOf(p);
    std::unique_ptr<GlProgram>& slot = programs[key];
    if (!slot)
      slot = std::make_unique<GlProgram>(
          std::vector<std::pair<GLenum, std::string_view>>{{GL_VERTEX_SHADER, shaders::kBlocksVert},
                                                           {GL_FRAGMENT_SHADER, shaders::kBlocksFrag}},
          sceneDefines + switchDefines(key));
    return *slot;
  }
  ~Impl() { glDeleteVertexArrays(1, &vao); }
};

GlRenderer::GlRenderer(GlContext& context) {
  context.makeCurrent();
  impl_ = std::make_unique<Impl>();
}

GlRenderer::GlRenderer() : impl_(std::make_unique<Impl>()) {}

GlRenderer::~GlRenderer() = default;

void GlRenderer::setScene(const PreparedScene& scene) {
  Impl& m = *impl_;
  m.scene = &scene;
  m.sceneDefines = "#define AB_MAX_DEGREE " + std::to_string(scene.exactDegree) + "\n#define AB_EXACT_FLOAT " +
                   (scene.exactInFloat ? "1" : "0") + "\n";
  m.programs.clear();
  m.params.emplace();
  m.faces.emplace(scene.faces);
  m.breaks.emplace(scene.breaks);
  if (scene.exactInFloat) {
    // The float programs read the knot and control point buffers as float (kernels/glsl_compat.h).
    m.knots.emplace(std::vector<float>(scene.knots.begin(), scene.knots.end()));
    m.controlPoints.emplace(std::vector<glm::vec4>(scene.controlPoints.begin(), scene.controlPoints.end()));
  } else {
    m.knots.emplace(scene.knots);
    m.controlPoints.emplace(scene.controlPoints);
  }
  m.vertices.emplace(scene.vertices);
  m.values.emplace(scene.values);
  m.indices.emplace(scene.indices);
  m.bandLines.emplace(scene.bandLines);
  m.bandSamples.emplace(scene.bandSamples);
  m.patchFaces.emplace(scene.patchFaces);
  m.subPatches.emplace(scene.subPatches);
}

RenderResult GlRenderer::render(const CameraView& view, const shared::UniformBlock& block, bool readData) {
  Impl& m = *impl_;
  if (!m.scene) throw std::logic_error("GlRenderer::render without a scene");
  const int w = view.width, h = view.height;
  if (!m.target || !m.target->fits(w, h, readData)) {
    m.target.reset();
    m.target = std::make_unique<GlFramebuffer>(w, h, readData);
  }
  m.params->upload(&block, sizeof block);
  m.target->bindAndClear();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  const GlProgram& program = m.program(block.params);
  glUseProgram(program.id());
  const glm::mat4 clipFromWorld(view.clipFromWorld);
  glUniformMatrix4fv(program.uniform("uClipFromWorld"), 1, GL_FALSE, glm::value_ptr(clipFromWorld));
  const glm::vec3 eye(view.eye);
  glUniform3fv(program.uniform("uEye"), 1, glm::value_ptr(eye));
  m.params->bindStorage(shared::kBindingParams);
  m.faces->bindStorage(shared::kBindingFaces);
  m.breaks->bindStorage(shared::kBindingBreaks);
  m.knots->bindStorage(shared::kBindingKnots);
  m.controlPoints->bindStorage(shared::kBindingControlPoints);
  m.vertices->bindStorage(shared::kBindingVertices);
  m.values->bindStorage(shared::kBindingValues);
  m.indices->bindStorage(shared::kBindingIndices);
  m.bandLines->bindStorage(shared::kBindingBandLines);
  m.bandSamples->bindStorage(shared::kBindingBandSamples);
  m.patchFaces->bindStorage(shared::kBindingPatchFaces);
  m.subPatches->bindStorage(shared::kBindingSubPatches);
  glBindVertexArray(m.vao);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.scene->indices.size()));

  RenderResult out = m.target->readBack();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) throw std::runtime_error("OpenGL error " + std::to_string(err) + " while rendering");
  return out;
}

}  // namespace ab
