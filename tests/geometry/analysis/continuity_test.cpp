// Continuity measures (geometry/analysis/continuity.h) and one-sided evaluation (NurbsSurface::evaluateSided):
// one-sided derivatives against OpenCASCADE's span-local LocalD3, third derivatives of the reparameterized
// surface against finite differences, the measures on surfaces built to have a known defect (double knot:
// C1 exactly; knot insertion into a C2 surface: still C2; triple knot with a kink: the built-in angle;
// two patches at a prescribed angle), and G1/G2 against LocalAnalysis_SurfaceContinuity and GeomLProp.
#include "geometry/analysis/continuity.h"
#include "geometry/analysis/internal/line_maximum.h"
#include "geometry/nurbs/nurbs_surface.h"
#include "geometry/nurbs/reparam_nurbs_surface.h"
#include "geometry/subdiv/subdiv_surface.h"
#include "tests/geometry/occt_peer.h"
#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>
#include <GeomAbs_Shape.hxx>
#include <GeomLProp_SLProps.hxx>
#include <LocalAnalysis_SurfaceContinuity.hxx>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>

namespace ab {
namespace {

using test::makeRandomSurface;
using test::relativeError;

glm::dvec3 toGlm(const gp_Vec& v) { return {v.X(), v.Y(), v.Z()}; }

// OCCT's knot index (1-based, distinct knots) of the value t.
int occtKnotIndex(const TColStd_Array1OfReal& knots, double t) {
  for (int k = knots.Lower(); k <= knots.Upper(); ++k)
    if (knots(k) == t) return k;
  return -1;
}

TEST(OneSidedEvaluation, MatchesOcctSpanLocalDerivativesAtInteriorKnots) {
  int checked = 0;
  for (int seed = 0; seed < 40; ++seed) {
    test::RandomSurfaceSpec spec;
    spec.degreeU = 1 + seed % 4;
    spec.degreeV = 1 + (seed / 4) % 4;
    spec.countU = spec.degreeU + 5;
    spec.countV = spec.degreeV + 4;
    spec.clamped = seed % 3 != 0;
    spec.maxMultiplicity = std::max(1, spec.degreeU - 1);
    const NurbsSurface s = makeRandomSurface(7000 + seed, spec);
    Handle(Geom_BSplineSurface) o = test::toOcctSurface(s);
    TColStd_Array1OfReal uk(1, o->NbUKnots()), vk(1, o->NbVKnots());
    o->UKnots(uk);
    o->VKnots(vk);
    const ParamDomain d = s.domain();
    std::mt19937_64 rng(seed);
    for (const KnotLine& line : s.knotLines()) {
      if (line.direction != 0) continue;
      const double v = std::uniform_real_distribution<double>(d.v0, d.v1)(rng);
      const int k = occtKnotIndex(uk, line.value);
      ASSERT_GT(k, 1);
      // A v span of OCCT: the distinct knot interval holding v.
      int kv = vk.Lower();
      while (kv + 1 < vk.Upper() && vk(kv + 1) <= v) ++kv;
      for (ParamSide side : {ParamSide::Below, ParamSide::Above}) {
        const SurfaceDerivatives ours = s.evaluateSided(line.value, v, side, ParamSide::Above);
        const int from = side == ParamSide::Below ? k - 1 : k;
        gp_Pnt p;
        gp_Vec d1u, d1v, d2u, d2v, d2uv, d3u, d3v, d3uuv, d3uvv;
        o->LocalD3(line.value, v, from, from + 1, kv, kv + 1, p, d1u, d1v, d2u, d2v, d2uv, d3u, d3v, d3uuv, d3uvv);
        const double scale = glm::length(ours.d[1][0]) + 1.0;
        EXPECT_LT(relativeError(ours.d[1][0], toGlm(d1u), scale), 1e-10) << seed;
        EXPECT_LT(relativeError(ours.d[0][1], toGlm(d1v), scale), 1e-10) << seed;
        EXPECT_LT(relativeError(ours.d[2][0], toGlm(d2u), glm::length(toGlm(d2u)) + scale), 1e-10) << seed;
        EXPECT_LT(relativeError(ours.d[1][1], toGlm(d2uv), glm::length(toGlm(d2uv)) + scale), 1e-10) << seed;
        EXPECT_LT(relativeError(ours.d[3][0], toGlm(d3u), glm::length(toGlm(d3u)) + scale), 1e-9) << seed;
        EXPECT_LT(relativeError(ours.d[2][1], toGlm(d3uuv), glm::length(toGlm(d3uuv)) + scale), 1e-9) << seed;
        EXPECT_LT(relativeError(ours.d[1][2], toGlm(d3uvv), glm::length(toGlm(d3uvv)) + scale), 1e-9) << seed;
        EXPECT_LT(relativeError(ours.d[0][3], toGlm(d3v), glm::length(toGlm(d3v)) + scale), 1e-9) << seed;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 40);
}

TEST(OneSidedEvaluation, OrderTwoIsEvaluateInsideSpans) {
  for (int seed = 0; seed < 20; ++seed) {
    const NurbsSurface s = makeRandomSurface(7100 + seed, {});
    for (auto [u, v] : test::randomParameters(s.domain(), 20, seed)) {
      const SurfaceSample e = s.evaluate(u, v);
      const SurfaceDerivatives d = s.evaluateSided(u, v, ParamSide::Below, ParamSide::Below);
      EXPECT_LT(relativeError(d.d[1][0], e.su), 1e-12);
      EXPECT_LT(relativeError(d.d[2][0], e.suu), 1e-12);
      EXPECT_LT(relativeError(d.d[1][1], e.suv), 1e-12);
      EXPECT_LT(relativeError(d.d[0][2], e.svv), 1e-12);
    }
  }
}

TEST(OneSidedEvaluation, ReparameterizedThirdDerivativesMatchFiniteDifferences) {
  test::RandomSurfaceSpec spec;
  spec.domainLength = 2.0;
  auto nurbs = std::make_shared<NurbsSurface>(makeRandomSurface(7200, spec));
  const ReparamNurbsSurface s(nurbs, ParamMap::halfAngle({0.0, 0.7, 2.0}), ParamMap::halfAngle({0.0, 2.0}));
  const double h = 1e-5;
  for (auto [u, v] : test::randomParameters(s.domain(), 30, 5)) {
    u = std::clamp(u, 0.01, 1.99);
    v = std::clamp(v, 0.01, 1.99);
    const SurfaceDerivatives d = s.evaluateSided(u, v, ParamSide::Above, ParamSide::Above);
    const SurfaceSample e = s.evaluate(u, v);
    EXPECT_LT(relativeError(d.d[2][0], e.suu), 1e-12);
    EXPECT_LT(relativeError(d.d[1][1], e.suv), 1e-12);
    const SurfaceSample up = s.evaluate(u + h, v), um = s.evaluate(u - h, v);
    const SurfaceSample vp = s.evaluate(u, v + h), vm = s.evaluate(u, v - h);
    const double f = 1.0 + glm::length(e.suu) + glm::length(e.svv);
    EXPECT_LT(relativeError(d.d[3][0], (up.suu - um.suu) / (2 * h), f), 1e-6);
    EXPECT_LT(relativeError(d.d[2][1], (vp.suu - vm.suu) / (2 * h), f), 1e-6);
    EXPECT_LT(relativeError(d.d[1][2], (up.svv - um.svv) / (2 * h), f), 1e-6);
    EXPECT_LT(relativeError(d.d[0][3], (vp.svv - vm.svv) / (2 * h), f), 1e-6);
  }
}

TEST(LineMaximum, FindsInteriorAndEndMaximaToParameterTolerance) {
  const auto smooth = [](double t) { return std::exp(-(t - 0.3137) * (t - 0.3137) * 40.0) + 0.1 * t; };
  const LineMaximum m = maximizeAlongLine(smooth, {0.0, 0.5, 1.0});
  // d/dt: -80 (t - c) e + 0.1 = 0 near c: t = c + 0.1 / 80.
  EXPECT_NEAR(m.t, 0.3137 + 0.1 / 80.0, 1e-5);
  const LineMaximum kink = maximizeAlongLine([](double t) { return 1.0 - std::abs(t - 0.61803); }, {0.0, 1.0}, 3);
  EXPECT_NEAR(kink.t, 0.61803, 1e-7);
  EXPECT_NEAR(kink.value, 1.0, 1e-7);
  const LineMaximum end = maximizeAlongLine([](double t) { return t * t; }, {-1.0, 0.0, 2.0});
  EXPECT_NEAR(end.t, 2.0, 1e-7);
  const LineMaximum none = maximizeAlongLine([](double) { return std::nan(""); }, {0.0, 1.0});
  EXPECT_TRUE(std::isnan(none.value));
}

// A bicubic over u in [0,2], v in [0,1] with the interior u knots given and a seeded random net.
NurbsSurface bicubic(std::vector<double> interiorU, std::uint64_t seed) {
  std::vector<double> ku{0, 0, 0, 0};
  ku.insert(ku.end(), interiorU.begin(), interiorU.end());
  ku.insert(ku.end(), {2, 2, 2, 2});
  const int nu = static_cast<int>(ku.size()) - 4, nv = 5;
  std::vector<double> kv{0, 0, 0, 0, 0.4, 1, 1, 1, 1};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<glm::dvec3> pts;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) pts.emplace_back(2.0 * i / (nu - 1) + 0.1 * jitter(rng), j / 4.0, jitter(rng));
  return NurbsSurface(3, 3, ku, kv, nu, nv, pts);
}

SurfaceModel modelOf(const NurbsSurface& s) {
  SurfaceModel m;
  m.addFace(std::make_shared<NurbsSurface>(s));
  return m;
}

const ContinuityRecord& onlyKnotLine(const std::vector<ContinuityRecord>& records, int direction, double value) {
  const ContinuityRecord* found = nullptr;
  for (const ContinuityRecord& r : records)
    if (!r.sharedEdge && r.line.direction == direction && r.line.value == value) found = &r;
  EXPECT_NE(found, nullptr);
  return *found;
}

TEST(Continuity, DoubleKnotInGenericBicubicIsC1ButNotC2) {
  const SurfaceModel m = modelOf(bicubic({0.7, 1.0, 1.0, 1.5}, 1));
  const std::vector<ContinuityRecord> records = analyzeContinuity(m);
  ASSERT_EQ(records.size(), 4u);  // u = 0.7, 1, 1.5 and v = 0.4
  const ContinuityRecord& r = onlyKnotLine(records, 0, 1.0);
  EXPECT_EQ(r.line.multiplicity, 2);
  EXPECT_EQ(r.continuityClass(), 1);
  EXPECT_TRUE(r.measures[kC1Jump].guaranteed);
  EXPECT_EQ(r.measures[kC1Jump].value, 0.0);
  EXPECT_LT(r.measures[kC1Jump].measured, 1e-12);
  EXPECT_FALSE(r.measures[kC2Jump].guaranteed);
  EXPECT_GT(r.measures[kC2Jump].value, 1e-2);
  EXPECT_LT(r.measures[kG1Angle].value, 1e-9);  // C1 with a regular parameterization is G1
  EXPECT_GT(r.measures[kG2Jump].value, 1e-3);
  EXPECT_EQ(r.measures[kC2Jump].where.u, 1.0);
  // A simple knot: C2 by construction, the cubic's third derivative jumps.
  const ContinuityRecord& simple = onlyKnotLine(records, 0, 0.7);
  EXPECT_LT(simple.measures[kC2Jump].measured, 1e-12);
  EXPECT_GT(simple.measures[kC3Jump].value, 1e-2);
}

TEST(Continuity, DoubleKnotMadeByKnotInsertionStaysC2) {
  const NurbsSurface c2 = bicubic({0.7, 1.0, 1.5}, 2);
  Handle(Geom_BSplineSurface) o = test::toOcctSurface(c2);
  o->InsertUKnot(1.0, 2, 1e-15, false);  // OCCT's own knot insertion: the same surface, knot 1 now double
  const NurbsSurface inserted = test::fromOcctSurface(*o);
  ASSERT_EQ(inserted.countU(), c2.countU() + 1);
  const std::vector<ContinuityRecord> records = analyzeContinuity(modelOf(inserted));
  const ContinuityRecord& r = onlyKnotLine(records, 0, 1.0);
  EXPECT_EQ(r.line.multiplicity, 2);
  EXPECT_EQ(r.continuityClass(), 1);
  EXPECT_LT(r.measures[kC2Jump].value, 1e-12);
  EXPECT_LT(r.measures[kG2Jump].value, 1e-9);
  EXPECT_GT(r.measures[kC3Jump].value, 1e-2);
}

TEST(Continuity, KnotLinesOfTrimmedFacesCountOnlyInsideTheTrims) {
  const NurbsSurface s = bicubic({0.7, 1.0, 1.0, 1.5}, 1);
  SurfaceModel m = modelOf(s);
  const ContinuityRecord whole = onlyKnotLine(analyzeContinuity(m), 0, 1.0);
  // A trim loop around u in [0.8, 1.2], v in [0.05, 0.35]: the double knot u = 1 crosses it, the knots
  // u = 0.7 and 1.5 do not (left out), v = 0.4 neither.
  TrimLoop loop;
  loop.uv = {{0.8, 0.05}, {1.2, 0.05}, {1.2, 0.35}, {0.8, 0.35}};
  m.faces[0].trims = {loop};
  const std::vector<ContinuityRecord> records = analyzeContinuity(m);
  ASSERT_EQ(records.size(), 1u);
  const ContinuityRecord& r = records[0];
  EXPECT_EQ(r.line.value, 1.0);
  const MeasureMaximum& c2 = r.measures[kC2Jump];
  EXPECT_GE(c2.where.v, 0.05);
  EXPECT_LE(c2.where.v, 0.35);
  EXPECT_LE(c2.value, whole.measures[kC2Jump].value + 1e-15);
  // The maximum inside the trims, against a dense scan of the same measure there (never above it).
  double scan = 0.0;
  for (int i = 0; i <= 3000; ++i) {
    const double v = 0.05 + 0.3 * i / 3000.0;
    CrossingSide a{s.evaluateSided(1.0, v, ParamSide::Below, ParamSide::Above), {1, 0}, {0, 1}, false};
    CrossingSide b{s.evaluateSided(1.0, v, ParamSide::Above, ParamSide::Above), {1, 0}, {0, 1}, false};
    scan = std::max(scan, crossingMeasures(a, b, {1e-300, 1e-300, 1e-300})[kC2Jump]);
  }
  // (The maximum is a corner, where |D_A| = |D_B| swap in the denominator: the scan's step 1e-4 misses it by
  // 3e-4 relative.)
  EXPECT_LE(scan, c2.value * (1.0 + 1e-12));
  EXPECT_NEAR(c2.value, scan, 1e-3 * scan);
  // The profiles (what bands draw) are NaN outside the trims.
  for (const ContinuityProfile& p : continuityProfiles(m, {}, 33))
    for (std::size_t i = 0; i < p.uv.size(); ++i)
      if (p.uv[i].y < 0.04 || p.uv[i].y > 0.36) {
        EXPECT_TRUE(std::isnan(p.values[i][kG1Angle]));
      }
}

// A cubic in u with a triple knot at u = 1 whose control polygon turns by `angle` there: straight legs
// along x before and along (cos a, 0, sin a) after, extruded along y (v cubic, generic heights in y only).
NurbsSurface kinkedCubic(double angle) {
  const std::vector<double> ku{0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2}, kv{0, 0, 0, 0, 1, 1, 1, 1};
  const glm::dvec3 dir(std::cos(angle), 0.0, std::sin(angle));
  const double before[] = {-1.0, -0.6, -0.25, 0.0};
  const double after[] = {0.3, 0.7, 1.2};
  std::vector<glm::dvec3> pts;
  for (int j = 0; j < 4; ++j) {
    const glm::dvec3 y(0.0, j * 0.5 + 0.05 * j * j, 0.0);
    for (double x : before) pts.push_back(y + glm::dvec3(x, 0, 0));
    for (double t : after) pts.push_back(y + t * dir);
  }
  return NurbsSurface(3, 3, ku, kv, 7, 4, pts);
}

TEST(Continuity, TripleKnotKinkGivesTheBuiltInAngle) {
  for (double degrees : {5.0, 30.0, 75.0}) {
    const SurfaceModel m = modelOf(kinkedCubic(degrees * M_PI / 180.0));
    const std::vector<ContinuityRecord> records = analyzeContinuity(m);
    ASSERT_EQ(records.size(), 1u);
    const ContinuityRecord& r = records[0];
    EXPECT_EQ(r.line.multiplicity, 3);
    EXPECT_EQ(r.continuityClass(), 0);
    EXPECT_NEAR(r.measures[kG1Angle].value, degrees, 1e-9);
    EXPECT_GT(r.measures[kC1Jump].value, 0.1);
  }
}

// Two bicubic patches sharing the edge x = 0 (a straight line along y, control points shared): A comes in
// along +x, B leaves along (cos a, 0, sin a); the rest of both nets is seeded random. The normals then
// differ by exactly `angle` along the whole edge. `flipB` reverses B's u direction (opposite orientation).
SurfaceModel twoPatches(double angle, bool flipB, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  const std::vector<double> k{0, 0, 0, 0, 1, 1, 1, 1};
  const double ys[] = {0.0, 0.3, 0.75, 1.0};
  const glm::dvec3 dir(std::cos(angle), 0.0, std::sin(angle));
  std::vector<glm::dvec3> a, b;
  for (int j = 0; j < 4; ++j) {
    const glm::dvec3 edge(0.0, ys[j], 0.0);
    a.push_back(edge + glm::dvec3(-1.0, jitter(rng), jitter(rng)));
    a.push_back(edge + glm::dvec3(-0.6, jitter(rng), jitter(rng)));
    a.push_back(edge + glm::dvec3(-0.3, 0.0, 0.0));
    a.push_back(edge);
    std::vector<glm::dvec3> row{edge, edge + 0.35 * dir, edge + 0.7 * dir + glm::dvec3(0, jitter(rng), jitter(rng)),
                                edge + 1.1 * dir + glm::dvec3(0, jitter(rng), jitter(rng))};
    if (flipB) std::reverse(row.begin(), row.end());
    b.insert(b.end(), row.begin(), row.end());
  }
  SurfaceModel m;
  m.addFace(std::make_shared<NurbsSurface>(3, 3, k, k, 4, 4, a));
  m.addFace(std::make_shared<NurbsSurface>(3, 3, k, k, 4, 4, b));
  return m;
}

TEST(Continuity, TwoPatchesAtPrescribedAngle) {
  for (bool flip : {false, true})
    for (double degrees : {0.0, 2.5, 40.0}) {
      const std::vector<ContinuityRecord> records = analyzeContinuity(twoPatches(degrees * M_PI / 180.0, flip, 3));
      ASSERT_EQ(records.size(), 1u) << degrees;
      const ContinuityRecord& r = records[0];
      EXPECT_TRUE(r.sharedEdge);
      EXPECT_EQ(r.face, 0);
      EXPECT_EQ(r.otherFace, 1);
      EXPECT_EQ(r.sameOrientation, !flip);
      EXPECT_NEAR(r.measures[kG1Angle].value, degrees, 1e-9) << degrees << " flip " << flip;
      EXPECT_TRUE(r.parameterizationsMatch);
      EXPECT_GT(r.measures[kC1Jump].value, 1e-3);
      EXPECT_NEAR(r.measures[kG1Angle].where.u, 1.0, 1e-15);
    }
}

// Our G1 and G2 measures at a point against OCCT: LocalAnalysis_SurfaceContinuity's G1Angle (the angle of
// OCCT's normals), and the normal curvature across the line from OCCT's principal curvatures and
// directions (Euler's formula) on each side. Surfaces are given as OCCT pieces meeting at the point.
void expectSameAsOcct(const Handle(Geom_Surface) & s1, double u1, double v1, const Handle(Geom_Surface) & s2, double u2,
                      double v2, const glm::dvec3& lineTangent, double g1angle, double g2jump) {
  LocalAnalysis_SurfaceContinuity la(s1, u1, v1, s2, u2, v2, GeomAbs_G2);
  ASSERT_TRUE(la.IsDone());
  EXPECT_NEAR(g1angle, la.G1Angle() * 180.0 / M_PI, 1e-9);
  double kappa[2];
  int side = 0;
  for (auto [s, u, v] : {std::tuple{s1, u1, v1}, std::tuple{s2, u2, v2}}) {
    GeomLProp_SLProps props(s, u, v, 2, 1e-12);
    ASSERT_TRUE(props.IsCurvatureDefined());
    gp_Dir dmax, dmin;
    props.CurvatureDirections(dmax, dmin);
    const glm::dvec3 n = toGlm(gp_Vec(props.Normal()));
    const glm::dvec3 w = glm::normalize(glm::cross(n, lineTangent));
    const double c = glm::dot(w, toGlm(gp_Vec(dmax)));
    kappa[side++] = props.MaxCurvature() * c * c + props.MinCurvature() * (1.0 - c * c);
  }
  EXPECT_NEAR(g2jump, std::abs(kappa[0] - kappa[1]), 1e-8 * (1.0 + std::abs(kappa[0])));
}

TEST(Continuity, G1AndG2AgreeWithOpenCascadeOnKnotLines) {
  for (const NurbsSurface& s : {bicubic({0.7, 1.0, 1.0, 1.5}, 4), kinkedCubic(0.4), bicubic({1.0, 1.0}, 5)}) {
    const std::vector<ContinuityRecord> records = analyzeContinuity(modelOf(s));
    for (const ContinuityRecord& r : records) {
      if (r.line.direction != 0) continue;
      Handle(Geom_BSplineSurface) left = test::toOcctSurface(s), right = test::toOcctSurface(s);
      const ParamDomain d = s.domain();
      left->Segment(d.u0, r.line.value, d.v0, d.v1);
      right->Segment(r.line.value, d.u1, d.v0, d.v1);
      for (int m : {kG1Angle, kG2Jump}) {
        const SurfaceLocation& w = r.measures[m].where;
        const SurfaceDerivatives a = s.evaluateSided(w.u, w.v, ParamSide::Below, ParamSide::Above);
        const auto ours =
            crossingMeasures({a, {1, 0}, {0, 1}, false},
                             {s.evaluateSided(w.u, w.v, ParamSide::Above, ParamSide::Above), {1, 0}, {0, 1}, false},
                             {1e-300, 1e-300, 1e-300});
        EXPECT_EQ(ours[m], r.measures[m].value);
        expectSameAsOcct(left, w.u, w.v, right, w.u, w.v, a.d[0][1], ours[kG1Angle], ours[kG2Jump]);
      }
    }
  }
}

TEST(Continuity, G1AndG2AgreeWithOpenCascadeOnSharedEdges) {
  const SurfaceModel m = twoPatches(12.0 * M_PI / 180.0, false, 9);
  const std::vector<ContinuityRecord> records = analyzeContinuity(m);
  ASSERT_EQ(records.size(), 1u);
  for (int k = 0; k <= 4; ++k) {
    const double v = k / 4.0;
    const auto& a = static_cast<const NurbsSurface&>(*m.faces[0].surface);
    const auto& b = static_cast<const NurbsSurface&>(*m.faces[1].surface);
    CrossingSide sa{a.evaluateSided(1.0, v, ParamSide::Below, ParamSide::Above), {1, 0}, {0, 1}, false};
    CrossingSide sb{b.evaluateSided(0.0, v, ParamSide::Above, ParamSide::Above), {1, 0}, {0, 1}, false};
    const auto ours = crossingMeasures(sa, sb, {1e-300, 1e-300, 1e-300});
    EXPECT_NEAR(ours[kG1Angle], 12.0, 1e-9);
    EXPECT_LE(ours[kG1Angle], records[0].measures[kG1Angle].value + 1e-12);
    EXPECT_LE(ours[kG2Jump], records[0].measures[kG2Jump].value + 1e-12);
    expectSameAsOcct(test::toOcctSurface(a), 1.0, v, test::toOcctSurface(b), 0.0, v, sa.d.d[0][1], ours[kG1Angle],
                     ours[kG2Jump]);
  }
}

TEST(Continuity, CatmullClarkCubeEdgesAreFoundAndTangentContinuous) {
  ControlMesh cube;
  for (int v = 0; v < 8; ++v) cube.points.push_back({v & 1 ? 1.0 : -1.0, v & 2 ? 1.0 : -1.0, v & 4 ? 1.0 : -1.0});
  for (auto f : {std::vector<int>{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}) {
    cube.faceSizes.push_back(4);
    cube.faceVertices.insert(cube.faceVertices.end(), f.begin(), f.end());
  }
  const SurfaceModel m = buildSubdivModel(cube, SubdivScheme::Catmark);
  const std::vector<ContinuityRecord> records = analyzeContinuity(m);
  ASSERT_EQ(records.size(), 12u);
  for (const ContinuityRecord& r : records) {
    EXPECT_TRUE(r.sharedEdge);
    EXPECT_TRUE(r.sameOrientation);
    EXPECT_LT(r.measures[kG1Angle].value, 0.5);
    EXPECT_TRUE(std::isnan(r.measures[kC3Jump].value));  // Bfr gives two derivatives
  }
}

// A cube (corners at +-1) with `cut` corners cut off at 0.3 of their edges: each cut corner becomes a
// triangle and each face touching it gains a corner (quads, pentagons, hexagons and triangles side by side).
ControlMesh cutCube(const std::vector<int>& cut) {
  ControlMesh m;
  const auto corner = [](int v) { return glm::dvec3(v & 1 ? 1.0 : -1.0, v & 2 ? 1.0 : -1.0, v & 4 ? 1.0 : -1.0); };
  std::map<std::pair<int, int>, int> index;  // (corner, neighbour it moved towards; itself if kept) -> vertex
  const auto vertex = [&](int c, int towards) {
    auto [it, fresh] = index.try_emplace({c, towards}, 0);
    if (fresh) {
      it->second = static_cast<int>(m.points.size());
      m.points.push_back(corner(c) + 0.3 * (corner(towards) - corner(c)));
    }
    return it->second;
  };
  std::map<int, std::map<int, int>> triangleEdges;  // cut corner -> directed edges of its new triangle
  for (auto f : {std::vector<int>{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}) {
    std::vector<int> face;
    for (size_t k = 0; k < 4; ++k) {
      const int c = f[k], prev = f[(k + 3) % 4], next = f[(k + 1) % 4];
      if (std::count(cut.begin(), cut.end(), c)) {
        const int a = vertex(c, prev), b = vertex(c, next);
        face.push_back(a);
        face.push_back(b);
        triangleEdges[c][b] = a;  // the triangle runs against the face
      } else {
        face.push_back(vertex(c, c));
      }
    }
    m.faceSizes.push_back(static_cast<int>(face.size()));
    m.faceVertices.insert(m.faceVertices.end(), face.begin(), face.end());
  }
  for (auto& [c, edges] : triangleEdges) {
    const int first = edges.begin()->first;
    m.faceSizes.push_back(3);
    for (int v = first, k = 0; k < 3; ++k, v = edges[v]) m.faceVertices.push_back(v);
  }
  return m;
}

// Issue 30: n-gons are split into sub-face tiles whose edge halves were matched to their neighbours at other
// points of the edge (4.8-32.2 degrees on a limit surface that is G1). Matched by the control mesh, every
// edge is found, both sides are evaluated at the same point, and the angle is rounding.
TEST(Continuity, ControlMeshEdgesOfNGonSubFacesAreMatchedPointForPoint) {
  for (const std::vector<int>& cut : {std::vector<int>{7}, {6, 7}, {0, 3, 5, 6}}) {
    const ControlMesh mesh = cutCube(cut);
    const SurfaceModel m = buildSubdivModel(mesh, SubdivScheme::Catmark);
    const std::vector<ContinuityRecord> records = analyzeContinuity(m);
    // Every edge of the cage bounds two faces: one record, or one per half where a side is an n-gon.
    size_t first = 0, expected = 0;
    std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
    for (size_t f = 0; f < mesh.faceSizes.size(); first += static_cast<size_t>(mesh.faceSizes[f++]))
      for (int k = 0; k < mesh.faceSizes[f]; ++k) {
        const int a = mesh.faceVertices[first + k], b = mesh.faceVertices[first + (k + 1) % mesh.faceSizes[f]];
        edgeFaces[std::minmax(a, b)].push_back(static_cast<int>(f));
      }
    for (const auto& [edge, faces] : edgeFaces) {
      ASSERT_EQ(faces.size(), 2u);
      expected += mesh.faceSizes[faces[0]] == 4 && mesh.faceSizes[faces[1]] == 4 ? 1 : 2;
    }
    SCOPED_TRACE(cut.size());
    ASSERT_EQ(records.size(), expected);
    for (const ContinuityRecord& r : records) {
      ASSERT_TRUE(r.sharedEdge);
      EXPECT_TRUE(r.sameOrientation);
      EXPECT_LT(r.measures[kG1Angle].value, 1e-6) << r.face << "-" << r.otherFace;
      for (const MeasureMaximum& mm : r.measures) {
        const glm::dvec3 here = m.faces[static_cast<size_t>(mm.where.face)].surface->evaluate(mm.where.u, mm.where.v).p;
        const glm::dvec3 there =
            m.faces[static_cast<size_t>(mm.whereOther.face)].surface->evaluate(mm.whereOther.u, mm.whereOther.v).p;
        EXPECT_LT(glm::length(here - there), 1e-9) << r.face << "-" << r.otherFace;
      }
    }
  }
}

}  // namespace
}  // namespace ab
