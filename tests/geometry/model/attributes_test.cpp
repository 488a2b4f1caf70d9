// Geometric attributes: curvatures of the exact torus and sphere against their closed forms, of
// hand-made samples of quadratic graphs, and of random NURBS against OpenCASCADE's GeomLProp_SLProps.
#include "geometry/model/attributes.h"
#include "tests/geometry/occt_peer.h"
#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>
#include <GeomLProp_SLProps.hxx>

#include <cmath>
#include <iostream>
#include <limits>

namespace ab {
namespace {

using test::relativeError;

void report(const char* key, double value) {
  ::testing::Test::RecordProperty(key, std::to_string(value));
  std::cout << "[ worst    ] " << key << " = " << value << "\n";
}

bool allNaN(const GeometricAttributes& a) {
  return std::isnan(a.K) && std::isnan(a.H) && std::isnan(a.k1) && std::isnan(a.k2) && std::isnan(a.normal.x);
}

TEST(AttributeNames, RoundTripAndValues) {
  GeometricAttributes a;
  a.su = 1, a.sv = 2, a.suv = 3, a.suu = 4, a.svv = 5, a.n = 6, a.K = 7, a.H = 8, a.k1 = 9, a.k2 = 10;
  const char* names[] = {"su", "sv", "suv", "suu", "svv", "n", "K", "H", "k1", "k2"};
  for (int i = 0; i < kAttributeCount; ++i) {
    const Attribute at = kAllAttributes[i];
    EXPECT_EQ(attributeName(at), names[i]);
    EXPECT_EQ(attributeFromName(names[i]), at);
    EXPECT_FALSE(attributeDescription(at).empty());
    EXPECT_EQ(a.value(at), i + 1.0);
  }
  EXPECT_FALSE(attributeFromName("k3").has_value());
  EXPECT_FALSE(attributeFromName("h").has_value());
}

// The graph z = (a x^2 + 2 b x y + c y^2) / 2 at the origin, reparameterized linearly by
// (x, y) = (u * s0 + v * s1, v * s2) so that E, F, G are not the identity: the shape operator is
// [[a, b], [b, c]] in the x,y frame whatever the parameterization.
SurfaceSample quadraticGraph(double a, double b, double c, double s0, double s1, double s2) {
  // x_u = s0, x_v = s1, y_u = 0, y_v = s2.
  SurfaceSample s;
  s.su = {s0, 0, 0};
  s.sv = {s1, s2, 0};
  s.suu = {0, 0, a * s0 * s0};
  s.suv = {0, 0, a * s0 * s1 + b * s0 * s2};
  s.svv = {0, 0, a * s1 * s1 + 2 * b * s1 * s2 + c * s2 * s2};
  return s;
}

TEST(Curvatures, QuadraticGraphsInSkewParameterizations) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coef(-3, 3), scale(0.2, 3);
  for (int trial = 0; trial < 500; ++trial) {
    const double a = coef(rng), b = trial % 5 == 0 ? 0.0 : coef(rng), c = trial % 5 == 0 ? a : coef(rng);
    const double s0 = scale(rng), s1 = coef(rng), s2 = scale(rng);
    const GeometricAttributes g = computeAttributes(quadraticGraph(a, b, c, s0, s1, s2));
    const double disc = std::hypot((a - c) / 2, b);
    const double tol = 1e-13 * (1 + std::abs(a) + std::abs(b) + std::abs(c)) / std::pow(std::min(s0, s2), 2);
    EXPECT_NEAR(g.normal.z, 1.0, 1e-15);
    EXPECT_NEAR(g.n, s0 * s2, 1e-14 * (1 + std::abs(s0 * s1)));
    EXPECT_NEAR(g.K, a * c - b * b, 10 * tol);
    EXPECT_NEAR(g.H, (a + c) / 2, tol);
    // Umbilics (every fifth trial) are the hard case for H +- sqrt(H^2 - K): k1 == k2 must hold tightly.
    EXPECT_NEAR(g.k1, (a + c) / 2 + disc, 10 * tol) << a << " " << b << " " << c;
    EXPECT_NEAR(g.k2, (a + c) / 2 - disc, 10 * tol) << a << " " << b << " " << c;
    EXPECT_GE(g.k1, g.k2);
  }
  // Flipping v flips the normal and with it the signs of H, k1, k2 (K stays).
  SurfaceSample s = quadraticGraph(1, 0.5, 2, 1, 0, 1);
  const GeometricAttributes up = computeAttributes(s);
  s.sv = -s.sv;
  s.suv = -s.suv;
  const GeometricAttributes down = computeAttributes(s);
  EXPECT_NEAR(down.H, -up.H, 1e-15);
  EXPECT_NEAR(down.K, up.K, 1e-15);
  EXPECT_NEAR(down.k1, -up.k2, 1e-15);
}

TEST(Curvatures, DegenerateSamplesGiveNaN) {
  SurfaceSample zero;
  EXPECT_TRUE(allNaN(computeAttributes(zero)));
  SurfaceSample parallel = quadraticGraph(1, 0, 1, 1, 2, 1);
  parallel.sv = 2.0 * parallel.su;
  const GeometricAttributes p = computeAttributes(parallel);
  EXPECT_TRUE(allNaN(p));
  EXPECT_EQ(p.n, 0.0);
  EXPECT_EQ(p.su, 1.0);
  SurfaceSample inf = quadraticGraph(1, 0, 1, 1, 0, 1);
  inf.su.x = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(allNaN(computeAttributes(inf)));
}

TEST(CurvaturesClosedForm, TorusMatchesAnalyticValues) {
  const NurbsSurface torus = test::makeTorus(3.0, 1.0);
  double worstCurv = 0, worstNormal = 0;
  for (auto [u, v] : test::randomParameters(torus.domain(), 1000, 31)) {
    const GeometricAttributes g = computeAttributes(torus.evaluate(u, v));
    const test::TorusClosedForm t = test::torusClosedForm(g.point);
    worstNormal = std::max(worstNormal, glm::length(g.normal - t.normal));
    const double e = std::max({std::abs(g.K - t.K), std::abs(g.H - t.H), std::abs(g.k1 - t.k1), std::abs(g.k2 - t.k2)});
    EXPECT_LT(e, 1e-10) << "at " << u << "," << v << " phi " << t.phi;
    worstCurv = std::max(worstCurv, e);
  }
  report("torus_curvatures_abs", worstCurv);
  report("torus_normal", worstNormal);
  EXPECT_LT(worstNormal, 1e-12);
  // The bundled example's documented value: inner equator.
  const GeometricAttributes inner = computeAttributes(torus.evaluate(0.5, 0.5));
  EXPECT_NEAR(inner.K, -0.5, 1e-12);
  EXPECT_NEAR(inner.H, -0.25, 1e-12);
  EXPECT_NEAR(inner.k1, 0.5, 1e-12);
  EXPECT_NEAR(inner.k2, -1.0, 1e-12);
  EXPECT_LT(glm::length(inner.normal - glm::dvec3(1, 0, 0)), 1e-15) << "Su x Sv must point outward";
}

TEST(CurvaturesClosedForm, SphereMatchesAnalyticValuesAndPolesAreNaN) {
  const NurbsSurface sphere = test::makeUnitSphere();
  double worstCurv = 0, worstNormal = 0;
  // Away from the poles: within dv of a pole E ~ dv^2 while Su, Suu carry absolute rounding errors of
  // ~1e-16 (P is O(1) there), so the curvatures are only good to ~1e-17 / dv^2 -- checked separately.
  ParamDomain inner = sphere.domain();
  inner.v0 = 1e-3;
  inner.v1 = 1 - 1e-3;
  for (auto [u, v] : test::randomParameters(inner, 1000, 32)) {
    const GeometricAttributes g = computeAttributes(sphere.evaluate(u, v));
    worstNormal = std::max(worstNormal, glm::length(g.normal - g.point));
    const double e = std::max({std::abs(g.K - 1), std::abs(g.H + 1), std::abs(g.k1 + 1), std::abs(g.k2 + 1)});
    EXPECT_LT(e, 1e-10) << "at " << u << "," << v;
    worstCurv = std::max(worstCurv, e);
  }
  double worstNearPole = 0;
  for (double dv = 1e-2; dv > 1e-7; dv *= 0.3)
    for (double v : {dv, 1 - dv}) {
      const GeometricAttributes g = computeAttributes(sphere.evaluate(0.37, v));
      const double e = std::max({std::abs(g.K - 1), std::abs(g.H + 1), std::abs(g.k1 + 1), std::abs(g.k2 + 1)});
      EXPECT_LT(e, std::max(1e-10, 1e-15 / (dv * dv))) << "at v = " << v;
      worstNearPole = std::max(worstNearPole, e * dv * dv);
    }
  report("sphere_near_pole_error_times_dv2", worstNearPole);
  report("sphere_curvatures_abs", worstCurv);
  report("sphere_normal", worstNormal);
  EXPECT_LT(worstNormal, 1e-12);
  for (double u : {0.0, 0.1, 0.25, 0.6, 1.0})
    for (double v : {0.0, 1.0}) {
      const GeometricAttributes g = computeAttributes(sphere.evaluate(u, v));
      EXPECT_TRUE(allNaN(g)) << "pole at " << u << "," << v;
      EXPECT_LT(g.n, 1e-15);
      EXPECT_LT(g.su, 1e-15);
      EXPECT_GT(g.sv, 1.0);
      EXPECT_TRUE(std::isfinite(g.suu) && std::isfinite(g.svv) && std::isfinite(g.suv));
    }
}

// OCCT's sign convention, pinned on surfaces whose answer is known: GeomLProp_SLProps's normal is
// D1U ^ D1V normalized and its MeanCurvature is (EN - 2FM + GL) / (2(EG - F^2)) for that normal, so a
// sphere with outward Su x Sv has H = -1 in OCCT and in ours.
TEST(CurvaturesOcct, SignConventionMatchesOnTorusAndSphere) {
  const NurbsSurface torus = test::makeTorus(), sphere = test::makeUnitSphere();
  GeomLProp_SLProps inner(test::toOcctSurface(torus), 0.5, 0.5, 2, 1e-12);
  ASSERT_TRUE(inner.IsCurvatureDefined());
  EXPECT_NEAR(inner.Normal().X(), 1.0, 1e-14);  // outward at the inner equator (-2, 0, 0)
  EXPECT_NEAR(inner.MeanCurvature(), -0.25, 1e-12);
  EXPECT_NEAR(inner.GaussianCurvature(), -0.5, 1e-12);
  EXPECT_NEAR(inner.MaxCurvature(), 0.5, 1e-12);
  EXPECT_NEAR(inner.MinCurvature(), -1.0, 1e-12);
  const GeometricAttributes ours = computeAttributes(torus.evaluate(0.5, 0.5));
  EXPECT_NEAR(ours.H, inner.MeanCurvature(), 1e-12);
  // The sphere is umbilic everywhere, where H +- sqrt(H^2 - K) would lose half the digits; OCCT detects
  // umbilics, and ours must be as good. Both agree on H and on its sign.
  const Handle(Geom_BSplineSurface) occtSphere = test::toOcctSurface(sphere);
  double occtWorst = 0, oursWorst = 0;
  for (auto [u, v] : test::randomParameters({0, 1, 0.1, 0.9}, 200, 33)) {
    GeomLProp_SLProps props(occtSphere, u, v, 2, 1e-12);
    const GeometricAttributes g = computeAttributes(sphere.evaluate(u, v));
    EXPECT_NEAR(props.MeanCurvature(), -1.0, 1e-12);
    EXPECT_NEAR(g.H, props.MeanCurvature(), 1e-12);
    occtWorst = std::max({occtWorst, std::abs(props.MaxCurvature() + 1), std::abs(props.MinCurvature() + 1)});
    oursWorst = std::max({oursWorst, std::abs(g.k1 + 1), std::abs(g.k2 + 1)});
  }
  report("sphere_k1_k2_occt_abs", occtWorst);
  report("sphere_k1_k2_ours_abs", oursWorst);
  EXPECT_LT(oursWorst, 1e-12);
}

TEST(CurvaturesOcct, RandomSurfacesMatchGeomLPropSLProps) {
  double worstNormal = 0, worstCurv = 0, worstK = 0;
  int compared = 0;
  for (int k = 0; k < 60; ++k) {
    test::RandomSurfaceSpec spec;
    spec.degreeU = 1 + k % 5;
    spec.degreeV = 1 + (k / 5) % 5;
    spec.clamped = k % 3 != 1;
    spec.domainStart = k % 3 == 2 ? 2.5 : 0.0;
    spec.domainLength = k % 3 == 2 ? 4.5 : 1.0;
    if (k >= 50) spec.degreeU = 10;
    const NurbsSurface s = test::makeRandomSurface(500 + k, spec);
    const Handle(Geom_BSplineSurface) occt = test::toOcctSurface(s);
    for (auto [u, v] : test::randomParameters(s.domain(), 25, 600 + k)) {
      const GeometricAttributes g = computeAttributes(s.evaluate(u, v));
      GeomLProp_SLProps props(occt, u, v, 2, 1e-12);
      ASSERT_TRUE(props.IsNormalDefined());
      ASSERT_TRUE(props.IsCurvatureDefined());
      const gp_Dir nd = props.Normal();
      const glm::dvec3 normal(nd.X(), nd.Y(), nd.Z());
      const gp_Pnt p = props.Value();
      EXPECT_LT(relativeError(g.point, glm::dvec3(p.X(), p.Y(), p.Z())), 1e-12);
      // Curvatures relative to the larger principal curvature (floor 1), K relative to its square.
      const double scale = std::max({std::abs(props.MaxCurvature()), std::abs(props.MinCurvature()), 1.0});
      const double eN = glm::length(g.normal - normal);
      const double eC = std::max({std::abs(g.H - props.MeanCurvature()), std::abs(g.k1 - props.MaxCurvature()),
                                  std::abs(g.k2 - props.MinCurvature())}) /
                        scale;
      const double eK = std::abs(g.K - props.GaussianCurvature()) / (scale * scale);
      EXPECT_LT(eN, 1e-9) << "spec " << k << " at " << u << "," << v;
      EXPECT_LT(eC, 1e-9) << "spec " << k << " at " << u << "," << v << " H " << g.H << " vs " << props.MeanCurvature();
      EXPECT_LT(eK, 1e-9) << "spec " << k << " at " << u << "," << v;
      worstNormal = std::max(worstNormal, eN);
      worstCurv = std::max(worstCurv, eC);
      worstK = std::max(worstK, eK);
      ++compared;
    }
  }
  std::cout << "[ info     ] compared " << compared << " points with GeomLProp_SLProps\n";
  report("occt_normal", worstNormal);
  report("occt_H_k1_k2_rel", worstCurv);
  report("occt_K_rel", worstK);
}

}  // namespace
}  // namespace ab
