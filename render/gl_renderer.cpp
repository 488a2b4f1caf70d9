#include "render/gl_renderer.h"

#include "kernels/attribute_blocks.h"
#include "render/gl_framebuffer.h"
#include "render/gl_program.h"
#include "shaders/embedded.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace ab {

namespace {

// What a fragment program writes: the colour (and data) of a frame, from its own evaluation or from the
// value cache's layers, or the values pass that fills those layers.
enum class Pass { Shade = 0, ShadeFromCache = 1, Values = 2 };

// The frame-constant switches of shadeFragment (kernels/glsl_compat.h) of one parameter block, and the pass.
// The values pass depends on the evaluation only: one program serves every look of the frame.
using ProgramKey = std::array<int, 12>;
ProgramKey programKey(const shared::UniformBlock& block, Pass pass) {
  const shared::BlockParams& p = block.params;
  // Whether a slot shows a highlight attribute, and whether a ramp the frame draws (slots, bands) is on a
  // log scale: frames without them leave that code out of the program.
  int highlight = 0, logScale = 0;
  for (int i = 0; i < std::min(p.slotCount, shared::kMaxSlots); ++i) {
    const int code = block.ramps[i].attributeCode;
    if (shared::isHighlightCode(code)) highlight = 1;
    if (block.ramps[i].scale == shared::kScaleLog) logScale = 1;
  }
  if (p.bandSlot >= 0 && p.bandSlot < shared::kMaxSlots && block.ramps[p.bandSlot].scale == shared::kScaleLog)
    logScale = 1;
  if (pass == Pass::Values) return {0, p.evaluation, 0, 0, 0, 0, 0, 0, 0, 1, 1, static_cast<int>(pass)};
  return {p.space,
          p.evaluation,
          p.background,
          p.lighting,
          p.edges,
          p.spans,
          p.isolines > 0 ? 1 : 0,
          p.spanDashes > 0 ? 1 : 0,
          p.bandSlot >= 0 ? 1 : 0,
          highlight,
          logScale,
          static_cast<int>(pass)};
}

std::string programDefines(const ProgramKey& v) {
  static const char* const names[] = {"SPACE",    "EVAL",   "BACKGROUND", "LIGHTING",  "EDGES", "SPANS",
                                      "ISOLINES", "DASHES", "BANDS",      "HIGHLIGHT", "LOG"};
  std::string s;
  for (std::size_t i = 0; i < 11; ++i)
    s += "#define AB_SWITCH_" + std::string(names[i]) + " " + std::to_string(v[i]) + "\n";
  s += "#define AB_CACHED_VALUES " + std::string(v[11] == static_cast<int>(Pass::ShadeFromCache) ? "1" : "0") + "\n";
  s += "#define AB_VALUES_PASS " + std::string(v[11] == static_cast<int>(Pass::Values) ? "1" : "0") + "\n";
  return s;
}

// The value cache's layers: kMaxSlots floats per pixel in three RGBA32F layers of a 2D array texture (read
// by texelFetch in the shading pass), drawn as three colour attachments with their own depth buffer.
static_assert(shared::kMaxSlots == 12, "the values pass writes three RGBA32F layers");
class ValueLayers {
 public:
  ValueLayers(int width, int height) : width_(width), height_(height) {
    glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &texture_);
    glTextureStorage3D(texture_, 1, GL_RGBA32F, width, height, 3);
    glCreateRenderbuffers(1, &depth_);
    glNamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT24, width, height);
    glCreateFramebuffers(1, &fbo_);
    GLenum buffers[3];
    for (int i = 0; i < 3; ++i) {
      glNamedFramebufferTextureLayer(fbo_, GL_COLOR_ATTACHMENT0 + i, texture_, 0, i);
      buffers[i] = GL_COLOR_ATTACHMENT0 + i;
    }
    glNamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    glNamedFramebufferDrawBuffers(fbo_, 3, buffers);
    if (glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("OpenGL framebuffer of the value cache incomplete");
  }
  ~ValueLayers() {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &depth_);
    glDeleteTextures(1, &texture_);
  }
  ValueLayers(const ValueLayers&) = delete;
  ValueLayers& operator=(const ValueLayers&) = delete;

  bool fits(int width, int height) const { return width == width_ && height == height_; }
  void bindAndClear() {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width_, height_);
    const float zero[] = {0.0f, 0.0f, 0.0f, 0.0f}, one = 1.0f;
    for (int i = 0; i < 3; ++i) glClearNamedFramebufferfv(fbo_, GL_COLOR, i, zero);
    glClearNamedFramebufferfv(fbo_, GL_DEPTH, 0, &one);
  }
  GLuint texture() const { return texture_; }

 private:
  int width_, height_;
  GLuint fbo_ = 0, depth_ = 0, texture_ = 0;
};

// What the cached values depend on: the camera, the viewport, which attribute each slot shows and the
// highlight settings (zebra, isophotes); not the lenses, layout, ramps, ranges or overlays.
std::vector<double> valueKey(const CameraView& view, const shared::UniformBlock& block) {
  std::vector<double> k;
  const double* m = glm::value_ptr(view.clipFromWorld);
  k.assign(m, m + 16);
  k.insert(k.end(), {view.eye.x, view.eye.y, view.eye.z, double(view.width), double(view.height),
                     double(block.params.slotCount), double(block.params.evaluation)});
  for (const glm::vec4& x : {block.params.zebra, block.params.isophotes}) k.insert(k.end(), {x.x, x.y, x.z, x.w});
  for (int i = 0; i < block.params.slotCount; ++i) k.push_back(block.ramps[i].attributeCode);
  return k;
}

// A scene array the fragment stage reads at per-pixel indices: a std140 uniform block where it fits one
// (shaders/buffers.glsl; llvmpipe gathers those per lane instead of looping over the lanes), else a storage
// buffer.
struct SceneArray {
  std::optional<GlBuffer> buffer;
  int uniformLength = 0;  // elements of the uniform block's array; 0: a storage buffer
  void bind(GLuint binding) const {
    if (uniformLength > 0)
      buffer->bindUniform(binding);
    else
      buffer->bindStorage(binding);
  }
};

// `data` as a storage buffer, or as a uniform block of `Padded` elements (std140 strides: scalars in 16
// bytes) when it is not empty and fits `maxUniformBytes`.
template <class Padded, class T>
void fillSceneArray(SceneArray& a, const std::vector<T>& data, GLint maxUniformBytes) {
  a.uniformLength = 0;
  if (!data.empty() && data.size() * sizeof(Padded) <= static_cast<std::size_t>(maxUniformBytes)) {
    std::vector<Padded> padded;
    padded.reserve(data.size());
    for (const T& x : data) padded.push_back(Padded(x));
    a.buffer.emplace(padded);
    a.uniformLength = static_cast<int>(data.size());
  } else {
    a.buffer.emplace(data);
  }
}

// The ramp table of kernels/attribute_blocks.h rampColor: in row r, texel i < rampTexels is rampTexelColor of
// slot r's ramp and texel kRampTableSize its rampPositionMap. A row is refilled when a frame's ramp of that
// slot differs from the one it holds.
class RampTable {
 public:
  static constexpr int kWidth = shared::kRampTableSize + 1;
  RampTable() {
    glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
    glTextureStorage2D(texture_, 1, GL_RGBA32F, kWidth, shared::kMaxSlots);
    glTextureParameteri(texture_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(texture_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  ~RampTable() { glDeleteTextures(1, &texture_); }
  RampTable(const RampTable&) = delete;
  RampTable& operator=(const RampTable&) = delete;

  void update(const shared::UniformBlock& block) {
    shared::Context ctx;
    ctx.block = &block;
    std::vector<glm::vec4> row(kWidth);
    for (int r = 0; r < shared::kMaxSlots; ++r) {
      const shared::RampParams& ramp = block.ramps[r];
      if (filled_[r] && std::memcmp(&ramp, &held_[r], sizeof ramp) == 0) continue;
      std::fill(row.begin(), row.end(), glm::vec4(0.0f));
      if (ramp.stopCount >= 1 && ramp.stopCount <= shared::kMaxRampStops) {
        for (int i = 0; i < shared::rampTexels(ctx, r); ++i)
          row[i] = glm::vec4(shared::rampTexelColor(ctx, r, i), 1.0f);
      }
      row[shared::kRampTableSize] = shared::rampPositionMap(ctx, r);
      glTextureSubImage2D(texture_, 0, 0, r, kWidth, 1, GL_RGBA, GL_FLOAT, row.data());
      held_[r] = ramp;
      filled_[r] = true;
    }
  }
  void bind() const { glBindTextureUnit(shared::kTextureUnitRampTable, texture_); }

 private:
  GLuint texture_ = 0;
  std::array<shared::RampParams, shared::kMaxSlots> held_{};
  std::array<bool, shared::kMaxSlots> filled_{};
};

}  // namespace

struct GlRenderer::Impl {
  // One program per combination of switches and pass, compiled when a frame first needs it.
  std::map<ProgramKey, std::unique_ptr<GlProgram>> programs;
  std::string sceneDefines;  // exact evaluation: loop bound (largest degree) and precision of the scene
  GLuint vao = 0;
  const PreparedScene* scene = nullptr;
  std::size_t indexCount = 0;  // the scene's indices.size(), kept when adoptScene empties them
  std::optional<GlBuffer> params, vertices, values, indices, bandLines, bandSamples, patchFaces, subPatches,
      patchPoints, triangleSpans;
  SceneArray faces, breaks, knots, controlPoints;
  // The control points as a buffer texture for the patch faces (shaders/buffers.glsl AB_PATCH_TEXELS); 0: none.
  GLuint controlPointTexels = 0, patchPointTexels = 0;
  std::unique_ptr<GlFramebuffer> target;  // kept while frames keep its size and data choice
  bool cacheValues = false;
  std::unique_ptr<ValueLayers> layers;  // the value cache, holding the values of `layersKey` (empty: none)
  std::vector<double> layersKey;
  RampTable rampTable;

  Impl() { glCreateVertexArrays(1, &vao); }
  const GlProgram& program(const shared::UniformBlock& block, Pass pass) {
    const ProgramKey key = programKey(block, pass);
    std::unique_ptr<GlProgram>& slot = programs[key];
    if (!slot)
      slot = std::make_unique<GlProgram>(
          std::vector<std::pair<GLenum, std::string_view>>{{GL_VERTEX_SHADER, shaders::kBlocksVert},
                                                           {GL_FRAGMENT_SHADER, shaders::kBlocksFrag}},
          sceneDefines + programDefines(key));
    return *slot;
  }
  // Draws the scene's triangles with the program of `pass` into the bound framebuffer.
  void draw(const CameraView& view, const shared::UniformBlock& block, Pass pass) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    const GlProgram& prog = program(block, pass);
    glUseProgram(prog.id());
    const glm::mat4 clipFromWorld(view.clipFromWorld);
    glUniformMatrix4fv(prog.uniform("uClipFromWorld"), 1, GL_FALSE, glm::value_ptr(clipFromWorld));
    const glm::vec3 eye(view.eye);
    glUniform3fv(prog.uniform("uEye"), 1, glm::value_ptr(eye));
    if (pass == Pass::ShadeFromCache) {
      glBindTextureUnit(0, layers->texture());
      glUniform1i(prog.uniform("abCachedValues"), 0);
    }
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(indexCount));
  }
  ~Impl() {
    glDeleteVertexArrays(1, &vao);
    glDeleteTextures(1, &controlPointTexels);
    glDeleteTextures(1, &patchPointTexels);
  }
  // The patch faces read the control points and their patch point indices through buffer textures where the
  // scene has patch faces and both fit one; returns the define.
  std::string makeControlPointTexels(std::size_t points, const PreparedScene& scene, bool patches) {
    glDeleteTextures(1, &controlPointTexels);
    glDeleteTextures(1, &patchPointTexels);
    controlPointTexels = patchPointTexels = 0;
    GLint maxTexels = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
    const std::size_t texels = points * (scene.exactInFloat ? 1 : 2);
    if (!patches || texels > static_cast<std::size_t>(maxTexels) ||
        scene.patchPoints.size() > static_cast<std::size_t>(maxTexels))
      return "#define AB_PATCH_TEXELS 0\n";
    glCreateTextures(GL_TEXTURE_BUFFER, 1, &controlPointTexels);
    // Double points as their 32-bit words (integer texels: a float format may flush the words that look denormal).
    glTextureBuffer(controlPointTexels, scene.exactInFloat ? GL_RGBA32F : GL_RGBA32UI, controlPoints.buffer->id());
    glCreateTextures(GL_TEXTURE_BUFFER, 1, &patchPointTexels);
    glTextureBuffer(patchPointTexels, GL_R32I, patchPoints->id());
    return "#define AB_PATCH_TEXELS 1\n";
  }
};

GlRenderer::GlRenderer(GlContext& context) {
  context.makeCurrent();
  impl_ = std::make_unique<Impl>();
}

GlRenderer::GlRenderer() : impl_(std::make_unique<Impl>()) {}

GlRenderer::~GlRenderer() = default;

void GlRenderer::setValueCache(bool on) {
  impl_->cacheValues = on;
  impl_->layers.reset();
  impl_->layersKey.clear();
}

void GlRenderer::setScene(const PreparedScene& scene) { upload(scene, nullptr); }

void GlRenderer::adoptScene(PreparedScene& scene) { upload(scene, &scene); }

namespace {

// What kinds of exact evaluation the scene's faces need (kernels/glsl_compat.h; `patches`: any patch face), as
// the programs' defines: the programs leave out the others.
std::string sceneKindDefines(const PreparedScene& scene, bool patches) {
  const bool nurbs =
      std::any_of(scene.faces.begin(), scene.faces.end(), [](auto& f) { return shared::nurbsBasedFace(f.kind); });
  const bool offsets =
      std::any_of(scene.faces.begin(), scene.faces.end(), [](auto& f) { return f.kind == shared::kFaceOffset; });
  const bool maps =
      std::any_of(scene.faces.begin(), scene.faces.end(), [](auto& f) { return f.mapCountU >= 2 || f.mapCountV >= 2; });
  const bool spansComplete = scene.triangleSpans.size() * 3 >= scene.indices.size();
  // Every triangle's control block as flat inputs (kernels/nurbs_basis.h) where the spans are known and the
  // block fits the fragment inputs beside the others: (p+1)(q+1) float vec4s up to degree 2.
  const bool flatSpan = nurbs && !offsets && spansComplete && scene.trianglesWithoutSpans == 0 && scene.exactInFloat &&
                        scene.exactDegree <= 2;
  const bool spanSearch = scene.trianglesWithoutSpans > 0 || !spansComplete;
  // The patch types present and their most control points (kernels/patch_eval.h scenePatchBasis).
  unsigned patchTypes = 0;
  int patchPoints = 3;
  for (const shared::SubPatch& p : scene.subPatches)
    if (p.type != shared::kSubPatchNode && p.type >= 0 && p.type < 32) {
      patchTypes |= 1u << p.type;
      patchPoints = std::max(patchPoints, p.controlPointCount);
    }
  const std::string patchDefines = patches ? "#define AB_PATCH_TYPES " + std::to_string(patchTypes) +
                                                 "\n#define AB_PATCH_POINTS " + std::to_string(patchPoints) + "\n"
                                           : std::string();
  return patchDefines + std::string("#define AB_SCENE_NURBS ") + (nurbs ? "1" : "0") +
         "\n#define AB_SCENE_PARAM_MAPS " + (maps ? "1" : "0") + "\n#define AB_SCENE_OFFSETS " + (offsets ? "1" : "0") +
         "\n#define AB_SCENE_PATCH_FACES " + (patches ? "1" : "0") + "\n#define AB_SCENE_SPAN_SEARCH " +
         (spanSearch ? "1" : "0") + "\n#define AB_CORNER_VALUES 1\n#define AB_RAMP_TABLE 1\n#define AB_FLAT_SPAN " +
         (flatSpan ? "1" : "0") + "\n";
}

// The patch faces' points as the fragment stage reads them. PreparedScene stores each point of a patch table once
// (patchPoints indexes controlPoints); where copies in patch order take at most kDirectPatchBytes, they follow the
// control points and the sub-patches address them directly (AB_PATCH_DIRECT: one fetch per point instead of two,
// a fifth of a patch frame), else the indices are read (GlRenderer::setDirectPatchBytes).
std::atomic<std::size_t> gDirectPatchBytes{std::size_t{64} << 20};
struct PatchPointLayout {
  bool direct = false;
  std::vector<glm::dvec4> controlPoints;     // direct: the scene's, then the copies
  std::vector<shared::SubPatch> subPatches;  // direct: firstControlPoint into controlPoints
};
PatchPointLayout patchPointLayout(const PreparedScene& scene, bool patches) {
  PatchPointLayout out;
  out.direct = patches && scene.patchPoints.size() * sizeof(glm::dvec4) <= gDirectPatchBytes.load();
  if (!out.direct) return out;
  out.controlPoints.reserve(scene.controlPoints.size() + scene.patchPoints.size());
  out.controlPoints = scene.controlPoints;
  const int base = static_cast<int>(out.controlPoints.size());
  for (int k : scene.patchPoints) out.controlPoints.push_back(scene.controlPoints[static_cast<std::size_t>(k)]);
  out.subPatches = scene.subPatches;
  for (shared::SubPatch& p : out.subPatches)
    if (p.type != shared::kSubPatchNode) p.firstControlPoint += base;
  return out;
}

// Empties `v` and gives its memory back (an adopted scene's array once uploaded).
template <class T>
void release(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

}  // namespace

std::size_t GlRenderer::setDirectPatchBytes(std::size_t bytes) { return gDirectPatchBytes.exchange(bytes); }

void GlRenderer::upload(const PreparedScene& scene, PreparedScene* adopted) {
  Impl& m = *impl_;
  m.scene = &scene;
  m.indexCount = scene.indices.size();
  m.layers.reset();
  m.layersKey.clear();
  const bool spansComplete = scene.triangleSpans.size() * 3 >= scene.indices.size();
  // Read of the faces before an adopted scene lets them go.
  const bool patches =
      std::any_of(scene.faces.begin(), scene.faces.end(), [](auto& f) { return f.kind == shared::kFacePatches; });
  const std::string kinds = sceneKindDefines(scene, patches);
  const bool adopt = adopted != nullptr;
  GLint maxUniformBytes = 0;
  glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &maxUniformBytes);
  PatchPointLayout layout = patchPointLayout(scene, patches);
  const std::vector<glm::dvec4>& controlPoints = layout.direct ? layout.controlPoints : scene.controlPoints;
  if (scene.exactInFloat) {
    // The float programs read knots and control points as float (kernels/glsl_compat.h).
    fillSceneArray<glm::vec4>(m.controlPoints, std::vector<glm::vec4>(controlPoints.begin(), controlPoints.end()),
                              maxUniformBytes);
    fillSceneArray<glm::vec4>(m.knots, std::vector<float>(scene.knots.begin(), scene.knots.end()), maxUniformBytes);
  } else {
    fillSceneArray<glm::dvec4>(m.controlPoints, controlPoints, maxUniformBytes);
    fillSceneArray<glm::dvec2>(m.knots, scene.knots, maxUniformBytes);
  }
  m.patchPoints.emplace(scene.patchPoints.empty() || layout.direct ? std::vector<int>{0} : scene.patchPoints);
  const std::string texels = m.makeControlPointTexels(controlPoints.size(), scene, patches) +
                             "#define AB_PATCH_DIRECT " + (layout.direct ? "1" : "0") + "\n";
  std::vector<glm::dvec4>().swap(layout.controlPoints);
  if (adopt) {
    release(adopted->patchPoints);
    release(adopted->controlPoints);
    release(adopted->knots);
  }
  fillSceneArray<shared::FaceParams>(m.faces, scene.faces, maxUniformBytes);
  fillSceneArray<glm::vec4>(m.breaks, scene.breaks, maxUniformBytes);
  if (adopt) {
    release(adopted->faces);
    release(adopted->breaks);
  }
  m.sceneDefines = "#define AB_MAX_DEGREE " + std::to_string(scene.exactDegree) + "\n#define AB_EXACT_FLOAT " +
                   (scene.exactInFloat ? "1" : "0") + "\n#define AB_UNIFORM_FACES " +
                   std::to_string(m.faces.uniformLength) + "\n#define AB_UNIFORM_BREAKS " +
                   std::to_string(m.breaks.uniformLength) + "\n#define AB_UNIFORM_KNOTS " +
                   std::to_string(m.knots.uniformLength) + "\n#define AB_UNIFORM_CONTROL_POINTS " +
                   std::to_string(m.controlPoints.uniformLength) + "\n";
  m.sceneDefines += kinds + texels;
  m.programs.clear();
  m.params.emplace();
  m.vertices.emplace(scene.vertices);
  if (adopt) release(adopted->vertices);
  m.values.emplace(scene.values);
  if (adopt) release(adopted->values);
  // A scene built without prepareScene's spans (tests) searches at every pixel.
  m.triangleSpans.emplace(
      spansComplete ? scene.triangleSpans
                    : std::vector<glm::ivec2>(std::max<std::size_t>(scene.indices.size() / 3, 1), glm::ivec2(-1)));
  m.indices.emplace(scene.indices);
  if (adopt) {
    release(adopted->triangleSpans);
    release(adopted->indices);
  }
  m.bandLines.emplace(scene.bandLines);
  m.bandSamples.emplace(scene.bandSamples);
  m.patchFaces.emplace(scene.patchFaces);
  m.subPatches.emplace(layout.direct ? layout.subPatches : scene.subPatches);
  if (adopt) {
    release(adopted->bandLines);
    release(adopted->bandSamples);
    release(adopted->patchFaces);
    release(adopted->subPatches);
    release(adopted->patchSurfaces);  // the CPU renderer's evaluators (OpenSubdiv's tables among them)
  }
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
  m.params->bindUniform(shared::kBindingParams);
  m.rampTable.update(block);
  m.rampTable.bind();
  m.faces.bind(shared::kBindingFaces);
  m.breaks.bind(shared::kBindingBreaks);
  m.knots.bind(shared::kBindingKnots);
  m.controlPoints.bind(shared::kBindingControlPoints);
  if (m.controlPointTexels != 0) glBindTextureUnit(shared::kTextureUnitControlPoints, m.controlPointTexels);
  if (m.patchPointTexels != 0) glBindTextureUnit(shared::kTextureUnitPatchPoints, m.patchPointTexels);
  m.vertices->bindStorage(shared::kBindingVertices);
  m.values->bindStorage(shared::kBindingValues);
  m.indices->bindStorage(shared::kBindingIndices);
  m.bandLines->bindStorage(shared::kBindingBandLines);
  m.bandSamples->bindStorage(shared::kBindingBandSamples);
  m.patchFaces->bindStorage(shared::kBindingPatchFaces);
  m.subPatches->bindStorage(shared::kBindingSubPatches);
  m.patchPoints->bindStorage(shared::kBindingPatchPoints);
  m.triangleSpans->bindStorage(shared::kBindingTriangleSpans);
  const bool cached = m.cacheValues && block.params.evaluation == shared::kEvalExact &&
                      block.params.background != shared::kBackgroundNone;
  if (cached) {
    std::vector<double> key = valueKey(view, block);
    if (!m.layers || !m.layers->fits(w, h) || key != m.layersKey) {
      if (!m.layers || !m.layers->fits(w, h)) m.layers = std::make_unique<ValueLayers>(w, h);
      m.layers->bindAndClear();
      m.draw(view, block, Pass::Values);
      m.layersKey = std::move(key);
    }
  }
  m.target->bindAndClear();
  m.draw(view, block, cached ? Pass::ShadeFromCache : Pass::Shade);

  RenderResult out = m.target->readBack();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) throw std::runtime_error("OpenGL error " + std::to_string(err) + " while rendering");
  return out;
}

}  // namespace ab
