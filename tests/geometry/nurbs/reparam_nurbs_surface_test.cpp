// ReparamNurbsSurface: a cylinder built by hand as rational quadratic arcs (one span, and a full circle of
// three spans) must, through the half-angle map, give the closed-form cylinder in its angle: point, every
// derivative and the curvatures. The map's own derivatives are checked against finite differences.
#include "geometry/nurbs/reparam_nurbs_surface.h"
#include "geometry/model/attributes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace ab {
namespace {

constexpr double kRadius = 1.7;

// Cylinder of radius kRadius about z, v = z in [0, 2], u over the arcs between consecutive `breaks`,
// each a standard rational quadratic arc (weights 1, cos(d/2), 1) with knots at the break angles.
std::shared_ptr<const NurbsSurface> arcCylinder(const std::vector<double>& breaks) {
  std::vector<double> ku = {breaks.front()}, kv = {0, 0, 2, 2};
  std::vector<glm::dvec3> ring;
  std::vector<double> w;
  for (size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double a = breaks[k], b = breaks[k + 1], m = 0.5 * (a + b), c = std::cos(0.5 * (b - a));
    ring.push_back(kRadius * glm::dvec3(std::cos(a), std::sin(a), 0));
    ring.push_back(kRadius / c * glm::dvec3(std::cos(m), std::sin(m), 0));
    w.insert(w.end(), {1.0, c});
    ku.insert(ku.end(), {a, a});
  }
  ring.push_back(kRadius * glm::dvec3(std::cos(breaks.back()), std::sin(breaks.back()), 0));
  w.push_back(1.0);
  ku.insert(ku.end(), {breaks.back(), breaks.back(), breaks.back()});
  std::vector<glm::dvec3> points;
  std::vector<double> weights;
  for (double z : {0.0, 2.0})
    for (size_t i = 0; i < ring.size(); ++i) {
      points.push_back(ring[i] + glm::dvec3(0, 0, z));
      weights.push_back(w[i]);
    }
  const int nu = static_cast<int>(ring.size());
  return std::make_shared<NurbsSurface>(2, 1, ku, kv, nu, 2, points, weights);
}

void expectClosedFormCylinder(const std::vector<double>& breaks) {
  const auto nurbs = arcCylinder(breaks);
  const ReparamNurbsSurface s(nurbs, ParamMap::halfAngle(breaks), ParamMap::identity());
  ASSERT_TRUE(s.nurbsData());
  EXPECT_EQ(s.nurbsData()->surface, nurbs.get());
  EXPECT_EQ(s.nurbsData()->mapBreaksU, breaks);
  EXPECT_EQ(s.kind(), "rational nurbs (angular u)");
  const ParamDomain d = s.domain();
  EXPECT_DOUBLE_EQ(d.u0, breaks.front());
  EXPECT_DOUBLE_EQ(d.u1, breaks.back());
  for (int i = 0; i <= 40; ++i) {
    const double u = d.u0 + (d.u1 - d.u0) * i / 40.0, v = 0.3 + 0.03 * i;
    const SurfaceSample p = s.evaluate(u, v);
    const glm::dvec3 q = s.position(u, v);  // the position-only path: the same bits
    EXPECT_TRUE(q.x == p.p.x && q.y == p.p.y && q.z == p.p.z) << "position() at u = " << u;
    const glm::dvec3 radial(std::cos(u), std::sin(u), 0), tangent(-std::sin(u), std::cos(u), 0);
    const auto near = [&](const glm::dvec3& a, const glm::dvec3& b, const char* what) {
      EXPECT_LT(glm::length(a - b), 1e-13) << what << " at u = " << u;
    };
    near(p.p, kRadius * radial + glm::dvec3(0, 0, v), "P");
    near(p.su, kRadius * tangent, "Su");
    near(p.suu, -kRadius * radial, "Suu");
    near(p.sv, {0, 0, 1}, "Sv");
    near(p.suv, {0, 0, 0}, "Suv");
    near(p.svv, {0, 0, 0}, "Svv");
    const GeometricAttributes a = computeAttributes(p);
    EXPECT_NEAR(a.K, 0.0, 1e-13);
    EXPECT_NEAR(a.H, -0.5 / kRadius, 1e-13);  // Su x Sv points outwards, Suu inwards: H = -1/(2R)
  }
  // The grid path (the tessellation's planner) gives evaluate()'s bits.
  const std::vector<double> us = {d.u0, 0.5 * (d.u0 + d.u1), breaks.size() > 2 ? breaks[1] : d.u0 + 0.1, d.u1},
                            vs = {0.0, 0.7, 2.0};
  std::vector<SurfaceSample> grid(us.size() * vs.size());
  s.evaluateGrid(us, vs, grid);
  for (size_t b = 0; b < vs.size(); ++b)
    for (size_t a = 0; a < us.size(); ++a) {
      const SurfaceSample e = s.evaluate(us[a], vs[b]), &g = grid[a + b * us.size()];
      for (auto m : {&SurfaceSample::p, &SurfaceSample::su, &SurfaceSample::sv, &SurfaceSample::suu,
                     &SurfaceSample::suv, &SurfaceSample::svv})
        EXPECT_TRUE((g.*m).x == (e.*m).x && (g.*m).y == (e.*m).y && (g.*m).z == (e.*m).z) << "grid at " << us[a];
    }
  // Without the map the same NURBS is off the angle between knots: the map is doing the work.
  const double mid = 0.25 * (3 * breaks[0] + breaks[1]);
  EXPECT_GT(glm::length(nurbs->evaluate(mid, 0).p - kRadius * glm::dvec3(std::cos(mid), std::sin(mid), 0)), 1e-3);
}

TEST(ReparamNurbsSurface, OneArcIsTheCylinderInItsAngle) { expectClosedFormCylinder({0.3, 2.0}); }

TEST(ReparamNurbsSurface, FullCircleOfThreeArcs) {
  expectClosedFormCylinder({0.0, 2 * std::numbers::pi / 3, 4 * std::numbers::pi / 3, 2 * std::numbers::pi});
}

TEST(ParamMap, DerivativesMatchFiniteDifferencesAndBreaksAreFixed) {
  const ParamMap m = ParamMap::halfAngle({-1.0, 0.5, 2.5, 3.0});
  for (double b : {-1.0, 0.5, 2.5, 3.0}) EXPECT_NEAR(m(b).s, b, 1e-15);
  const double h = 1e-5;
  for (double t = -0.95; t < 2.95; t += 0.173) {
    if (std::abs(t - 0.5) < 2 * h || std::abs(t - 2.5) < 2 * h) continue;
    const ParamMap::Value v = m(t), lo = m(t - h), hi = m(t + h);
    EXPECT_NEAR(v.ds, (hi.s - lo.s) / (2 * h), 1e-8) << t;
    EXPECT_NEAR(v.dds, (hi.ds - lo.ds) / (2 * h), 1e-7) << t;
    EXPECT_GT(v.ds, 0.0);
  }
  EXPECT_EQ(ParamMap::identity()(0.7).s, 0.7);
  EXPECT_THROW(ParamMap::halfAngle({0.0}), std::invalid_argument);
  EXPECT_THROW(ParamMap::halfAngle({0.0, 7.0}), std::invalid_argument);  // a span of 2 pi or more
}

}  // namespace
}  // namespace ab
