// Continuity bands (Scene::continuity, kernels/attribute_blocks.h bandCoverage) read back from the GL float
// target and the colour target. A bicubic seen from far above: x depends on u only and y on v only, so knot
// lines are image columns and rows. Its double knot u = 1 (C1, generic net: C2 broken) must show, pixel by
// pixel, the ramp colour of c2jump computed at the pixel's (u,v) by one-sided evaluation (crossingMeasures,
// not the renderer's samples); its simple knots (C2 guaranteed) the colour of 0; the band is as wide in
// pixels as configured; GL and CPU agree. On the two patches of examples/continuity_demo.obj the shared edge
// shows c1jump = 1/3, the ratio 1.5 of the cross tangents built into the file, on both faces. On a STEP part
// the B-rep edges' bands follow their pcurves and show each edge's g1angle.
#include "render_fixtures.h"

#include "kernels/attribute_blocks.h"
#include "render/scene_renderer.h"

#include "geometry/analysis/continuity.h"
#include "geometry/nurbs/nurbs_surface.h"
#include "io/model_loader.h"

#include <gtest/gtest.h>
#include <glm/mat2x2.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

namespace ab {
namespace {

// u in [0,2] with knots 0.7, 1 (double), 1.5; v in [0,1] with 0.4. Control points x = 2i/(nu-1), y = j/4,
// z seeded random: x(u) and y(v) separate.
std::shared_ptr<NurbsSurface> c1Sheet() {
  const std::vector<double> ku{0, 0, 0, 0, 0.7, 1, 1, 1.5, 2, 2, 2, 2}, kv{0, 0, 0, 0, 0.4, 1, 1, 1, 1};
  const int nu = 8, nv = 5;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> z(-0.25, 0.25);
  std::vector<glm::dvec3> pts;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) pts.emplace_back(2.0 * i / (nu - 1), j / 4.0, z(rng));
  return std::make_shared<NurbsSurface>(3, 3, ku, kv, nu, nv, pts);
}

Scene bandScene(const std::string& attribute, const std::string& range, double width, const std::string& camera,
                const std::string& lines = "all") {
  return parseScene(R"({"surface": "none.obj", "attributes": ["K", {"name": ")" + attribute +
                        R"(", "ramp": "viridis", "range": )" + range + R"(}],
    "lens": {"size": 0.0}, "lighting": false,
    "continuity": {"attribute": ")" +
                        attribute + R"(", "width": )" + std::to_string(width) + R"(, "lines": ")" + lines + R"("},
    "camera": )" + camera +
                        R"(, "image": {"legend": false}})",
                    test::examplePath("band.scene.json"));
}

const std::string kTopView =
    R"({"auto": false, "eye": [1, 0.5, 60], "target": [1, 0.5, 0], "up": [0, 1, 0], "fov": 1.5})";

struct Picture {
  RenderResult r;
  int width, height;
  std::size_t at(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
  int slot(int x, int y) const { return r.covered[at(x, y)] ? shared::pixelSlot(r.data[at(x, y)]) : -2; }
  glm::vec4 data(int x, int y) const { return r.data[at(x, y)]; }
  glm::ivec3 color(int x, int y) const {
    const std::uint8_t* p = r.color.pixel(x, y);
    return {p[0], p[1], p[2]};
  }
};

Picture render(SceneRenderer& renderer, int w, int h) { return {renderer.renderViewport(w, h, 0.0, true), w, h}; }

// The 8-bit colour the band's ramp gives a value.
glm::ivec3 rampColor8(const PreparedScene& prepared, int slot, double value) {
  const shared::UniformBlock block = makeUniformBlock(prepared, 1, 1, 0.0);
  const shared::Context ctx = makeContext(prepared, block);
  const glm::vec3 c = shared::rampColor(ctx, static_cast<float>(value), slot, glm::vec3(block.params.noDataColor));
  return glm::ivec3(glm::round(c * 255.0f));
}

int maxChannelDifference(glm::ivec3 a, glm::ivec3 b) {
  const glm::ivec3 d = glm::abs(a - b);
  return std::max({d.x, d.y, d.z});
}

// The CPU renderer draws the bands of GL picture p: where both show the band, colours within 2/255 at 99% of
// the pixels, and the whole pictures agree as closely.
void expectCpuDrawsTheSameBands(const Scene& scene, const SurfaceModel& model, const Picture& p, int band,
                                int minBandPixels) {
  SceneRenderer cpu(scene, model, Backend::Cpu);
  const Picture q = render(cpu, p.width, p.height);
  int bandPixels = 0, agree = 0;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x)
      if (p.slot(x, y) == band && q.slot(x, y) == band) {
        ++bandPixels;
        agree += maxChannelDifference(p.color(x, y), q.color(x, y)) <= 2;
      }
  EXPECT_GT(bandPixels, minBandPixels);
  EXPECT_GE(agree, 0.99 * bandPixels) << "GL and CPU band colours within 2/255";
  const test::ImageAgreement all = test::compareImages(p.r, q.r, 2);
  EXPECT_GE(all.fraction(), 0.99);
}

// c2jump across u = 1 at height v, from the two one-sided evaluations (continuity.h's definition).
double c2JumpAt(const NurbsSurface& s, double v) {
  CrossingSide a, b;
  a.d = s.evaluateSided(1.0, v, ParamSide::Below, ParamSide::Above);
  b.d = s.evaluateSided(1.0, v, ParamSide::Above, ParamSide::Above);
  const double size = 2.0;  // floors only matter on flat sides; these are not flat
  return crossingMeasures(a, b, {1e-12 * size, 1e-12 * size, 1e-12 * size})[kC2Jump];
}

TEST(ContinuityBands, C1KnotLineShowsTheRampColourOfItsC2JumpAtTheConfiguredWidth) {
  SurfaceModel model;
  const std::shared_ptr<NurbsSurface> sheet = c1Sheet();
  model.addFace(sheet);
  double worstJump = 0.0;
  for (int i = 0; i <= 20; ++i) worstJump = std::max(worstJump, c2JumpAt(*sheet, i / 20.0));
  ASSERT_GT(worstJump, 0.05) << "the generic net breaks C2 at the double knot";
  const double width = 9.0;
  const Scene scene = bandScene("c2jump", "[0, " + std::to_string(1.1 * worstJump) + "]", width, kTopView);
  SceneRenderer gl(scene, model, Backend::Gl);
  const PreparedScene& prepared = gl.prepared();
  const int band = prepared.scene.continuity.attribute;
  ASSERT_EQ(band, 1);
  const int w = 360, h = 220;
  const Picture p = render(gl, w, h);

  // Along image rows: runs of band pixels. Each row crosses u = 0.7, 1, 1.5 (v = 0.4 is a row itself).
  int checked = 0, onDoubleKnot = 0, onSimpleKnots = 0, worst = 0;
  std::vector<int> runs;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w;) {
      if (p.slot(x, y) != band) {
        ++x;
        continue;
      }
      int end = x;
      while (end < w && p.slot(end, y) == band) ++end;
      const double u = shared::pixelUv(p.data((x + end) / 2, y)).x;
      const double v = shared::pixelUv(p.data((x + end) / 2, y)).y;
      const bool crossesV = std::abs(v - 0.4) < 0.06, nearEdge = v < 0.06 || v > 0.94;
      if (!crossesV && !nearEdge) {
        runs.push_back(end - x);
        // Pixels fully inside the band (one pixel from its anti-aliased borders) show the ramp colour.
        for (int k = x + 1; k < end - 1; ++k) {
          const double vk = shared::pixelUv(p.data(k, y)).y;
          const double expected = std::abs(u - 1.0) < 0.05 ? c2JumpAt(*sheet, vk) : 0.0;
          const int d = maxChannelDifference(p.color(k, y), rampColor8(prepared, band, expected));
          worst = std::max(worst, d);
          ++checked;
          (std::abs(u - 1.0) < 0.05 ? onDoubleKnot : onSimpleKnots) += 1;
        }
      }
      x = end;
    }
  }
  EXPECT_GT(onDoubleKnot, 500);
  EXPECT_GT(onSimpleKnots, 1000);
  EXPECT_LE(worst, 3) << "band colour against the ramp colour of the computed c2jump (of " << checked << " px)";
  // Width: a pixel belongs to the band where the line covers at least half of it, so runs are width +- 1.
  ASSERT_GT(runs.size(), 300u);
  double mean = 0.0;
  for (int r : runs) {
    EXPECT_GE(r, width - 1);
    EXPECT_LE(r, width + 1);
    mean += r;
  }
  EXPECT_NEAR(mean / static_cast<double>(runs.size()), width, 0.5);
  // The v = 0.4 knot line (simple, C2) is a band along an image row of the same width.
  int rowsOnV = 0;
  for (int y = 0; y < h; ++y) rowsOnV += p.slot(w / 2 + 20, y) == band;
  EXPECT_NEAR(rowsOnV, width, 1.0);

  // The CPU renderer draws the same bands.
  expectCpuDrawsTheSameBands(scene, model, p, band, 2000);
}

TEST(ContinuityBands, SharedEdgeOfTwoObjPatchesShowsTheBuiltInTangentRatioOnBothFaces) {
  const SurfaceModel model = loadModel(test::examplePath("continuity_demo.obj"));
  // The file builds patch 1's cross tangent 1.5 times patch 0's: c1jump = (1.5 - 1) / 1.5 along the edge.
  const Scene scene =
      bandScene("c1jump", "[0, 0.5]", 12.0,
                R"({"auto": false, "eye": [2, 1, 100], "target": [2, 1, 0], "up": [0, 1, 0], "fov": 1.5})");
  SceneRenderer gl(scene, model, Backend::Gl);
  const PreparedScene& prepared = gl.prepared();
  const int band = prepared.scene.continuity.attribute;
  const int w = 320, h = 240;
  const Picture p = render(gl, w, h);
  const glm::ivec3 expected = rampColor8(prepared, band, 1.0 / 3.0);
  int onFace[2] = {0, 0}, worst = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      if (p.slot(x, y) != band || p.slot(x - 1, y) != band || p.slot(x + 1, y) != band) continue;
      const glm::vec4 d = p.data(x, y);
      const int face = shared::pixelFace(d);
      const double u = shared::pixelUv(d).x;
      // The edge is u = 2 on patch 0 and u = 0 on patch 1 (the knot line u = 1 shows c1jump 0: guaranteed).
      if (face == 0 && std::abs(u - 1.0) < 0.1) {
        worst = std::max(worst, maxChannelDifference(p.color(x, y), rampColor8(prepared, band, 0.0)));
        continue;
      }
      ASSERT_TRUE(face == 1 || std::abs(u - 2.0) < 0.1) << "face " << face << " u " << u;
      ++onFace[face];
      worst = std::max(worst, maxChannelDifference(p.color(x, y), expected));
    }
  EXPECT_GT(onFace[0], 200);
  EXPECT_GT(onFace[1], 200);
  EXPECT_LE(worst, 3);
}

// Distance in pixels from the pixel at (u,v) to a (u,v) polyline, through the (u,v) Jacobian j (columns: the
// change of (u,v) per pixel along x and y, from the neighbouring pixels' data).
double polylinePixels(const std::vector<glm::dvec2>& line, const glm::dvec2& p, const glm::dmat2& j) {
  const glm::dmat2 inv = glm::inverse(j);
  double best = 1e300;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const glm::dvec2 a = inv * (line[k] - p), e = inv * (line[k + 1] - p) - a;
    const double l2 = glm::dot(e, e), h = l2 > 0.0 ? std::clamp(-glm::dot(a, e) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::length(a + h * e));
  }
  return best;
}

// The B-rep edges of a STEP part drawn along their pcurves (curved in (u,v): the circles where the torus
// meets the planes, the seams, the box edges): each band pixel shows the ramp colour of the g1angle that
// analyzeContinuity maximises along the edge nearest to the pixel's (u,v) on its face: 90 degrees on the box
// edges and the torus circles (the G1 defects), 0 on the seams; GL and CPU agree.
TEST(ContinuityBands, CadEdgesShowTheirG1AngleAlongTheirPcurvesInGlAndCpu) {
  const SurfaceModel model = loadModel(std::string(AB_TEST_DATA_DIR) + "/cad_sample.step");
  const std::vector<ContinuityRecord> records = analyzeContinuity(model);
  std::vector<const ContinuityRecord*> byEdge(model.edges.size(), nullptr);
  int sharp = 0, smooth = 0;
  for (const ContinuityRecord& r : records) {
    if (r.brepEdge < 0) continue;
    byEdge[static_cast<std::size_t>(r.brepEdge)] = &r;
    const double a = r.measures[kG1Angle].value;
    ASSERT_TRUE(std::abs(a - 90.0) < 1e-6 || a < 1e-6) << "edge " << r.brepEdge << ": " << a;
    (a > 45.0 ? sharp : smooth) += 1;
  }
  EXPECT_GE(sharp, 14);
  EXPECT_GE(smooth, 3);
  const Scene scene =
      bandScene("g1angle", "[0, 120]", 9.0, R"({"auto": true, "azimuth": 35, "elevation": 30})", "edges");
  SceneRenderer gl(scene, model, Backend::Gl);
  const PreparedScene& prepared = gl.prepared();
  const int band = prepared.scene.continuity.attribute;
  EXPECT_GT(prepared.bandPolylines, 2 * (sharp + smooth) - 1);
  const int w = 480, h = 320;
  const Picture p = render(gl, w, h);
  int checked = 0, onSharp = 0, onSmooth = 0, worst = 0;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      if (p.slot(x, y) != band || p.slot(x - 1, y) != band || p.slot(x + 1, y) != band || p.slot(x, y - 1) != band ||
          p.slot(x, y + 1) != band)
        continue;
      const glm::vec4 d = p.data(x, y);
      const int face = shared::pixelFace(d);
      const glm::dvec2 uv(shared::pixelUv(d));
      bool sameFace = true;
      for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        sameFace = sameFace && shared::pixelFace(p.data(x + dx, y + dy)) == face;
      if (!sameFace) continue;
      const glm::dmat2 j(
          0.5 * (glm::dvec2(shared::pixelUv(p.data(x + 1, y))) - glm::dvec2(shared::pixelUv(p.data(x - 1, y)))),
          0.5 * (glm::dvec2(shared::pixelUv(p.data(x, y + 1))) - glm::dvec2(shared::pixelUv(p.data(x, y - 1)))));
      if (!(std::abs(glm::determinant(j)) > 0.0)) continue;
      // The edge of the face nearest in pixels; pixels about as near to a second one (at vertices) are left out.
      double nearest = 1e300, second = 1e300;
      const ContinuityRecord* edge = nullptr;
      for (std::size_t e = 0; e < model.edges.size(); ++e)
        for (const EdgeUse& u : model.edges[e].uses) {
          if (u.face != face || !byEdge[e]) continue;
          const double dist = polylinePixels(u.uv, uv, j);
          if (dist < nearest)
            second = nearest, nearest = dist, edge = byEdge[e];
          else
            second = std::min(second, dist);
        }
      // Fully covered (2 px inside the band's anti-aliased border) and clearly nearer one edge: the metric
      // from the neighbours' data differs from the rasterizer's quad derivatives where the surface turns
      // away from the view.
      if (!edge || !(nearest < 0.3 * second) || nearest > 0.5 * 9.0 - 2.0) continue;
      const double expected = edge->measures[kG1Angle].value;
      const int diff = maxChannelDifference(p.color(x, y), rampColor8(prepared, band, expected));
      worst = std::max(worst, diff);
      ++checked;
      (expected > 45.0 ? onSharp : onSmooth) += 1;
    }
  EXPECT_GT(onSharp, 250);
  EXPECT_GT(onSmooth, 100);
  // 90 and 0 degrees are some 200/255 apart in viridis; within 6/255 (the picture's mesh snaps CAD faces'
  // boundary vertices to their trim polylines, so near a boundary the interpolated (u,v) strays a little
  // from the pcurves the band follows).
  EXPECT_LE(worst, 6) << "band colour against the ramp colour of the edge's g1angle (of " << checked << " px)";

  expectCpuDrawsTheSameBands(scene, model, p, band, 1500);
}

TEST(ContinuityBands, SceneKeysAndRefusals) {
  const auto parse = [](const std::string& body) {
    return parseScene(R"({"surface": "x.obj", )" + body + "}", "bands.scene.json");
  };
  // The band attribute is added with its default ramp when "attributes" does not list it.
  const Scene s = parse(R"("attributes": ["K"], "continuity": {"attribute": "g1angle", "lines": "edges"})");
  ASSERT_EQ(s.attributes.size(), 2u);
  EXPECT_EQ(s.attributes[1].line, LineAttribute::G1Angle);
  EXPECT_EQ(s.continuity.attribute, 1);
  EXPECT_FALSE(s.continuity.knotLines);
  EXPECT_TRUE(s.continuity.sharedEdges);
  EXPECT_EQ(s.cells, (std::vector<std::vector<int>>{{0}}));
  // Listed continuity attributes stay out of the default layout.
  const Scene t = parse(R"("attributes": ["K", "c2jump", "H"], "continuity": {"attribute": "c2jump", "width": 4})");
  EXPECT_EQ(t.cells, (std::vector<std::vector<int>>{{0, 2}}));
  EXPECT_EQ(t.continuity.width, 4.0);
  EXPECT_EQ(parse(R"("attributes": ["K"])").continuity.attribute, -1);
  const auto fails = [&parse](const std::string& body, const std::string& message) {
    try {
      parse(body);
      ADD_FAILURE() << "accepted: " << body;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  fails(R"("attributes": ["K", "c2jump"], "layout": {"cells": [["K", "c2jump"]]})", "knot lines and shared edges only");
  fails(R"("attributes": ["K", "c2jump"], "background": "c2jump")", "knot lines and shared edges only");
  fails(R"("attributes": ["K"], "continuity": {"attribute": "K"})", "not a continuity attribute");
  fails(R"("attributes": ["K"], "continuity": {"attribute": "c1jump", "width": 0})", "'width' must lie in");
  fails(R"("attributes": ["K"], "continuity": {"attribute": "c1jump", "lines": "some"})", "bad lines");
  fails(R"("attributes": ["K"], "continuity": {"width": 3})", "needs an 'attribute'");
}

}  // namespace
}  // namespace ab
