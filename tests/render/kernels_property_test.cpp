// Seeded property test (pbrt style) of the one copy of the surface maths: for many random rational NURBS of
// degrees 1..6 (clamped and unclamped knots, repeated interior knots) and the unit sphere (umbilics
// everywhere, poles where Su vanishes), every geometric attribute evaluated through the GLSL kernels
// (compute-shader readback, double precision) agrees with geometry's C++ path (NurbsSurface::evaluate +
// computeAttributes) to 1e-12 relative to the attribute's scale.
#include "kernel_test_buffers.h"
#include "render_fixtures.h"

#include "kernels/nurbs_eval.h"
#include "render/gl_program.h"
#include "shaders/embedded.h"
#include "tests/geometry/test_surfaces.h"

#include "base/check.h"
#include "geometry/model/attributes.h"
#include "geometry/model/gpu_encoding.h"
#include "geometry/nurbs/nurbs_surface.h"
#include "geometry/nurbs/offset_surface.h"
#include "geometry/nurbs/reparam_nurbs_surface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

namespace ab {
namespace {

// Mirrors EvalCase of shaders/kernels_test.comp (std430: 32 bytes).
struct EvalCase {
  glm::dvec2 uv;
  glm::ivec2 face;
  glm::ivec2 pad{0};
};
static_assert(sizeof(EvalCase) == 32);

// The faces, knots and control points of a list of surfaces in the storage-buffer layout.
struct FaceBuffers {
  std::vector<shared::FaceParams> faces;
  std::vector<double> knots;
  std::vector<glm::dvec4> controlPoints;

  // As the product encodes a face (geometry/nurbs/nurbs_gpu.cpp).
  void add(const Surface& s, int kind = shared::kFaceNurbs) {
    shared::FaceParams fp{};
    shared::PatchFace pf{};
    std::vector<shared::SubPatch> subPatches;
    std::vector<int> patchPoints;
    GpuEncodingCache cache;
    GpuFaceEncoder encoder{knots, controlPoints, subPatches, patchPoints, fp, pf, cache};
    fp.kind = s.encodeForGpu(s.domain(), encoder);
    CHECK_EQ(fp.kind, kind);
    faces.push_back(fp);
  }
};

struct GlslValues {
  std::vector<double> values;  // kSurfaceAttributeEnd per case
  std::vector<int> defined;
};

constexpr std::size_t kCodes = shared::kSurfaceAttributeEnd;
// The parameters of the parameterised attributes (a pull direction of no particular length).
const glm::dvec4 kParams(0.3, -0.4, 0.87, 0.0);

GlslValues runGlsl(const FaceBuffers& b, const std::vector<EvalCase>& cases) {
  test::testContext();
  GlProgram program({{GL_COMPUTE_SHADER, shaders::kKernelsTestComp}});
  const std::size_t n = cases.size() * kCodes;
  shared::UniformBlock block{};
  block.ramps[0].attributeParams = glm::vec4(kParams);
  const test::KernelTestBuffers buffers(block, b.faces, b.knots, b.controlPoints);
  GlBuffer input(cases), output(std::vector<double>(n, -99.0)), defined(std::vector<int>(n, -1));
  input.bindStorage(shared::kBindingTestInput);
  output.bindStorage(shared::kBindingTestOutput);
  defined.bindStorage(shared::kBindingTestFlags);
  test::dispatchCases(program, cases.size());
  GlslValues r{std::vector<double>(n), std::vector<int>(n)};
  glGetNamedBufferSubData(output.id(), 0, static_cast<GLsizeiptr>(n * sizeof(double)), r.values.data());
  glGetNamedBufferSubData(defined.id(), 0, static_cast<GLsizeiptr>(n * sizeof(int)), r.defined.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  return r;
}

TEST(KernelsProperty, GlslAgreesWithCppOnRandomSurfacesAndTheSphere) {
  constexpr int kSurfaces = 240, kPoints = 12;
  std::vector<NurbsSurface> surfaces;
  std::mt19937_64 rng(20261212);
  for (int k = 0; k < kSurfaces; ++k) {
    test::RandomSurfaceSpec spec;
    spec.degreeU = 1 + static_cast<int>(rng() % 6);
    spec.degreeV = 1 + static_cast<int>(rng() % 6);
    spec.rational = k % 5 != 0;
    spec.clamped = k % 3 != 0;
    spec.domainStart = k % 4 == 0 ? -2.5 : 0.0;
    spec.domainLength = k % 4 == 0 ? 7.0 : 1.0;
    surfaces.push_back(test::makeRandomSurface(1000 + k, spec));
  }
  surfaces.push_back(test::makeUnitSphere());
  FaceBuffers buffers;
  std::vector<EvalCase> cases;
  for (std::size_t f = 0; f < surfaces.size(); ++f) {
    buffers.add(surfaces[f]);
    const ParamDomain d = surfaces[f].domain();
    const bool sphere = f + 1 == surfaces.size();
    std::vector<std::pair<double, double>> uvs = test::randomParameters(d, sphere ? 400 : kPoints, 77 + f);
    // Knots and domain corners: span ends and, on the sphere, the poles.
    const std::vector<double> bu = surfaces[f].spanBreaksU(), bv = surfaces[f].spanBreaksV();
    for (std::size_t i = 0; i < std::min<std::size_t>(bu.size(), 4); ++i) uvs.emplace_back(bu[i], bv[i % bv.size()]);
    uvs.emplace_back(d.u1, d.v1);
    if (sphere)
      for (double u : {0.0, 0.3, 0.5}) {
        uvs.emplace_back(u, 0.0);
        uvs.emplace_back(u, 1.0);
      }
    for (const auto& [u, v] : uvs) cases.push_back({{u, v}, {static_cast<int>(f), 0}});
  }
  const GlslValues glsl = runGlsl(buffers, cases);
  int failures = 0, undefined = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const NurbsSurface& s = surfaces[cases[i].face.x];
    const GeometricAttributes cpp = computeAttributes(s.evaluate(cases[i].uv.x, cases[i].uv.y));
    for (int code = 0; code < shared::kSurfaceAttributeEnd; ++code) {
      const Attribute a = static_cast<Attribute>(code);
      const std::size_t k = i * kCodes + static_cast<std::size_t>(code);
      // The C++ path with the parameters as the GPU has them (float).
      const double want = cpp.value(a, glm::dvec4(glm::vec4(kParams)));
      if (std::isinf(want) && glsl.values[k] == want) continue;  // a radius along a flat direction
      if (!std::isfinite(want)) {
        ++undefined;
        if (glsl.defined[k] != 0 && failures++ < 20)
          ADD_FAILURE() << "face " << cases[i].face.x << " (" << cases[i].uv.x << ", " << cases[i].uv.y << ") "
                        << attributeName(a) << ": C++ undefined, GLSL " << glsl.values[k];
        continue;
      }
      const bool radius = a == Attribute::Rmin || a == Attribute::Rmax;
      // Radii compare as curvatures (their reciprocals), angles in degrees against 90.
      const double scale = radius                                     ? test::attributeScale(Attribute::K1, cpp)
                           : code >= shared::kGeometricAttributeCount ? 90.0
                                                                      : test::attributeScale(a, cpp);
      const double diff = radius ? std::abs(1.0 / glsl.values[k] - 1.0 / want) : std::abs(glsl.values[k] - want);
      const double err = !glsl.defined[k] ? INFINITY : diff == 0.0 ? 0.0 : diff / scale;
      worst = std::max(worst, err);
      if (!(err <= 1e-12) && failures++ < 20)
        ADD_FAILURE() << "face " << cases[i].face.x << " degrees " << s.degreeU() << "x" << s.degreeV() << " ("
                      << cases[i].uv.x << ", " << cases[i].uv.y << ") " << attributeName(a) << ": GLSL "
                      << glsl.values[k] << " C++ " << want << " relative error " << err;
    }
  }
  EXPECT_EQ(failures, 0) << "worst relative error " << worst;
  EXPECT_GT(undefined, 0) << "the sphere's poles should have undefined curvatures";
  std::cout << cases.size() << " cases, worst relative error " << worst << ", " << undefined << " undefined\n";
}

// kFaceOffset faces: the GLSL offset kernel (order-three basis of nurbs_basis.h, offset_eval.h) against geometry's
// OffsetSurface (NurbsSurface::derivativesInSpan's order three, the same offset formula) on offsets of random
// rational NURBS of degrees 1..6 and of the sphere (poles: NaN on both sides), to 1e-11 of the attribute's scale;
// offsets of a half-angle mapped sphere to 1e-6 (the GLSL map's tangents are single precision).
TEST(KernelsProperty, GlslOffsetKernelAgreesWithOffsetSurface) {
  std::vector<std::shared_ptr<const Surface>> surfaces;
  std::vector<double> tolerances;
  std::mt19937_64 rng(20261225);
  for (int k = 0; k < 60; ++k) {
    test::RandomSurfaceSpec spec;
    spec.degreeU = 1 + static_cast<int>(rng() % 6);
    spec.degreeV = 1 + static_cast<int>(rng() % 6);
    spec.rational = k % 4 != 0;
    spec.clamped = k % 3 != 0;
    auto basis = std::make_shared<NurbsSurface>(test::makeRandomSurface(5000 + k, spec));
    surfaces.push_back(std::make_shared<OffsetSurface>(basis, k % 2 ? 0.08 : -0.13));
    tolerances.push_back(1e-11);
  }
  auto sphere = std::make_shared<NurbsSurface>(test::makeUnitSphere());
  surfaces.push_back(std::make_shared<OffsetSurface>(sphere, 0.4));
  tolerances.push_back(1e-11);
  surfaces.push_back(std::make_shared<OffsetSurface>(
      std::make_shared<ReparamNurbsSurface>(sphere, ParamMap::halfAngle({0.0, 0.25, 0.5, 0.75, 1.0}),
                                            ParamMap::halfAngle({0.0, 0.5, 1.0})),
      -0.3));
  tolerances.push_back(1e-6);
  FaceBuffers buffers;
  std::vector<EvalCase> cases;
  for (std::size_t f = 0; f < surfaces.size(); ++f) {
    buffers.add(*surfaces[f], shared::kFaceOffset);
    std::vector<std::pair<double, double>> uvs = test::randomParameters(surfaces[f]->domain(), 16, 91 + f);
    if (f + 2 >= surfaces.size())
      for (double u : {0.0, 0.3}) uvs.emplace_back(u, 0.0), uvs.emplace_back(u, 1.0);  // the poles
    for (const auto& [u, v] : uvs) cases.push_back({{u, v}, {static_cast<int>(f), 0}});
  }
  const GlslValues glsl = runGlsl(buffers, cases);
  int failures = 0, undefined = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::size_t f = static_cast<std::size_t>(cases[i].face.x);
    const GeometricAttributes cpp = computeAttributes(surfaces[f]->evaluate(cases[i].uv.x, cases[i].uv.y));
    for (Attribute a : kAllAttributes) {
      const std::size_t k = i * kCodes + static_cast<std::size_t>(a);
      const double want = cpp.value(a);
      if (!std::isfinite(want)) {
        ++undefined;
        if (glsl.defined[k] != 0 && failures++ < 20) ADD_FAILURE() << "face " << f << ": C++ undefined, GLSL defined";
        continue;
      }
      const double diff = std::abs(glsl.values[k] - want);
      const double err = !glsl.defined[k] ? INFINITY : diff == 0.0 ? 0.0 : diff / test::attributeScale(a, cpp);
      worst = std::max(worst, err / tolerances[f]);
      if (!(err <= tolerances[f]) && failures++ < 20)
        ADD_FAILURE() << "face " << f << " (" << cases[i].uv.x << ", " << cases[i].uv.y << ") " << attributeName(a)
                      << ": GLSL " << glsl.values[k] << " C++ " << want << " relative error " << err;
    }
  }
  EXPECT_EQ(failures, 0) << "worst error over tolerance " << worst;
  EXPECT_GT(undefined, 0) << "the sphere's poles should be undefined";
}

}  // namespace
}  // namespace ab
