// The shared lens/ramp/basis kernels (kernels/) in C++ against hand-computed expectations, and the
// same cases in GLSL through a compute shader readback, so the fragment stage and the CPU renderer are
// known to agree on the logic itself, not only on the pictures.
#include "kernel_test_buffers.h"
#include "render_fixtures.h"

#include "kernels/attribute_blocks.h"
#include "render/gl_program.h"
#include "shaders/embedded.h"

#include "geometry/model/attributes.h"
#include "geometry/model/gpu_encoding.h"
#include "geometry/nurbs/nurbs_surface.h"
#include "io/model_loader.h"
#include "render/prepared_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

namespace ab {
namespace {

using shared::BlockParams;
using shared::RampParams;

// A 2 x 3 layout (slots 0..5 row-major, one blank cell), 2 x 1 blocks per face, lens 0.5.
shared::UniformBlock testBlock() {
  shared::UniformBlock b{};
  BlockParams& p = b.params;
  p.rows = 2;
  p.columns = 3;
  p.space = shared::kSpaceParameter;
  p.evaluation = shared::kEvalExact;
  p.tilingX = 2.0f;
  p.tilingY = 1.0f;
  p.lensSize = 0.5f;
  p.viewportWidth = 640.0f;
  p.viewportHeight = 480.0f;
  p.noDataColor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  const int cells[6] = {0, 1, 2, 3, -1, 5};
  for (int i = 0; i < shared::kMaxCells; ++i) p.cells[i / 4][i % 4] = i < 6 ? cells[i] : -1;
  // Ramp 0: black -> white on [0, 10]. Ramp 1: blue, white, red diverging about 0 on [-1, 3].
  // Ramp 2: ramp 0 in 4 steps. Ramp 3: ramp 0 on a log scale over [1, 100].
  auto twoColour = [](RampParams& r, float lo, float hi) {
    r.lo = lo;
    r.hi = hi;
    r.kind = shared::kRampSequential;
    r.scale = shared::kScaleLinear;
    r.stopCount = 2;
    r.attributeCode = shared::kAttrNone;
    r.stops[0] = glm::vec4(0.0f, 0.0f, 0.0f, 0.0f);
    r.stops[1] = glm::vec4(1.0f, 1.0f, 1.0f, 1.0f);
  };
  twoColour(b.ramps[0], 0.0f, 10.0f);
  RampParams& d = b.ramps[1];
  d.lo = -1.0f;
  d.hi = 3.0f;
  d.kind = shared::kRampDiverging;
  d.scale = shared::kScaleLinear;
  d.stopCount = 3;
  d.attributeCode = shared::kAttrNone;
  d.stops[0] = glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
  d.stops[1] = glm::vec4(1.0f, 1.0f, 1.0f, 0.5f);
  d.stops[2] = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
  twoColour(b.ramps[2], 0.0f, 10.0f);
  b.ramps[2].steps = 4;
  twoColour(b.ramps[3], 1.0f, 100.0f);
  b.ramps[3].scale = shared::kScaleLog;
  return b;
}

// One test case: function (mode.x), float arguments, integer arguments, the expected result.
struct Case {
  glm::vec4 args;
  glm::ivec4 mode;
};

// Cases and what the header must return for them (NaN: not checked).
struct Expected {
  Case c;
  glm::vec4 result;
};

std::vector<Expected> cases() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  return {
      // Parameter space: st (0.1, 0.3) -> cell coordinates (0.1*2*3, 0.3*1*2) = (0.6, 0.6): cell (0,0),
      // 0.1 from the lens centre < 0.25: inside, slot 0.
      {{{0.1f, 0.3f, 0, 0}, {0, 0, 0, 0}}, {0.6f, 0.6f, 0.0f, 1.0f}},
      // st (0.25, 0.3) -> (1.5, 0.6): cell (1,0), slot 1.
      {{{0.25f, 0.3f, 0, 0}, {0, 0, 0, 0}}, {1.5f, 0.6f, 1.0f, 1.0f}},
      // st (0.9, 0.8) -> (5.4, 1.6): cell (5,1): column 5 mod 3 = 2, row 1: slot cells[5] = 5.
      {{{0.9f, 0.8f, 0, 0}, {0, 0, 0, 0}}, {5.4f, 1.6f, 5.0f, 1.0f}},
      // st (0.75, 0.75) -> (4.5, 1.5): column 1 row 1 is the blank cell: -1 even inside the lens.
      {{{0.75f, 0.75f, 0, 0}, {0, 0, 0, 0}}, {4.5f, 1.5f, -1.0f, 1.0f}},
      // st (0.2, 0.3) -> (1.2, 0.6): 0.3 from the centre in x: outside the lens.
      {{{0.2f, 0.3f, 0, 0}, {0, 0, 0, 0}}, {1.2f, 0.6f, -1.0f, 0.0f}},
      // Wrap: i mod n for negative i.
      {{{0, 0, 0, 0}, {3, -1, 3, 0}}, {2.0f, 0, 0, 0}},
      {{{0, 0, 0, 0}, {3, -7, 3, 0}}, {2.0f, 0, 0, 0}},
      {{{0, 0, 0, 0}, {3, 6, 3, 0}}, {0.0f, 0, 0, 0}},
      // Ramps (colours within kRampBinTolerance): 2.5 on black..white [0,10] -> grey 0.25.
      {{{2.5f, 0, 0, 0}, {2, 0, 0, 0}}, {0.25f, 0.25f, 0.25f, 0.25f}},
      // Below and above the range clamp.
      {{{-4.0f, 0, 0, 0}, {2, 0, 0, 0}}, {0.0f, 0.0f, 0.0f, 0.0f}},
      {{{14.0f, 0, 0, 0}, {2, 0, 0, 0}}, {1.0f, 1.0f, 1.0f, 1.0f}},
      // Diverging about 0 on [-1, 3]: -0.5 is halfway down the lower half (t 0.25, blue/white mix),
      // 1.5 halfway up the upper half (t 0.75, white/red mix).
      {{{-0.5f, 0, 0, 0}, {2, 1, 0, 0}}, {0.5f, 0.5f, 1.0f, 0.25f}},
      {{{1.5f, 0, 0, 0}, {2, 1, 0, 0}}, {1.0f, 0.5f, 0.5f, 0.75f}},
      {{{0.0f, 0, 0, 0}, {2, 1, 0, 0}}, {1.0f, 1.0f, 1.0f, 0.5f}},
      // 4 steps: 2.6 -> band 1 -> t 0.375.
      {{{2.6f, 0, 0, 0}, {2, 2, 0, 0}}, {0.375f, 0.375f, 0.375f, 0.375f}},
      // Log scale over [1, 100]: 10 sits in the middle; non-positive values have no colour.
      {{{10.0f, 0, 0, 0}, {2, 3, 0, 0}}, {0.5f, 0.5f, 0.5f, 0.5f}},
      {{{-1.0f, 0, 0, 0}, {2, 3, 0, 0}}, {0.5f, 0.5f, 0.5f, -1.0f}},
      // NaN: the no-data grey.
      {{{nan, 0, 0, 0}, {2, 0, 0, 0}}, {0.5f, 0.5f, 0.5f, -1.0f}},
  };
}

// Pixel-space cases with a 120 x 80 px block of 2 x 3 cells (40 x 40 px each), lens 0.6.
shared::UniformBlock pixelBlock() {
  shared::UniformBlock b = testBlock();
  b.params.space = shared::kSpacePixel;
  b.params.tilingX = 120.0f;
  b.params.tilingY = 80.0f;
  b.params.lensSize = 0.6f;
  return b;
}

std::vector<Expected> pixelCases() {
  return {
      // (50, 10) px -> (1.25, 0.25): cell (1,0), 0.25 from the centre < 0.3: slot 1.
      {{{50.0f, 10.0f, 0, 0}, {1, 0, 0, 0}}, {1.25f, 0.25f, 1.0f, 1.0f}},
      // (100, 70) -> (2.5, 1.75): cell (2,1): slot 5.
      {{{100.0f, 70.0f, 0, 0}, {1, 0, 0, 0}}, {2.5f, 1.75f, 5.0f, 1.0f}},
      // (130, 20) -> (3.25, 0.5): next block, column 0: slot 0.
      {{{130.0f, 20.0f, 0, 0}, {1, 0, 0, 0}}, {3.25f, 0.5f, 0.0f, 1.0f}},
      // (44, 20) -> (1.1, 0.5): 0.4 from the centre: outside.
      {{{44.0f, 20.0f, 0, 0}, {1, 0, 0, 0}}, {1.1f, 0.5f, -1.0f, 0.0f}},
  };
}

// The C++ instantiation of what shared_test.comp computes.
glm::vec4 runCpp(const shared::UniformBlock& block, const Case& c) {
  shared::Context ctx;
  ctx.block = &block;
  const BlockParams& p = block.params;
  if (c.mode.x == 0 || c.mode.x == 1) {
    const glm::vec2 args(c.args.x, c.args.y);
    const glm::vec2 cc = c.mode.x == 0 ? shared::parameterCellCoord(ctx, args) : shared::pixelCellCoord(ctx, args);
    return {cc, static_cast<float>(shared::lensSlot(ctx, cc)), shared::insideLens(cc, p.lensSize) ? 1.0f : 0.0f};
  }
  if (c.mode.x == 2)
    return {shared::rampColor(ctx, c.args.x, c.mode.y, glm::vec3(p.noDataColor)),
            shared::rampPosition(ctx, c.args.x, c.mode.y)};
  return {static_cast<float>(shared::wrapIndex(c.mode.y, c.mode.z)), 0.0f, 0.0f, 0.0f};
}

// Runs the cases through shared_test.comp on the GPU (llvmpipe in CI).
std::vector<glm::vec4> runGlsl(const shared::UniformBlock& block, const std::vector<Case>& cs,
                               const std::vector<shared::FaceParams>& faces = {shared::FaceParams{}},
                               const std::vector<double>& knots = {0.0},
                               const std::vector<glm::dvec4>& cps = {glm::dvec4(0.0)}) {
  test::testContext();
  GlProgram program({{GL_COMPUTE_SHADER, shaders::kSharedTestComp}});
  const test::KernelTestBuffers buffers(block, faces, knots, cps);
  GlBuffer input(cs), output(std::vector<glm::vec4>(cs.size(), glm::vec4(-99.0f)));
  input.bindStorage(shared::kBindingTestInput);
  output.bindStorage(shared::kBindingTestOutput);
  test::dispatchCases(program, cs.size());
  std::vector<glm::vec4> results(cs.size());
  glGetNamedBufferSubData(output.id(), 0, static_cast<GLsizeiptr>(results.size() * sizeof(glm::vec4)), results.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  return results;
}

// Continuous ramps colour a value with the colour at the centre of the 1/kRampTableSize of [0,1] its position
// falls in (rampColor): within one such bin times the ramp's steepest slope (2 per unit for the ramps of
// testBlock) of the exact interpolation between stops, whichever side of a bin edge a position lands.
constexpr float kRampBinTolerance = 2.0f / static_cast<float>(shared::kRampTableSize) + 2e-6f;

void expectNear(const glm::vec4& got, const glm::vec4& want, const std::string& what, float colorTolerance = 2e-6f) {
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(got[k], want[k], k < 3 ? colorTolerance : 2e-6f) << what << " component " << k;
}
float caseColorTolerance(const Case& c) { return c.mode.x == 2 ? kRampBinTolerance : 2e-6f; }

TEST(SharedHeaderCpp, ParameterSpaceCellsLensesRampsAndWrap) {
  const shared::UniformBlock block = testBlock();
  for (const Expected& e : cases())
    expectNear(runCpp(block, e.c), e.result, "mode " + std::to_string(e.c.mode.x), caseColorTolerance(e.c));
}

// The colour of a continuous ramp is the exact stop interpolation at the centre of the position's bin, the
// texel GlRenderer's ramp table holds; banded ramps keep their bands' centres (the 4-step case above).
TEST(SharedHeaderCpp, RampColourIsTheColourAtTheCentreOfThePositionsBin) {
  const shared::UniformBlock block = testBlock();
  shared::Context ctx;
  ctx.block = &block;
  const float n = static_cast<float>(shared::kRampTableSize);
  for (int ramp : {0, 1})
    for (int i : {0, 1, 7, 1000, 2047, 2048, 3001, 4095}) {
      for (float f : {0.1f, 0.5f, 0.9f}) {
        const float t = (static_cast<float>(i) + f) / n;
        // The value at position t: ramp 0 maps [0, 10] onto [0, 1], ramp 1 [-1, 0] and [0, 3] onto the halves.
        const float value = ramp == 0 ? 10.0f * t : t < 0.5f ? 2.0f * t - 1.0f : 6.0f * (t - 0.5f);
        ASSERT_NEAR(shared::rampPosition(ctx, value, ramp), t, 2e-6f);
        const glm::vec3 got = shared::rampColor(ctx, value, ramp, glm::vec3(0.5f));
        const glm::vec3 centre = shared::stopColor(ctx, (static_cast<float>(i) + 0.5f) / n, ramp);
        const glm::vec3 exact = shared::stopColor(ctx, t, ramp);
        for (int k = 0; k < 3; ++k) {
          EXPECT_EQ(got[k], centre[k]) << "ramp " << ramp << " bin " << i << " + " << f << " channel " << k;
          EXPECT_NEAR(got[k], exact[k], 1.0f / n + 1e-6f) << "ramp " << ramp << " bin " << i << " channel " << k;
        }
      }
    }
}

TEST(SharedHeaderCpp, PixelSpaceCells) {
  const shared::UniformBlock block = pixelBlock();
  for (const Expected& e : pixelCases()) expectNear(runCpp(block, e.c), e.result, "pixel case");
}

TEST(SharedHeaderCpp, PhaseShiftsTheLayoutAndWrapsPerBlock) {
  shared::UniformBlock block = testBlock();
  shared::Context ctx;
  ctx.block = &block;
  auto slotAt = [&](glm::vec2 st) { return shared::lensSlot(ctx, shared::parameterCellCoord(ctx, st)); };
  const glm::vec2 st(0.1f, 0.3f);  // cell (0,0) at phase 0: slot 0
  block.params.phaseX = 1.0f;      // one cell to the right: the point now sees column -1 = 2
  EXPECT_EQ(slotAt(st), 2);
  block.params.phaseX = 3.0f;  // a whole block (kc = 3 cells): back to slot 0
  EXPECT_EQ(slotAt(st), 0);
  block.params.phaseY = 2.0f;  // a whole block in v (kr = 2)
  EXPECT_EQ(slotAt(st), 0);
  block.params.phaseY = -1.0f;  // one row: row 1 column 0 = slot 3
  EXPECT_EQ(slotAt(st), 3);
}

TEST(SharedHeaderGlsl, SameCasesAsCpp) {
  for (int space = 0; space < 2; ++space) {
    const shared::UniformBlock block = space == 0 ? testBlock() : pixelBlock();
    const std::vector<Expected> expected = space == 0 ? cases() : pixelCases();
    std::vector<Case> cs;
    for (const Expected& e : expected) cs.push_back(e.c);
    const std::vector<glm::vec4> got = runGlsl(block, cs);
    for (std::size_t i = 0; i < cs.size(); ++i) {
      expectNear(got[i], expected[i].result, "GLSL case " + std::to_string(i), caseColorTolerance(cs[i]));
      expectNear(got[i], runCpp(block, cs[i]), "GLSL vs C++ case " + std::to_string(i), caseColorTolerance(cs[i]));
    }
  }
}

// The shared double-precision NURBS evaluator (C++ and GLSL) against geometry's NurbsSurface + attributes
// on the rational torus, at points inside spans, on knots and at the domain ends.
TEST(SharedHeaderGlsl, ExactNurbsAttributesMatchGeometry) {
  const SurfaceModel model = loadModel(std::string(AB_SOURCE_DIR) + "/examples/torus.obj");
  ASSERT_TRUE(model.faces[0].surface->nurbsData());
  const NurbsSurface& nurbs = *model.faces[0].surface->nurbsData()->surface;
  // The face's buffers as the product encodes them (geometry/nurbs/nurbs_gpu.cpp).
  shared::FaceParams fp{};
  shared::PatchFace pf{};
  std::vector<double> knots;
  std::vector<glm::dvec4> cps;
  std::vector<shared::SubPatch> subPatches;
  std::vector<int> patchPoints;
  GpuEncodingCache cache;
  GpuFaceEncoder encoder{knots, cps, subPatches, patchPoints, fp, pf, cache};
  fp.kind = model.faces[0].surface->encodeForGpu(model.faces[0].domain, encoder);
  ASSERT_EQ(fp.kind, shared::kFaceNurbs);
  const std::vector<shared::FaceParams> faces = {fp};
  shared::UniformBlock block = testBlock();
  shared::Context ctx;
  ctx.block = &block;
  ctx.faces = faces.data();
  ctx.knots = knots.data();
  ctx.controlPoints = cps.data();
  const float uvs[][2] = {{0.1f, 0.2f}, {0.25f, 0.6f}, {0.0f, 0.0f}, {1.0f, 1.0f}, {0.77f, 0.5f}, {0.4f, 0.93f}};
  std::vector<Case> cs;
  std::vector<double> want;
  for (const auto& uv : uvs)
    for (Attribute a : kAllAttributes) {
      cs.push_back({{uv[0], uv[1], 0.0f, 0.0f}, {4, 0, attributeCode(a), 0}});
      want.push_back(computeAttributes(nurbs.evaluate(uv[0], uv[1])).value(a));
    }
  const std::vector<glm::vec4> got = runGlsl(block, cs, faces, knots, cps);
  for (std::size_t i = 0; i < cs.size(); ++i) {
    bool evaluated = false;
    const double cpp = shared::faceAttribute(ctx, 0, cs[i].args.x, cs[i].args.y, cs[i].mode.z, evaluated);
    ASSERT_TRUE(evaluated);
    ASSERT_FALSE(std::isnan(cpp));
    const double tol = 1e-10 * std::max(1.0, std::abs(want[i]));
    EXPECT_NEAR(cpp, want[i], tol) << "C++ case " << i;
    const double glsl = static_cast<double>(got[i].x) + static_cast<double>(got[i].y);
    EXPECT_EQ(got[i].z, 1.0f);
    EXPECT_NEAR(glsl, want[i], 1e-9 * std::max(1.0, std::abs(want[i]))) << "GLSL case " << i;
  }
}

}  // namespace
}  // namespace ab

namespace ab {
namespace {

// CAD faces keep their native (angle) parameters through a half-angle map onto the NURBS; exact mode maps
// them in the shader too. Every reparameterized face of the STEP sample against geometry's evaluator.
TEST(SharedHeaderGlsl, ReparameterizedCadFacesMatchGeometry) {
  const Scene scene = parseScene(R"({"surface": "cad_sample.step", "attributes": ["K"]})",
                                 std::string(AB_TEST_DATA_DIR) + "/cad.scene.json");
  const SurfaceModel model = test::sceneModel(scene);
  PrepareOptions coarse;
  coarse.tolerance = 1.0;
  const PreparedScene p = prepareScene(scene, model, coarse);
  const shared::UniformBlock block = makeUniformBlock(p, 64, 64, 0.0);
  const shared::Context ctx = makeContext(p, block);
  std::vector<Case> cs;
  std::vector<double> want;
  int mapped = 0;
  for (std::size_t f = 0; f < model.faces.size(); ++f) {
    if (p.faces[f].kind != shared::kFaceNurbs) continue;
    mapped += p.faces[f].mapCountU > 0 || p.faces[f].mapCountV > 0;
    const ParamDomain& d = model.faces[f].domain;
    for (double a : {0.2, 0.5, 0.8})
      for (double b : {0.3, 0.7}) {
        const float u = static_cast<float>(d.u0 + a * (d.u1 - d.u0)), v = static_cast<float>(d.v0 + b * (d.v1 - d.v0));
        for (Attribute attr : {Attribute::Su, Attribute::Sv, Attribute::Suu, Attribute::H}) {
          const double x = computeAttributes(model.faces[f].surface->evaluate(u, v)).value(attr);
          if (!std::isfinite(x)) continue;
          cs.push_back({{u, v, 0.0f, 0.0f}, {4, static_cast<int>(f), attributeCode(attr), 0}});
          want.push_back(x);
        }
      }
  }
  ASSERT_GT(mapped, 0) << "the sample should have faces with angle parameters";
  ASSERT_GT(cs.size(), 20u);
  const std::vector<glm::vec4> got = runGlsl(block, cs, p.faces, p.knots, p.controlPoints);
  for (std::size_t i = 0; i < cs.size(); ++i) {
    bool evaluated = false;
    const double cpp = shared::faceAttribute(ctx, cs[i].mode.y, cs[i].args.x, cs[i].args.y, cs[i].mode.z, evaluated);
    ASSERT_TRUE(evaluated);
    const double scale = std::max(std::abs(want[i]), 1e-3 * std::abs(want[i]) + 1e-9);
    EXPECT_NEAR(cpp, want[i], 2e-5 * scale) << "C++ face " << cs[i].mode.y << " attribute " << cs[i].mode.z;
    EXPECT_NEAR(static_cast<double>(got[i].x) + got[i].y, want[i], 2e-5 * scale) << "GLSL face " << cs[i].mode.y;
  }
}

}  // namespace
}  // namespace ab
