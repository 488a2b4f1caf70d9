// NurbsSurface evaluation: basis functions against the Cox-de Boor recursion, derivatives against
// finite differences of the evaluator's own P, everything against OpenCASCADE's BSplSLib, closed-form
// points of the exact torus and sphere, and the edge cases of the knot vectors.
#include "geometry/nurbs/nurbs_surface.h"
#include "tests/geometry/occt_peer.h"
#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>
#include <random>
#include <stdexcept>
#include <tuple>

namespace ab {
namespace {

using test::makeRandomSurface;
using test::RandomSurfaceSpec;
using test::relativeError;

// Cox-de Boor recursion with 0/0 = 0: an independent path to N_{i,p}(t) (half-open spans, so callers
// stay off the knots). Level by level (N_{i+k,d} for d = 0..p), so degree 25 costs p^2, not 2^p calls.
double coxDeBoor(const std::vector<double>& knots, int i, int p, double t) {
  std::vector<double> n(static_cast<size_t>(p + 1));
  for (int k = 0; k <= p; ++k) n[k] = knots[i + k] <= t && t < knots[i + k + 1] ? 1.0 : 0.0;
  for (int d = 1; d <= p; ++d)
    for (int k = 0; k + d <= p; ++k) {
      const int j = i + k;
      const double a = knots[j + d] - knots[j], b = knots[j + d + 1] - knots[j + 1];
      double out = 0.0;
      if (a > 0) out += (t - knots[j]) / a * n[k];
      if (b > 0) out += (knots[j + d + 1] - t) / b * n[k + 1];
      n[k] = out;
    }
  return n[0];
}

// Fourth-order central differences (five-point stencils) of a vector function of one parameter.
glm::dvec3 firstDifference(const std::function<glm::dvec3(double)>& f, double x, double h) {
  return (8.0 * (f(x + h) - f(x - h)) - (f(x + 2 * h) - f(x - 2 * h))) / (12.0 * h);
}
glm::dvec3 secondDifference(const std::function<glm::dvec3(double)>& f, double x, double h) {
  return (16.0 * (f(x + h) + f(x - h)) - (f(x + 2 * h) + f(x - 2 * h)) - 30.0 * f(x)) / (12.0 * h * h);
}

// True when t is at least `margin` away from every knot-span boundary (where derivatives may jump).
bool awayFromBreaks(const std::vector<double>& breaks, double t, double margin) {
  for (double b : breaks)
    if (std::abs(t - b) < margin) return false;
  return true;
}

void report(const char* key, double value) {
  ::testing::Test::RecordProperty(key, std::to_string(value));
  std::cout << "[ worst    ] " << key << " = " << value << "\n";
}

TEST(FindKnotSpan, HandlesRepeatedKnotsAndDomainEnds) {
  const std::vector<double> knots = {0, 0, 0, 1, 1, 2, 3, 3, 3};  // degree 2, 6 control points
  EXPECT_EQ(findKnotSpan(knots, 2, 5, 0.0), 2);
  EXPECT_EQ(findKnotSpan(knots, 2, 5, 0.5), 2);
  EXPECT_EQ(findKnotSpan(knots, 2, 5, 1.0), 4);  // a repeated knot belongs to the span on its right
  EXPECT_EQ(findKnotSpan(knots, 2, 5, 1.5), 4);
  EXPECT_EQ(findKnotSpan(knots, 2, 5, 2.0), 5);
  EXPECT_EQ(findKnotSpan(knots, 2, 5, 3.0), 5);                 // the upper end maps to the last non-empty span
  const std::vector<double> unclamped = {0, 1, 2, 3, 4, 5, 6};  // degree 2, 4 points, domain [2,4]
  EXPECT_EQ(findKnotSpan(unclamped, 2, 3, 2.0), 2);
  EXPECT_EQ(findKnotSpan(unclamped, 2, 3, 3.5), 3);
  EXPECT_EQ(findKnotSpan(unclamped, 2, 3, 4.0), 3);
}

TEST(FindKnotSpan, RandomKnotVectorsBracketTheParameter) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const int p = 1 + trial % kMaxNurbsDegree, count = p + 1 + trial % 7;
    const std::vector<double> knots = test::makeRandomKnots(rng, p, count, trial % 2 == 0, -1.5, 4.0, -1);
    std::uniform_real_distribution<double> t(knots[p], knots[count]);
    for (int k = 0; k < 20; ++k) {
      // Half the queries sit exactly on a knot inside the domain.
      double x = k % 2 ? t(rng) : knots[p + static_cast<size_t>(k / 2) % (count - p + 1)];
      const int span = findKnotSpan(knots, p, count - 1, x);
      ASSERT_GE(span, p);
      ASSERT_LE(span, count - 1);
      ASSERT_LT(knots[span], knots[span + 1]) << "empty span chosen";
      if (x < knots[count]) {
        EXPECT_LE(knots[span], x);
        EXPECT_LT(x, knots[span + 1]);
      } else {
        EXPECT_EQ(knots[span + 1], knots[count]);
      }
    }
  }
}

TEST(BasisFunctions, PartitionOfUnityAndAgreementWithCoxDeBoor) {
  std::mt19937_64 rng(7);
  double worstValue = 0, worstDerivative = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int p = 1 + trial % kMaxNurbsDegree, count = p + 1 + trial % 6;
    const std::vector<double> knots = test::makeRandomKnots(rng, p, count, trial % 3 != 0, 0.5, 2.0, -1);
    const double h = 1e-5;
    const std::vector<double> breaks(knots.begin() + p, knots.begin() + count + 1);
    std::uniform_real_distribution<double> dist(knots[p], knots[count]);
    double t = dist(rng);
    while (!awayFromBreaks(breaks, t, 3 * h)) t = dist(rng);
    const int span = findKnotSpan(knots, p, count - 1, t);
    double ders[3][kMaxNurbsDegree + 1];
    basisFunctionDerivatives(knots, span, p, t, 2, ders);
    double sum0 = 0, sum1 = 0, sum2 = 0, scale1 = 0, scale2 = 0;
    for (int j = 0; j <= p; ++j) {
      EXPECT_GE(ders[0][j], -1e-15);
      sum0 += ders[0][j];
      sum1 += ders[1][j];
      sum2 += ders[2][j];
      scale1 += std::abs(ders[1][j]);
      scale2 += std::abs(ders[2][j]);
      const int i = span - p + j;
      const double ref = coxDeBoor(knots, i, p, t);
      worstValue = std::max(worstValue, std::abs(ders[0][j] - ref));
      // Derivatives against fourth-order differences of the recursion.
      const double d1 = (8 * (coxDeBoor(knots, i, p, t + h) - coxDeBoor(knots, i, p, t - h)) -
                         (coxDeBoor(knots, i, p, t + 2 * h) - coxDeBoor(knots, i, p, t - 2 * h))) /
                        (12 * h);
      worstDerivative = std::max(worstDerivative, std::abs(ders[1][j] - d1) / std::max(1.0, scale1));
    }
    EXPECT_NEAR(sum0, 1.0, 1e-14);
    EXPECT_NEAR(sum1, 0.0, 1e-13 * std::max(1.0, scale1));
    EXPECT_NEAR(sum2, 0.0, 1e-12 * std::max(1.0, scale2));
    if (p == 1) {
      EXPECT_EQ(sum2, 0.0) << "second derivatives of degree 1 must be exactly 0";
    }
  }
  EXPECT_LT(worstValue, 1e-14);
  EXPECT_LT(worstDerivative, 1e-6);
}

TEST(NurbsClosedForm, TorusPointsLieOnTheTorusAndQuarterKnotsAreRightAngles) {
  const NurbsSurface torus = test::makeTorus();
  double worst = 0;
  for (auto [u, v] : test::randomParameters(torus.domain(), 1000, 1)) {
    const glm::dvec3 p = torus.evaluate(u, v).p;
    worst = std::max(worst, glm::length(p - test::torusClosedForm(p).point));
  }
  report("torus_point_distance", worst);
  EXPECT_LT(worst, 1e-14);
  for (int a = 0; a <= 4; ++a)
    for (int b = 0; b <= 4; ++b) {
      const double theta = a * std::numbers::pi / 2, phi = b * std::numbers::pi / 2;
      const glm::dvec3 expected((3 + std::cos(phi)) * std::cos(theta), (3 + std::cos(phi)) * std::sin(theta),
                                std::sin(phi));
      EXPECT_LT(glm::length(torus.evaluate(a / 4.0, b / 4.0).p - expected), 4e-15);
    }
}

TEST(NurbsClosedForm, SpherePointsHaveUnitLength) {
  const NurbsSurface sphere = test::makeUnitSphere();
  double worst = 0;
  for (auto [u, v] : test::randomParameters(sphere.domain(), 1000, 2))
    worst = std::max(worst, std::abs(glm::length(sphere.evaluate(u, v).p) - 1.0));
  report("sphere_radius_error", worst);
  EXPECT_LT(worst, 1e-15);
  EXPECT_EQ(sphere.evaluate(0.3, 0.0).p, glm::dvec3(0, 0, -1));
  EXPECT_EQ(sphere.evaluate(0.7, 1.0).p, glm::dvec3(0, 0, 1));
}

// Random surfaces for the differential tests: every degree pair 1..5, clamped and unclamped knots,
// domains at 0 and at 2.5, plus degree 10.
std::vector<RandomSurfaceSpec> differentialSpecs() {
  std::vector<RandomSurfaceSpec> specs;
  for (int du = 1; du <= 5; ++du)
    for (int dv = 1; dv <= 5; ++dv)
      for (int variant = 0; variant < 3; ++variant) {
        RandomSurfaceSpec s;
        s.degreeU = du;
        s.degreeV = dv;
        s.clamped = variant != 1;
        s.domainStart = variant == 2 ? 2.5 : 0.0;
        s.domainLength = variant == 2 ? 4.5 : 1.0;
        specs.push_back(s);
      }
  RandomSurfaceSpec high;
  high.degreeU = 10;
  high.degreeV = 3;
  specs.push_back(high);
  high.degreeV = 10;
  high.clamped = false;
  specs.push_back(high);
  return specs;
}

// position() (the mesher's position-only path) is evaluate().p bit for bit, at random points, on the
// knots and at the domain's ends, for every degree pair the differential tests use.
TEST(NurbsPosition, BitForBitThePointOfEvaluate) {
  const auto specs = differentialSpecs();
  for (size_t k = 0; k < specs.size(); ++k) {
    const NurbsSurface s = makeRandomSurface(300 + k, specs[k]);
    const ParamDomain d = s.domain();
    std::vector<std::pair<double, double>> at = test::randomParameters(d, 200, 400 + k);
    for (double u : s.spanBreaksU())
      for (double v : s.spanBreaksV()) at.emplace_back(u, v);
    for (auto [u, v] : at) {
      const glm::dvec3 p = s.position(u, v), e = s.evaluate(u, v).p;
      ASSERT_TRUE(p.x == e.x && p.y == e.y && p.z == e.z)
          << "degrees " << s.degreeU() << "x" << s.degreeV() << " at " << u << "," << v << ": " << p.x - e.x;
    }
  }
}

bool sameBits(const SurfaceSample& a, const SurfaceSample& b) {
  for (auto m : {&SurfaceSample::p, &SurfaceSample::su, &SurfaceSample::sv, &SurfaceSample::suu, &SurfaceSample::suv,
                 &SurfaceSample::svv})
    if (!((a.*m).x == (b.*m).x && (a.*m).y == (b.*m).y && (a.*m).z == (b.*m).z)) return false;
  return true;
}

// evaluateGrid (the grid planner's sampling) is evaluate() at every grid point, bit for bit, knots and
// domain ends among the grid lines.
TEST(NurbsPosition, GridIsEvaluateBitForBit) {
  const auto specs = differentialSpecs();
  for (size_t k = 0; k < specs.size(); ++k) {
    const NurbsSurface s = makeRandomSurface(500 + k, specs[k]);
    const ParamDomain d = s.domain();
    std::vector<double> us = s.spanBreaksU(), vs = s.spanBreaksV();
    for (auto [u, v] : test::randomParameters(d, 7, 600 + k)) {
      us.push_back(u);
      vs.push_back(v);
    }
    std::vector<SurfaceSample> grid(us.size() * vs.size());
    s.evaluateGrid(us, vs, grid);
    for (size_t b = 0; b < vs.size(); ++b)
      for (size_t a = 0; a < us.size(); ++a)
        ASSERT_TRUE(sameBits(grid[a + b * us.size()], s.evaluate(us[a], vs[b])))
            << "degrees " << s.degreeU() << "x" << s.degreeV() << " at " << us[a] << "," << vs[b];
  }
}

// Far from the model's origin a surface has the derivatives it has near it (the span block's origin,
// kernels/nurbs_basis.h HomogeneousDerivs). Control points on a 1/1024 grid, weights of two bits and a shift of
// 2^21 are exact in double, so the shifted surface is exactly the same surface moved: its derivatives must have
// the same bits, its point the moved point to one rounding. Summing the shifted points themselves (before the
// block origin) misses |Su| by about 1e-9 relative here, and a real near-pole point lost 3e-7 of k2.
TEST(NurbsPosition, MovedFarFromTheOriginTheSameDerivatives) {
  std::mt19937_64 rng(77);
  std::uniform_int_distribution<int> grid(0, 1024), weight(2, 6);
  const glm::dvec3 shift(2097152.0, -4194304.0, 1048576.0);
  auto knots = [](int degree, int count) {  // clamped, interior knots on a 1/8 grid
    std::vector<double> k(static_cast<std::size_t>(degree + 1), 0.0);
    for (int i = 1; i < count - degree; ++i) k.push_back(i / 8.0);
    k.insert(k.end(), static_cast<std::size_t>(degree + 1), (count - degree) / 8.0);
    return k;
  };
  for (auto [p, q, rational] : {std::tuple{3, 3, false}, {2, 3, true}, {1, 2, true}, {5, 4, false}}) {
    const int nu = p + 3, nv = q + 2;
    std::vector<glm::dvec3> near, far;
    std::vector<double> w;
    for (int i = 0; i < nu * nv; ++i) {
      near.emplace_back(grid(rng) / 1024.0, grid(rng) / 1024.0, grid(rng) / 1024.0);
      far.push_back(near.back() + shift);
      w.push_back(rational ? weight(rng) / 4.0 : 1.0);
    }
    const NurbsSurface a(p, q, knots(p, nu), knots(q, nv), nu, nv, near, w);
    const NurbsSurface b(p, q, knots(p, nu), knots(q, nv), nu, nv, far, w);
    for (auto [u, v] : test::randomParameters(a.domain(), 100, 9)) {
      const SurfaceSample x = a.evaluate(u, v), y = b.evaluate(u, v);
      for (auto m :
           {&SurfaceSample::su, &SurfaceSample::sv, &SurfaceSample::suu, &SurfaceSample::suv, &SurfaceSample::svv})
        ASSERT_TRUE((x.*m).x == (y.*m).x && (x.*m).y == (y.*m).y && (x.*m).z == (y.*m).z)
            << "degrees " << p << "x" << q << " at " << u << "," << v << ": " << glm::length(x.*m - y.*m);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(y.p[c] - shift[c], x.p[c], 1e-9) << u << "," << v;
    }
  }
}

TEST(NurbsFiniteDifferences, DerivativesOfRandomRationalSurfaces) {
  double worst1 = 0, worst2 = 0, worst2FromP = 0;
  const auto specs = differentialSpecs();
  for (size_t k = 0; k < specs.size(); ++k) {
    const NurbsSurface s = makeRandomSurface(100 + k, specs[k]);
    const ParamDomain d = s.domain();
    const double h = 1e-4 * (d.u1 - d.u0), hp = 5e-4 * (d.u1 - d.u0);
    const auto bu = s.spanBreaksU(), bv = s.spanBreaksV();
    int used = 0;
    for (auto [u, v] : test::randomParameters(d, 60, 200 + k)) {
      if (!awayFromBreaks(bu, u, 2.5 * hp) || !awayFromBreaks(bv, v, 2.5 * hp)) continue;
      ++used;
      const SurfaceSample e = s.evaluate(u, v);
      auto alongU = [&](auto member) {
        return std::function<glm::dvec3(double)>([&, member](double x) { return s.evaluate(x, v).*member; });
      };
      auto alongV = [&](auto member) {
        return std::function<glm::dvec3(double)>([&, member](double y) { return s.evaluate(u, y).*member; });
      };
      const double e1 = std::max(relativeError(e.su, firstDifference(alongU(&SurfaceSample::p), u, h)),
                                 relativeError(e.sv, firstDifference(alongV(&SurfaceSample::p), v, h)));
      const double e2 = std::max({relativeError(e.suu, firstDifference(alongU(&SurfaceSample::su), u, h)),
                                  relativeError(e.suv, firstDifference(alongV(&SurfaceSample::su), v, h)),
                                  relativeError(e.suv, firstDifference(alongU(&SurfaceSample::sv), u, h)),
                                  relativeError(e.svv, firstDifference(alongV(&SurfaceSample::sv), v, h))});
      // Second derivatives straight from P: second differences and the mixed difference of differences.
      const auto suFromP = [&](double y) {
        return firstDifference([&](double x) { return s.evaluate(x, y).p; }, u, hp);
      };
      const double e2p = std::max({relativeError(e.suu, secondDifference(alongU(&SurfaceSample::p), u, hp)),
                                   relativeError(e.svv, secondDifference(alongV(&SurfaceSample::p), v, hp)),
                                   relativeError(e.suv, firstDifference(suFromP, v, hp))});
      EXPECT_LT(e1, 1e-7) << "degrees " << s.degreeU() << "x" << s.degreeV() << " at " << u << "," << v;
      EXPECT_LT(e2, 1e-6) << "degrees " << s.degreeU() << "x" << s.degreeV() << " at " << u << "," << v;
      EXPECT_LT(e2p, 1e-5) << "degrees " << s.degreeU() << "x" << s.degreeV() << " at " << u << "," << v;
      worst1 = std::max(worst1, e1);
      worst2 = std::max(worst2, e2);
      worst2FromP = std::max(worst2FromP, e2p);
    }
    EXPECT_GT(used, 10) << "too few sample points away from the knots";
  }
  report("fd_first_derivatives", worst1);
  report("fd_second_derivatives_from_Su_Sv", worst2);
  report("fd_second_derivatives_from_P", worst2FromP);
}

TEST(NurbsOcct, PointAndDerivativesMatchGeomBSplineSurfaceD2) {
  double worstP = 0, worst1 = 0, worst2 = 0;
  const auto specs = differentialSpecs();
  for (size_t k = 0; k < specs.size(); ++k) {
    const NurbsSurface s = makeRandomSurface(300 + k, specs[k]);
    const Handle(Geom_BSplineSurface) occt = test::toOcctSurface(s);
    double u0, u1, v0, v1;
    occt->Bounds(u0, u1, v0, v1);
    const ParamDomain d = s.domain();
    ASSERT_EQ(u0, d.u0);
    ASSERT_EQ(u1, d.u1);
    ASSERT_EQ(v0, d.v0);
    ASSERT_EQ(v1, d.v1);
    auto params = test::randomParameters(d, 40, 400 + k);
    params.insert(params.end(), {{d.u0, d.v0}, {d.u1, d.v1}, {d.u0, d.v1}, {d.u1, d.v0}});
    for (auto [u, v] : params) {
      gp_Pnt p;
      gp_Vec su, sv, suu, svv, suv;
      occt->D2(u, v, p, su, sv, suu, svv, suv);
      auto g = [](const gp_XYZ& x) { return glm::dvec3(x.X(), x.Y(), x.Z()); };
      const SurfaceSample e = s.evaluate(u, v);
      const double eP = relativeError(e.p, g(p.XYZ()));
      const double e1 = std::max(relativeError(e.su, g(su.XYZ())), relativeError(e.sv, g(sv.XYZ())));
      const double e2 = std::max(
          {relativeError(e.suu, g(suu.XYZ())), relativeError(e.suv, g(suv.XYZ())), relativeError(e.svv, g(svv.XYZ()))});
      const std::string where = "degrees " + std::to_string(s.degreeU()) + "x" + std::to_string(s.degreeV()) +
                                " spec " + std::to_string(k) + " at " + std::to_string(u) + "," + std::to_string(v);
      EXPECT_LT(eP, 1e-12) << where;
      EXPECT_LT(e1, 1e-9) << where;
      EXPECT_LT(e2, 1e-9) << where;
      worstP = std::max(worstP, eP);
      worst1 = std::max(worst1, e1);
      worst2 = std::max(worst2, e2);
    }
  }
  report("occt_point", worstP);
  report("occt_first_derivatives", worst1);
  report("occt_second_derivatives", worst2);
}

// Linear precision: with control points at the Greville abscissae (mean of `degree` consecutive inner
// knots) any B-spline reproduces (u, v) on its domain, for every degree up to kMaxNurbsDegree (25) and any knot vector.
TEST(NurbsEdgeCases, GrevilleNetsReproduceTheParameterPlaneAtEveryDegree) {
  std::mt19937_64 rng(17);
  double worst = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int p = kMaxNurbsDegree - trial % 4, q = 1 + trial % kMaxNurbsDegree;
    const int nu = p + 1 + trial % 3, nv = q + 1 + trial % 4;
    const bool clamped = trial % 2 == 0;
    auto ku = test::makeRandomKnots(rng, p, nu, clamped, 2.5, 4.5, -1);
    auto kv = test::makeRandomKnots(rng, q, nv, clamped, -1.0, 2.0, -1);
    auto greville = [](const std::vector<double>& k, int deg, int i) {
      double sum = 0;
      for (int r = 1; r <= deg; ++r) sum += k[i + r];
      return sum / deg;
    };
    std::vector<glm::dvec3> points;
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) points.emplace_back(greville(ku, p, i), greville(kv, q, j), 1.0);
    // Equal weights other than 1 make the surface "rational" but must not change it.
    const NurbsSurface s(p, q, ku, kv, nu, nv, points, std::vector<double>(points.size(), 1.7));
    auto params = test::randomParameters(s.domain(), 20, 900 + trial);
    params.emplace_back(s.domain().u1, s.domain().v1);
    for (auto [u, v] : params) {
      const SurfaceSample e = s.evaluate(u, v);
      worst = std::max({worst, relativeError(e.p, glm::dvec3(u, v, 1.0)), glm::length(e.su - glm::dvec3(1, 0, 0)),
                        glm::length(e.sv - glm::dvec3(0, 1, 0)), glm::length(e.suu) / 100, glm::length(e.suv) / 100,
                        glm::length(e.svv) / 100});
    }
  }
  report("greville_linear_precision", worst);
  EXPECT_LT(worst, 1e-10);
}

TEST(NurbsEdgeCases, CreaseAtInteriorKnotOfFullMultiplicity) {
  // Degree 3 in u with a triple knot at 0.4: C0 there. The evaluation at the knot is finite, P is
  // continuous from both sides, and the derivatives at the knot are those of the span on its right.
  std::vector<glm::dvec3> points;
  std::vector<double> weights;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> z(-1, 1), w(0.5, 2);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 7; ++i) {
      points.emplace_back(i, j, z(rng));
      weights.push_back(w(rng));
    }
  const NurbsSurface s(3, 2, {0, 0, 0, 0, 0.4, 0.4, 0.4, 1, 1, 1, 1}, {0, 0, 0, 1, 1, 1}, 7, 3, points, weights);
  EXPECT_EQ(s.spanBreaksU(), (std::vector<double>{0, 0.4, 1}));
  for (double v : {0.0, 0.37, 1.0}) {
    const SurfaceSample at = s.evaluate(0.4, v), left = s.evaluate(0.4 - 1e-10, v), right = s.evaluate(0.4 + 1e-10, v);
    for (const glm::dvec3& x : {at.p, at.su, at.sv, at.suu, at.suv, at.svv})
      EXPECT_TRUE(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z));
    EXPECT_LT(glm::length(at.p - left.p), 1e-8);
    EXPECT_LT(glm::length(at.p - right.p), 1e-8);
    EXPECT_LT(relativeError(at.su, right.su), 1e-7);
    EXPECT_GT(glm::length(left.su - right.su), 1e-3) << "the crease should show in Su";
    // With multiplicity = degree the surface passes through control column 3 at the knot.
    const glm::dvec4 c = s.controlPoint(3, 0);
    if (v == 0.0) {
      EXPECT_LT(glm::length(at.p - glm::dvec3(c) / c.w), 1e-14);
    }
  }
}

TEST(NurbsEdgeCases, DomainNotStartingAtZeroAndDomainEnds) {
  RandomSurfaceSpec spec;
  spec.degreeU = 3;
  spec.degreeV = 2;
  spec.domainStart = 2.5;
  spec.domainLength = 4.5;
  for (bool clamped : {true, false}) {
    spec.clamped = clamped;
    const NurbsSurface s = makeRandomSurface(clamped ? 21 : 22, spec);
    const ParamDomain d = s.domain();
    EXPECT_EQ(d.u0, 2.5);
    EXPECT_EQ(d.u1, 7.0);
    EXPECT_EQ(d.v0, 2.5);
    EXPECT_EQ(d.v1, 7.0);
    for (double u : {d.u0, d.u1})
      for (double v : {d.v0, d.v1}) {
        // At the ends the value is the limit from inside the domain.
        const SurfaceSample at = s.evaluate(u, v);
        const double iu = u == d.u0 ? u + 1e-11 : u - 1e-11, iv = v == d.v0 ? v + 1e-11 : v - 1e-11;
        const SurfaceSample inside = s.evaluate(iu, iv);
        EXPECT_LT(glm::length(at.p - inside.p), 1e-9);
        EXPECT_LT(relativeError(at.su, inside.su), 1e-8);
        EXPECT_LT(relativeError(at.svv, inside.svv), 1e-7);
        if (clamped) {  // clamped surfaces interpolate their corner control points
          const glm::dvec4 c = s.controlPoint(u == d.u0 ? 0 : s.countU() - 1, v == d.v0 ? 0 : s.countV() - 1);
          EXPECT_LT(glm::length(at.p - glm::dvec3(c) / c.w), 1e-14);
        }
      }
  }
}

TEST(NurbsEdgeCases, InvalidConstructionsThrow) {
  const std::vector<glm::dvec3> pts(9, glm::dvec3(0.0));
  const std::vector<double> k6 = {0, 0, 0, 1, 1, 1};
  auto make = [&](int p, int q, std::vector<double> ku, std::vector<double> kv, int nu, int nv,
                  const std::vector<glm::dvec3>& cps, const std::vector<double>& w = {}) {
    return NurbsSurface(p, q, std::move(ku), std::move(kv), nu, nv, cps, w);
  };
  EXPECT_NO_THROW(make(2, 2, k6, k6, 3, 3, pts));
  EXPECT_THROW(make(2, 2, {0, 0, 0, 1, 0.5, 1}, k6, 3, 3, pts), std::invalid_argument);  // decreasing
  EXPECT_THROW(make(2, 2, {0, 0, 0, 1, 1}, k6, 3, 3, pts), std::invalid_argument);       // knot count
  EXPECT_THROW(make(2, 2, k6, {0, 0, 0, 0.5, 1, 1, 1}, 3, 3, pts), std::invalid_argument);
  std::vector<double> w(9, 1.0);
  w[4] = 0.0;
  EXPECT_THROW(make(2, 2, k6, k6, 3, 3, pts, w), std::invalid_argument);  // zero weight
  w[4] = -1.0;
  EXPECT_THROW(make(2, 2, k6, k6, 3, 3, pts, w), std::invalid_argument);  // negative weight
  EXPECT_THROW(make(2, 2, k6, k6, 3, 3, pts, std::vector<double>(8, 1.0)), std::invalid_argument);
  EXPECT_THROW(make(0, 2, {0, 0, 1, 1}, k6, 3, 3, pts), std::invalid_argument);  // degree 0
  const std::vector<double> k23(23, 0.0);
  EXPECT_THROW(make(11, 2, k23, k6, 11, 3, std::vector<glm::dvec3>(33)), std::invalid_argument);  // degree 11
  EXPECT_THROW(make(3, 2, {0, 0, 0, 0, 1, 1, 1}, k6, 3, 3, pts), std::invalid_argument);          // too few points
  EXPECT_THROW(make(2, 2, k6, k6, 3, 3, std::vector<glm::dvec3>(8)), std::invalid_argument);
  EXPECT_THROW(make(2, 2, {0, 0, 0, 0, 0, 0}, k6, 3, 3, pts), std::invalid_argument);  // empty domain
  // An interior knot of multiplicity degree + 1 would disconnect the surface.
  EXPECT_THROW(make(1, 2, {0, 0, 0.5, 0.5, 1, 1}, k6, 4, 3, std::vector<glm::dvec3>(12)), std::invalid_argument);
  // Surfaces that could not be evaluated anywhere: underflowing weights, a denormal domain.
  EXPECT_THROW(make(2, 2, k6, k6, 3, 3, pts, std::vector<double>(9, 5e-324)), std::invalid_argument);
  EXPECT_THROW(make(2, 2, k6, k6, 3, 3, pts, std::vector<double>(9, 1e200)), std::invalid_argument);
  EXPECT_THROW(make(2, 2, {0, 0, 0, 5e-324, 5e-324, 5e-324}, k6, 3, 3, pts), std::invalid_argument);
  // Limits of what is accepted: all weights tiny but equal evaluates like weights 1; a narrow domain works.
  const NurbsSurface tiny = make(2, 2, k6, k6, 3, 3, pts, std::vector<double>(9, 1e-150));
  EXPECT_TRUE(std::isfinite(tiny.evaluate(0.3, 0.6).suu.x));
  const NurbsSurface narrow = make(2, 2, {0, 0, 0, 1e-90, 1e-90, 1e-90}, k6, 3, 3, pts);
  EXPECT_TRUE(std::isfinite(narrow.evaluate(0.5e-90, 0.5).suu.x));
}

}  // namespace
}  // namespace ab
