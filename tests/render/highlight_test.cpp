// Zebra stripes and isophotes (kernels/attribute_blocks.h highlightValue), read back from the GL float
// target. Closed forms on a cylinder of radius r about y seen from far along +z (normal (sin a, 0, cos a)):
// the reflected view ray is (sin 2a, 0, cos 2a), so zebra strips along y give stripe boundaries at equal
// steps of a (pi / (2n)) that are straight image columns; isophotes for light along x have N.L = sin a,
// proportional to the image x, so their boundaries are equally spaced in the image. At a G1 joint of two
// cylinders of radii 1 and 3 the stripes of an oblique strip axis bend (their image direction jumps), while
// across the same place on one cylinder they do not.
#include "render_fixtures.h"

#include "render/scene_renderer.h"

#include "geometry/nurbs/nurbs_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>

namespace ab {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Points c + r (sin a, y, cos a) for a in [a0, a1] (at most 180 degrees, two rational quadratic arcs) and y in
// [-h, h]; u runs with a, so Su x Sv points away from the axis.
std::shared_ptr<NurbsSurface> cylinderPiece(double r, double cz, double a0, double a1, double h) {
  const double half = 0.5 * (a1 - a0), m = 0.5 * (a0 + a1);
  const auto at = [&](double a, double scale) {
    return glm::dvec3(scale * std::sin(a), 0.0, cz + scale * std::cos(a));
  };
  const double w = std::cos(0.5 * half);
  const std::vector<glm::dvec3> arc{at(a0, r), at(a0 + 0.5 * half, r / w), at(m, r), at(m + 0.5 * half, r / w),
                                    at(a1, r)};
  std::vector<glm::dvec3> pts;
  std::vector<double> weights;
  for (double y : {-h, h})
    for (std::size_t i = 0; i < arc.size(); ++i) {
      pts.push_back(arc[i] + glm::dvec3(0.0, y, 0.0));
      weights.push_back(i % 2 ? w : 1.0);
    }
  return std::make_shared<NurbsSurface>(2, 1, std::vector<double>{0, 0, 0, 1, 1, 2, 2, 2},
                                        std::vector<double>{0, 0, 1, 1}, 5, 2, pts, weights);
}

// A scene that shows `attribute` everywhere, unlit, from far along +z (nearly orthographic).
Scene highlightScene(const std::string& attribute, const std::string& highlights, const std::string& evaluation) {
  return parseScene(R"({"surface": "none.obj", "attributes": [")" + attribute + R"("],
    "lens": {"size": 1.0}, "lighting": false, "evaluation": ")" +
                        evaluation + R"(",
    "camera": {"auto": false, "eye": [0.25, 0, 200], "target": [0.25, 0, 0], "up": [0, 1, 0], "fov": 1.2},
    "highlights": )" + highlights +
                        R"(, "image": {"legend": false}})",
                    test::examplePath("highlight.scene.json"));
}

struct Readback {
  RenderResult r;
  int width, height;
  bool covered(int x, int y) const { return r.covered[static_cast<std::size_t>(y) * width + x] != 0; }
  const glm::vec4& data(int x, int y) const { return r.data[static_cast<std::size_t>(y) * width + x]; }
};

Readback render(const Scene& scene, const SurfaceModel& model, int w, int h) {
  SceneRenderer renderer(scene, model, Backend::Gl);
  Readback out{renderer.renderViewport(w, h, 0.0, true), w, h};
  return out;
}

// Sub-pixel columns in row y where the stripe coordinate fract(c) wraps (c passes an integer), from the
// unwrapped difference of neighbouring pixels.
std::vector<double> wrapColumns(const Readback& b, int y) {
  std::vector<double> out;
  for (int x = 0; x + 1 < b.width; ++x) {
    if (!b.covered(x, y) || !b.covered(x + 1, y)) continue;
    const double c0 = b.data(x, y).x, c1 = b.data(x + 1, y).x;
    if (std::abs(c1 - c0) < 0.5) continue;
    const double up = c1 < c0 ? c1 + 1.0 : c1 - 1.0;  // c1 on c0's side of the wrap
    const double target = c1 < c0 ? 1.0 : 0.0;
    out.push_back(x + 0.5 + (target - c0) / (up - c0));
  }
  return out;
}

TEST(Highlights, ZebraOnACylinderIsStraightAndEquallySpacedInAngle) {
  SurfaceModel model;
  model.addFace(cylinderPiece(1.0, 0.0, -89.0 * kDeg, 89.0 * kDeg, 1.5));
  for (const char* evaluation : {"exact", "interpolated"}) {
    SCOPED_TRACE(evaluation);
    const Scene scene = highlightScene("zebra", R"({"zebra": {"axis": [0, 1, 0], "stripes": 6}})", evaluation);
    const Readback b = render(scene, model, 240, 240);
    // Rows across the middle two thirds of the cylinder's height.
    std::vector<std::vector<double>> rows;
    for (int y = 60; y <= 180; y += 10) rows.push_back(wrapColumns(b, y));
    ASSERT_GE(rows[0].size(), 8u);
    double worst = 0.0;
    for (const auto& row : rows) {
      ASSERT_EQ(row.size(), rows[0].size());
      for (std::size_t k = 0; k < row.size(); ++k) worst = std::max(worst, std::abs(row[k] - rows[0][k]));
    }
    EXPECT_LT(worst, 0.25) << "stripe boundaries are image columns (straight, along the axis), px";
    // Boundaries lie at a = k pi / 12 (c = 6 (2a - pi) / pi integer), x = r sin a in image units; the scale
    // follows from the silhouette (a = +-89 degrees) of the middle row. Within |a| < 70 degrees (closer to
    // the silhouette stripes get thinner than pixels):
    int left = 0, right = b.width - 1;
    while (!b.covered(left, 120)) ++left;
    while (!b.covered(right, 120)) --right;
    const double centre = 0.5 * (left + right + 1), scale = 0.5 * (right + 1 - left) / std::sin(89.0 * kDeg);
    std::vector<double> expected;
    for (int k = -4; k <= 4; ++k) expected.push_back(centre + scale * std::sin(k * M_PI / 12.0));
    std::vector<double> seen;
    for (double x : rows[6])
      if (std::abs(x - centre) < scale * std::sin(70.0 * kDeg)) seen.push_back(x);
    ASSERT_EQ(seen.size(), expected.size());
    for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_NEAR(seen[k], expected[k], 0.6) << "boundary " << k << ", px";
  }
}

TEST(Highlights, IsophotesOnACylinderAreEquallySpacedInTheImage) {
  SurfaceModel model;
  model.addFace(cylinderPiece(1.0, 0.0, -89.0 * kDeg, 89.0 * kDeg, 1.5));
  const Scene scene = highlightScene("isophotes", R"({"isophotes": {"light": [2, 0, 0], "bands": 8}})", "exact");
  const Readback b = render(scene, model, 240, 240);
  const std::vector<double> cols = wrapColumns(b, 120);
  // fract(8 (1 + sin a) / 2) wraps at sin a = k / 4: three interior boundaries (sin a = -1/4 .. 1/4 ...).
  ASSERT_GE(cols.size(), 7u);
  for (std::size_t k = 2; k < cols.size(); ++k)
    EXPECT_NEAR(cols[k] - cols[k - 1], cols[1] - cols[0], 0.35) << "isophote spacing in px";
  EXPECT_EQ(wrapColumns(b, 60), wrapColumns(b, 60));
}

// The image gradient of the unwrapped stripe coordinate from one-sided differences over 4 px, on the side
// `side` (-1 left, +1 right) of column x: the stripes' spacing and direction there.
glm::dvec2 stripeGradient(const Readback& b, int x, int y, int side) {
  // Pixel-to-pixel differences, each unwrapped (stripes are several pixels wide), then averaged.
  const auto diff = [&b](int xa, int ya, int xb, int yb) {
    const double d = b.data(xb, yb).x - b.data(xa, ya).x;
    return d - std::round(d);
  };
  double gx = 0.0, gy = 0.0;
  for (int i = 0; i < 4; ++i) {
    const int xa = x + side * (1 + i), xb = xa + side;
    gx += diff(xa, y, xb, y) * side / 4.0;
    gy += diff(x + 3 * side, y - 2 + i, x + 3 * side, y - 1 + i) / 4.0;
  }
  return {gx, gy};
}

// Mean relative jump |g_R - g_L| / max(|g_L|, |g_R|) of the stripe gradient across the G1 model's joint
// (where its face changes along a row; the same image place in both models), seen obliquely from below the
// x axis with strips along x, so stripes cross the joint at an angle.
double bendAcross(const SurfaceModel& model, const SurfaceModel& g1) {
  Scene scene = highlightScene("zebra", R"({"zebra": {"axis": [0.3, 1, 0], "stripes": 16}})", "exact");
  scene.camera.eye = {-2.0, -4.0, 6.0};
  scene.camera.target = {0.0, 0.0, 0.5};
  scene.camera.up = {0.0, 1.0, 0.0};
  scene.camera.fov = 35.0;
  const Readback b = render(scene, model, 240, 240), faces = render(scene, g1, 240, 240);
  double sum = 0.0;
  int n = 0;
  for (int y = 20; y < 220; y += 3) {
    int joint = -1;
    for (int x = 6; x + 7 < faces.width && joint < 0; ++x)
      if (faces.covered(x, y) && faces.covered(x + 1, y) && shared::pixelFace(faces.data(x, y)) == 0 &&
          shared::pixelFace(faces.data(x + 1, y)) == 1)
        joint = x;
    bool inside = joint >= 0;
    for (int dx = -6; dx <= 7 && inside; ++dx)
      for (int dy = -2; dy <= 2 && inside; ++dy) inside = b.covered(joint + dx, y + dy);
    if (!inside) continue;
    const glm::dvec2 gl = stripeGradient(b, joint, y, -1), gr = stripeGradient(b, joint + 1, y, 1);
    sum += glm::length(gr - gl) / std::max(glm::length(gl), glm::length(gr));
    ++n;
  }
  EXPECT_GT(n, 20);
  return n ? sum / n : 0.0;
}

TEST(Highlights, ZebraBendsAtAG1Joint) {
  // Radius 1 up to the top line a = 0, then radius 3 (centre 2 lower): same tangent plane, curvature 1 -> 1/3.
  SurfaceModel g1;
  g1.addFace(cylinderPiece(1.0, 0.0, -89.0 * kDeg, 0.0, 1.5));
  g1.addFace(cylinderPiece(3.0, -2.0, 0.0, 30.0 * kDeg, 1.5));
  SurfaceModel smooth;
  smooth.addFace(cylinderPiece(1.0, 0.0, -89.0 * kDeg, 60.0 * kDeg, 1.5));
  const double bend = bendAcross(g1, g1), none = bendAcross(smooth, g1);
  std::cout << "relative jump of the stripe gradient across the joint: G1 " << bend << ", smooth " << none << "\n";
  // Curvature 1 -> 1/3 makes the stripe density drop by about 2/3 at the joint; the smooth control only
  // shows the change of the gradient over the 10 px between the two measurements.
  EXPECT_GT(bend, 0.4);
  EXPECT_LT(none, 0.25);
}

TEST(Highlights, SceneKeysAndMistakes) {
  const std::string file = test::examplePath("highlight.scene.json");
  const Scene s = parseScene(R"({"surface": "a.obj", "attributes": ["zebra", {"name": "isophotes", "steps": 3}],
    "highlights": {"zebra": {"axis": [0, 2, 0], "stripes": 5}, "isophotes": {"light": [0, 0, -1], "bands": 4}}})",
                             file);
  EXPECT_EQ(s.attributes[0].highlight, Highlight::Zebra);
  EXPECT_EQ(s.attributes[1].highlight, Highlight::Isophotes);
  EXPECT_EQ(s.attributes[1].steps, 3);
  EXPECT_EQ(s.attributes[0].range.kind, RangeKind::Explicit);
  EXPECT_EQ(s.highlights.zebraAxis, glm::dvec3(0, 2, 0));
  EXPECT_EQ(s.highlights.zebraStripes, 5);
  EXPECT_EQ(s.highlights.light, glm::dvec3(0, 0, -1));
  EXPECT_EQ(s.highlights.isophoteBands, 4);
  const auto fails = [&file](const std::string& text, const std::string& part) {
    try {
      parseScene(text, file);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(e.message().find(part), std::string::npos) << e.message();
    }
  };
  fails(R"({"surface": "a.obj", "attributes": [{"name": "zebra", "range": "auto"}]})", "fixed range");
  fails(R"({"surface": "a.obj", "attributes": ["zebra"], "highlights": {"zebra": {"axis": [0, 0, 0]}}})",
        "non-zero direction");
  fails(R"({"surface": "a.obj", "attributes": ["zebra"], "highlights": {"zebra": {"stripes": 0}}})", "stripes");
  fails(R"({"surface": "a.obj", "attributes": ["zebra"], "highlights": {"sun": {}}})", "sun");
}

}  // namespace
}  // namespace ab
