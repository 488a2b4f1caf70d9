// Exact mode on the subdivision faces that are not one polynomial patch: OpenSubdiv's adaptive patch table
// evaluated through OpenSubdiv's GLSL patch basis (kernels/patch_eval.h), read back from a compute shader
// (shaders/shared_test.comp) at 1000 random points per face type and compared with the CPU
// (SubdivFace::evaluate + computeAttributes, what probe prints; the patch found through Far::PatchMap, on the
// GPU through the face's copy of its quadtree, so the values agree only where both find the same patch):
// irregular Catmull-Clark quads (a cube), creased quads, n-gon sub-faces (triangles and pentagons under
// Catmull-Clark) and Loop triangles (an octahedron). Then the rendered pixels: every pixel's value in the GL
// data target against the CPU at the pixel's (u,v), and the GL picture against the CPU renderer.
#include "render_fixtures.h"

#include "render/gl_renderer.h"
#include "render/prepared_scene.h"
#include "render/scene_renderer.h"

#include "geometry/model/attributes.h"
#include "geometry/subdiv/subdiv_surface.h"
#include "io/model_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

namespace ab {
namespace {

struct FaceType {
  std::string name;
  SurfaceModel model;
};

std::vector<FaceType> faceTypes() {
  std::vector<FaceType> types;
  types.push_back({"irregular Catmull-Clark quads (cube)", buildSubdivModel(test::cubeMesh(), SubdivScheme::Catmark)});
  types.push_back(
      {"creased Catmull-Clark quads", loadModel(std::string(AB_TEST_DATA_DIR) + "/catmark_cube_creases1.obj")});
  types.push_back({"Catmull-Clark n-gon sub-faces", buildSubdivModel(test::ngonMesh(), SubdivScheme::Catmark)});
  types.push_back({"Loop triangles (octahedron)", buildSubdivModel(test::octahedronMesh(), SubdivScheme::Loop)});
  return types;
}

PreparedScene prepare(const SurfaceModel& model, const std::string& attribute = "K") {
  const Scene scene = parseScene(R"({"surface": "x", "attributes": [")" + attribute + R"("], "evaluation": "exact"})",
                                 "patch.scene.json");
  PrepareOptions coarse;
  coarse.maxTriangles = 20000;
  return prepareScene(scene, model, coarse);
}

// 1000 random (face, s, t) on the surface (n-gon tiles and Loop triangles: only covered parameters), in
// float as the fragment stage sees them.
std::vector<std::pair<int, glm::vec2>> randomPoints(const SurfaceModel& model, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::pair<int, glm::vec2>> out;
  while (out.size() < 1000) {
    const int f = static_cast<int>(rng() % model.faces.size());
    const glm::vec2 st(static_cast<float>(unit(rng)), static_cast<float>(unit(rng)));
    if (model.faces[f].surface->coversParameter(st.x, st.y)) out.emplace_back(f, st);
  }
  return out;
}

struct Agreement {
  double worstDouble = 0.0, worstFloatFirstOrder = 0.0;
  int failures = 0;
};

TEST(PatchEval, GlslPatchBasisAgreesWithBfrOnEveryFaceType) {
  for (const FaceType& type : faceTypes()) {
    const PreparedScene p = prepare(type.model);
    EXPECT_EQ(p.exactFaces, static_cast<int>(type.model.faces.size())) << type.name << ": every face exact";
    std::vector<test::SharedCase> cases;
    std::vector<GeometricAttributes> want;
    const auto points = randomPoints(type.model, 13);
    for (const auto& [f, st] : points) {
      ASSERT_NE(p.faces[static_cast<std::size_t>(f)].kind, shared::kFaceInterpolated);
      want.push_back(computeAttributes(type.model.faces[f].surface->evaluate(st.x, st.y)));
      for (Attribute a : kAllAttributes) cases.push_back({{st.x, st.y, 0.0f, 0.0f}, {4, f, static_cast<int>(a), 0}});
    }
    const shared::UniformBlock block = makeUniformBlock(p, 64, 64, 0.0);
    const std::vector<glm::vec4> inDouble = test::runSharedCases(block, cases, p.faces, p.knots, p.controlPoints, false,
                                                                 p.patchFaces, p.subPatches, p.patchPoints);
    const std::vector<glm::vec4> inFloat = test::runSharedCases(block, cases, p.faces, p.knots, p.controlPoints, true,
                                                                p.patchFaces, p.subPatches, p.patchPoints);
    Agreement r;
    int patchPoints = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      patchPoints += p.faces[static_cast<std::size_t>(points[i].first)].kind == shared::kFacePatches ? 1 : 0;
      for (int a = 0; a < kAttributeCount; ++a) {
        const Attribute attr = kAllAttributes[a];
        const double x = want[i].value(attr);
        const glm::vec4 d = inDouble[i * kAttributeCount + a], fl = inFloat[i * kAttributeCount + a];
        ASSERT_EQ(d.z, 1.0f) << type.name << ": face " << points[i].first << " not evaluated exactly";
        if (!std::isfinite(x)) continue;
        // Flat parts of creased faces have second derivatives of rounding size: the floor is the first
        // derivatives' size (the face's size) for them.
        const bool second = attr == Attribute::Suu || attr == Attribute::Suv || attr == Attribute::Svv;
        const double scale =
            std::max(test::attributeScale(attr, want[i]), second ? 1e-3 * std::max(want[i].su, want[i].sv) : 0.0);
        const double errD = std::abs(static_cast<double>(d.x) + static_cast<double>(d.y) - x) / scale;
        const double errF = std::abs(static_cast<double>(fl.x) - x) / scale;
        r.worstDouble = std::max(r.worstDouble, errD);
        const bool firstOrder = attr == Attribute::Su || attr == Attribute::Sv || attr == Attribute::N;
        if (firstOrder) r.worstFloatFirstOrder = std::max(r.worstFloatFirstOrder, errF);
        if ((!(errD <= 1e-9) || (firstOrder && !(errF <= 1e-4))) && r.failures++ < 10)
          ADD_FAILURE() << type.name << ": face " << points[i].first << " (" << points[i].second.x << ", "
                        << points[i].second.y << ") " << attributeName(attr) << ": Bfr " << x << ", GLSL double "
                        << d.x + d.y << ", float " << fl.x;
      }
    }
    EXPECT_GT(patchPoints, 500) << type.name << ": most points should lie on patch-table faces";
    std::cout << "[ info ] " << type.name << ": 1000 points (" << patchPoints
              << " on patch-table faces), worst relative error double " << r.worstDouble << ", float (su, sv, n) "
              << r.worstFloatFirstOrder << "\n";
  }
}

// Every covered pixel of an exact-mode picture shows the attribute at its (u,v): the data target's value
// against Bfr at the same float (u,v); the interpolated picture of the same scene does not (the check can
// fail). GL and CPU pictures agree.
TEST(PatchEval, RenderedPixelsAreExact) {
  for (const FaceType& type : faceTypes()) {
    Scene scene = parseScene(R"({"surface": "x", "attributes": ["H"], "evaluation": "exact",
                                "tiling": {"space": "parameter", "blocks": [1, 1]}, "lens": {"size": 1.0}})",
                             "patch.scene.json");
    PrepareOptions coarse;
    coarse.maxTriangles = 4000;
    double worstExact = 0.0, worstInterpolated = 0.0;
    std::size_t pixels = 0;
    for (Evaluation mode : {Evaluation::Exact, Evaluation::Interpolated}) {
      scene.evaluation = mode;
      SceneRenderer gl(scene, type.model, Backend::Gl, coarse);
      const RenderResult image = gl.renderViewport(160, 120, 0.0, true);
      double scale = 0.0;
      for (const AttributeDisplay& d : gl.prepared().displays)
        scale = std::max({scale, std::abs(d.range().lo), std::abs(d.range().hi)});
      for (std::size_t k = 0; k < image.data.size(); ++k) {
        if (!image.covered[k] || shared::pixelSlot(image.data[k]) < 0) continue;
        const glm::vec2 uv = shared::pixelUv(image.data[k]);
        const int face = shared::pixelFace(image.data[k]);
        const double want = computeAttributes(type.model.faces[face].surface->evaluate(uv.x, uv.y)).value(Attribute::H);
        if (!std::isfinite(want)) continue;
        const double err = std::abs(shared::pixelValue(image.data[k]) - want) / std::max(std::abs(want), scale);
        (mode == Evaluation::Exact ? worstExact : worstInterpolated) =
            std::max(mode == Evaluation::Exact ? worstExact : worstInterpolated, err);
        if (mode == Evaluation::Exact) ++pixels;
      }
      if (mode == Evaluation::Exact) {
        // The patch points through their indices (large meshes) draw the picture of the copies (small ones).
        const std::size_t direct = GlRenderer::setDirectPatchBytes(0);
        SceneRenderer indexed(scene, type.model, Backend::Gl, coarse);
        const RenderResult viaIndices = indexed.renderViewport(160, 120, 0.0, true);
        GlRenderer::setDirectPatchBytes(direct);
        EXPECT_EQ(viaIndices.color.rgba, image.color.rgba) << type.name;
        EXPECT_EQ(viaIndices.data, image.data) << type.name;
        SceneRenderer cpu(scene, type.model, Backend::Cpu, coarse);
        const test::ImageAgreement agreement = test::compareImages(image, cpu.renderViewport(160, 120, 0.0), 3);
        EXPECT_GE(agreement.fraction(), 0.99) << type.name << ": GL and CPU pictures";
      }
    }
    EXPECT_GT(pixels, 2000u) << type.name;
    EXPECT_LT(worstExact, 1e-5) << type.name << ": exact pixels against Bfr";
    EXPECT_GT(worstInterpolated, 1e-3) << type.name << ": interpolated pixels should not pass the exactness check";
    std::cout << "[ info ] " << type.name << ": " << pixels << " pixels, worst relative error of H: exact "
              << worstExact << ", interpolated " << worstInterpolated << "\n";
  }
}

}  // namespace
}  // namespace ab
