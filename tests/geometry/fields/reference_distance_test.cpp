// ReferenceDistance against closed forms: concentric spheres (r - R everywhere) and a plane against a
// tilted plane (the analytic signed distance to the plane through its normal).
#include "geometry/fields/reference_distance.h"

#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace ab {
namespace {

SurfaceModel modelOf(NurbsSurface s) {
  SurfaceModel m;
  m.addFace(std::make_shared<NurbsSurface>(std::move(s)));
  return m;
}

NurbsSurface scaled(const NurbsSurface& s, double k) {
  std::vector<glm::dvec3> pts;
  std::vector<double> w;
  for (const glm::dvec4& c : s.homogeneousControlPoints()) {
    pts.push_back(k * glm::dvec3(c) / c.w);
    w.push_back(c.w);
  }
  return NurbsSurface(s.degreeU(), s.degreeV(), s.knotsU(), s.knotsV(), s.countU(), s.countV(), pts, w);
}

// Bilinear patch spanning origin + a*[-h,h] + b*[-h,h].
NurbsSurface plane(glm::dvec3 origin, glm::dvec3 a, glm::dvec3 b, double h) {
  std::vector<glm::dvec3> pts = {origin - h * a - h * b, origin + h * a - h * b, origin - h * a + h * b,
                                 origin + h * a + h * b};
  return NurbsSurface(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2, pts);
}

TEST(ReferenceDistance, ConcentricSpheresGiveRadiusDifference) {
  const NurbsSurface unit = test::makeUnitSphere();
  for (auto [r, bigR] : {std::pair{1.3, 1.0}, std::pair{0.7, 1.0}, std::pair{2.0, 2.5}}) {
    const SurfaceModel ref = modelOf(scaled(unit, bigR));
    const NurbsSurface evaluated = scaled(unit, r);
    const ReferenceDistance dist(ref, 1.0);
    for (auto [u, v] : test::randomParameters(evaluated.domain(), 300, 5)) {
      if (v < 0.02 || v > 0.98) continue;  // keep clear of the poles, where the reference normal is undefined
      const glm::dvec3 p = evaluated.evaluate(u, v).p;
      EXPECT_NEAR(dist.evaluate(p), r - bigR, 1e-10) << "u=" << u << " v=" << v;
    }
  }
}

TEST(ReferenceDistance, PlaneAgainstTiltedPlane) {
  const double tilt = 0.3;
  const glm::dvec3 a(std::cos(tilt), 0, std::sin(tilt)), b(0, 1, 0), origin(0.2, -0.1, 0.5);
  const glm::dvec3 n = glm::normalize(glm::cross(a, b));  // Su x Sv direction of the reference
  const SurfaceModel ref = modelOf(plane(origin, a, b, 10.0));
  const NurbsSurface flat = plane({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1.0);
  for (double scale : {1.0, -2.5}) {
    const ReferenceDistance dist(ref, scale);
    for (auto [u, v] : test::randomParameters(flat.domain(), 200, 9)) {
      const glm::dvec3 p = flat.evaluate(u, v).p;
      EXPECT_NEAR(dist.evaluate(p), scale * glm::dot(p - origin, n), 1e-10);
    }
  }
}

TEST(ReferenceDistance, NonFiniteGivesNaN) {
  const SurfaceModel ref = modelOf(plane({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1.0));
  const ReferenceDistance dist(ref);
  EXPECT_TRUE(std::isnan(dist.evaluate({NAN, 0, 0})));
}

}  // namespace
}  // namespace ab
