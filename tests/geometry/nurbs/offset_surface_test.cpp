// OffsetSurface: S + d N of a NURBS, exactly. Closed forms (the offset of the unit sphere is a sphere of radius
// 1 + d with every derivative scaled by 1 + d; the offset of a torus is the torus of minor radius r + d), central
// differences of its own position and first derivatives on random rational NURBS of degrees 1..7, and
// OpenCASCADE's Geom_OffsetSurface of the same B-spline through GeomLProp_SLProps.
#include "geometry/nurbs/offset_surface.h"

#include "base/input_error.h"
#include "geometry/model/attributes.h"
#include "geometry/nurbs/reparam_nurbs_surface.h"
#include "tests/geometry/occt_peer.h"
#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>
#include <GeomLProp_SLProps.hxx>
#include <Geom_OffsetSurface.hxx>

#include <cmath>
#include <memory>

namespace ab {
namespace {

using test::relativeError;

std::shared_ptr<const NurbsSurface> shared(NurbsSurface s) { return std::make_shared<NurbsSurface>(std::move(s)); }

TEST(OffsetSurface, SphereOffsetIsTheSphereScaledInEveryDerivative) {
  const auto sphere = shared(test::makeUnitSphere());
  for (double d : {0.25, -0.4}) {
    const OffsetSurface o(sphere, d);  // Su x Sv points outward: the radius becomes 1 + d
    for (auto [u, v] : test::randomParameters({0, 1, 0.02, 0.98}, 100, 5)) {
      const SurfaceSample s = sphere->evaluate(u, v), t = o.evaluate(u, v);
      const double f = 1.0 + d;
      EXPECT_LT(relativeError(t.p, f * s.p), 1e-14);
      EXPECT_LT(relativeError(t.su, f * s.su, glm::length(s.su)), 1e-12);
      EXPECT_LT(relativeError(t.sv, f * s.sv, glm::length(s.sv)), 1e-12);
      const double scale = glm::length(s.suu) + glm::length(s.suv) + glm::length(s.svv) + glm::length(s.su);
      EXPECT_LT(relativeError(t.suu, f * s.suu, scale), 1e-11) << u << " " << v;
      EXPECT_LT(relativeError(t.suv, f * s.suv, scale), 1e-11) << u << " " << v;
      EXPECT_LT(relativeError(t.svv, f * s.svv, scale), 1e-11) << u << " " << v;
      const GeometricAttributes a = computeAttributes(t);
      EXPECT_NEAR(a.K, 1.0 / (f * f), 1e-10);
      EXPECT_NEAR(a.H, -1.0 / f, 1e-10);
    }
    // The poles: Su = 0, no normal, so no offset point.
    EXPECT_TRUE(std::isnan(o.evaluate(0.3, 0.0).p.x));
    EXPECT_TRUE(std::isnan(o.evaluate(0.3, 1.0).suu.z));
  }
}

TEST(OffsetSurface, TorusOffsetHasTheCurvaturesOfTheThickerTorus) {
  const auto torus = shared(test::makeTorus(3.0, 1.0));
  const OffsetSurface o(torus, 0.5);
  for (auto [u, v] : test::randomParameters(torus->domain(), 200, 9)) {
    const GeometricAttributes a = computeAttributes(o.evaluate(u, v));
    const test::TorusClosedForm c = test::torusClosedForm(a.point, 3.0, 1.5);
    EXPECT_LT(relativeError(a.point, c.point), 1e-13);
    EXPECT_NEAR(a.K, c.K, 1e-11);
    EXPECT_NEAR(a.H, c.H, 1e-11);
    EXPECT_NEAR(a.k1, c.k1, 1e-11);
    EXPECT_NEAR(a.k2, c.k2, 1e-11);
  }
}

// Central differences of the position and of the first derivatives (h = 1e-5 of the domain: truncation ~1e-10,
// round-off ~1e-11 relative).
TEST(OffsetSurface, DerivativesMatchCentralDifferencesOnRandomSurfaces) {
  double worst = 0.0;
  for (int k = 0; k < 40; ++k) {
    test::RandomSurfaceSpec spec;
    spec.degreeU = 1 + k % 7;
    spec.degreeV = 1 + (k / 7) % 7;
    spec.maxMultiplicity = 1;
    const auto basis = shared(test::makeRandomSurface(300 + k, spec));
    const OffsetSurface o(basis, 0.05 * (1 + k % 3) * (k % 2 ? 1 : -1));
    const ParamDomain d = basis->domain();
    const double h = 1e-5 * (d.u1 - d.u0);
    for (auto [u, v] : test::randomParameters({d.u0 + 2 * h, d.u1 - 2 * h, d.v0 + 2 * h, d.v1 - 2 * h}, 6, 11 + k)) {
      // Stay inside one span: differences across a knot see the other polynomial piece.
      const SurfaceSample s = o.evaluate(u, v), pu = o.evaluate(u + h, v), mu = o.evaluate(u - h, v),
                          pv = o.evaluate(u, v + h), mv = o.evaluate(u, v - h);
      const double scale = glm::length(s.su) + glm::length(s.sv) + glm::length(s.suu) + glm::length(s.svv);
      const double errors[] = {relativeError((pu.p - mu.p) / (2 * h), s.su, scale),
                               relativeError((pv.p - mv.p) / (2 * h), s.sv, scale),
                               relativeError((pu.su - mu.su) / (2 * h), s.suu, scale),
                               relativeError((pv.sv - mv.sv) / (2 * h), s.svv, scale),
                               relativeError((pv.su - mv.su) / (2 * h), s.suv, scale),
                               relativeError((pu.sv - mu.sv) / (2 * h), s.suv, scale)};
      for (double e : errors) {
        worst = std::max(worst, e);
        EXPECT_LT(e, 1e-6) << "surface " << k << " at (" << u << ", " << v << ")";
      }
    }
  }
  std::cout << "[ worst    ] offset_central_difference = " << worst << "\n";
}

TEST(OffsetSurface, MatchesOcctGeomOffsetSurfaceThroughGeomLPropSLProps) {
  int compared = 0;
  for (int k = 0; k < 24; ++k) {
    test::RandomSurfaceSpec spec;
    // OCCT refuses C0 bases: degree 2 and up with simple interior knots.
    spec.degreeU = 2 + k % 5;
    spec.degreeV = 2 + (k / 5) % 4;
    spec.maxMultiplicity = 1;
    if (k >= 20) spec.degreeU = 9 + (k - 20);  // up to 12, where OCCT's own D2 keeps its digits (cad_reader_test)
    const auto basis = shared(test::makeRandomSurface(700 + k, spec));
    const double distance = k % 2 ? 0.07 : -0.11;
    const OffsetSurface ours(basis, distance);
    const Handle(Geom_OffsetSurface) occt = new Geom_OffsetSurface(test::toOcctSurface(*basis), distance);
    for (auto [u, v] : test::randomParameters(basis->domain(), 10, 40 + k)) {
      GeomLProp_SLProps p(occt, u, v, 2, 1e-12);
      if (!p.IsCurvatureDefined()) continue;
      const GeometricAttributes a = computeAttributes(ours.evaluate(u, v));
      const double d1 = std::max(p.D1U().Magnitude(), p.D1V().Magnitude());
      const double d2 = std::max({p.D2U().Magnitude(), p.D2V().Magnitude(), p.DUV().Magnitude(), d1});
      const double kScale = std::max(std::abs(p.MaxCurvature()), std::abs(p.MinCurvature())) + 1.0;
      const std::string at =
          "surface " + std::to_string(k) + " at (" + std::to_string(u) + ", " + std::to_string(v) + ")";
      EXPECT_LE(glm::length(a.point - glm::dvec3(p.Value().X(), p.Value().Y(), p.Value().Z())), 1e-12) << at;
      EXPECT_NEAR(a.su, p.D1U().Magnitude(), 1e-9 * d1) << at;
      EXPECT_NEAR(a.sv, p.D1V().Magnitude(), 1e-9 * d1) << at;
      EXPECT_NEAR(a.suu, p.D2U().Magnitude(), 1e-9 * d2) << at;
      EXPECT_NEAR(a.suv, p.DUV().Magnitude(), 1e-9 * d2) << at;
      EXPECT_NEAR(a.svv, p.D2V().Magnitude(), 1e-9 * d2) << at;
      EXPECT_NEAR(a.normal.x, p.Normal().X(), 1e-9) << at;
      EXPECT_NEAR(a.normal.y, p.Normal().Y(), 1e-9) << at;
      EXPECT_NEAR(a.normal.z, p.Normal().Z(), 1e-9) << at;
      EXPECT_NEAR(a.K, p.GaussianCurvature(), 1e-9 * kScale * kScale) << at;
      EXPECT_NEAR(a.H, p.MeanCurvature(), 1e-9 * kScale) << at;
      EXPECT_NEAR(a.k1, p.MaxCurvature(), 1e-9 * kScale) << at;
      EXPECT_NEAR(a.k2, p.MinCurvature(), 1e-9 * kScale) << at;
      ++compared;
    }
  }
  EXPECT_GT(compared, 200);
}

TEST(OffsetSurface, KeepsTheBasisParametersAndAnswersAsAnOffset) {
  const auto sphere = shared(test::makeUnitSphere());
  const auto angular =
      std::make_shared<ReparamNurbsSurface>(sphere, ParamMap::identity(), ParamMap::halfAngle({0.0, 0.5, 1.0}));
  const OffsetSurface o(angular, 0.5);
  EXPECT_EQ(o.kind(), "offset of rational nurbs (angular v)");
  ASSERT_TRUE(o.nurbsData());
  EXPECT_EQ(o.nurbsData()->surface, sphere.get());
  EXPECT_EQ(o.nurbsData()->offset, 0.5);
  EXPECT_EQ(o.nurbsData()->mapBreaksV, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(o.spanLayout().breaksU, sphere->spanBreaksU());
  const glm::dvec3 p = o.evaluate(0.3, 0.4).p, q = angular->evaluate(0.3, 0.4).p;
  EXPECT_NEAR(glm::length(p), 1.5, 1e-14);
  EXPECT_LT(glm::length(p / 1.5 - q), 1e-14);
  // One-sided at a knot of the basis: the sides of its knot line, offset.
  const SurfaceDerivatives below = o.evaluateSided(0.25, 0.3, ParamSide::Below, ParamSide::Above);
  EXPECT_EQ(below.order, 2);
  EXPECT_LT(glm::length(below.d[0][0] - o.evaluate(0.25, 0.3).p), 1e-14);
  EXPECT_THROW(OffsetSurface(std::make_shared<OffsetSurface>(sphere, 0.1), 0.2), GeometryError);
  EXPECT_THROW(OffsetSurface(sphere, NAN), GeometryError);
}

}  // namespace
}  // namespace ab
