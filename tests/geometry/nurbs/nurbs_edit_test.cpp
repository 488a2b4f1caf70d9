// NURBS edits: knot insertion, removal and degree elevation are changes of basis (P and all partials up
// to order two stay at 1000 random points), a moved corner control point changes the surface exactly on
// the support of its basis function, knot moves and re-spacing follow their closed forms, and undo
// gives back the very bits.
#include "geometry/nurbs/nurbs_edit.h"
#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>

#include <cstring>
#include <iostream>
#include <stdexcept>

namespace ab {
namespace {

using test::makeRandomSurface;
using test::randomParameters;
using test::RandomSurfaceSpec;
using test::relativeError;

// Worst relative difference of P, Su, Sv, Suu, Suv, Svv between two surfaces at 1000 random points.
double worstDifference(const NurbsSurface& a, const NurbsSurface& b, std::uint64_t seed) {
  double worst = 0.0;
  for (auto [u, v] : randomParameters(a.domain(), 1000, seed)) {
    SurfaceSample x = a.evaluate(u, v), y = b.evaluate(u, v);
    for (auto [p, q] :
         {std::pair{x.p, y.p}, {x.su, y.su}, {x.sv, y.sv}, {x.suu, y.suu}, {x.suv, y.suv}, {x.svv, y.svv}})
      worst = std::max(worst, relativeError(q, p));
  }
  return worst;
}

bool sameBits(const NurbsSurface& a, const NurbsSurface& b) {
  auto same = [](const auto& x, const auto& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0;
  };
  return a.degreeU() == b.degreeU() && a.degreeV() == b.degreeV() && a.countU() == b.countU() &&
         a.countV() == b.countV() && same(a.knotsU(), b.knotsU()) && same(a.knotsV(), b.knotsV()) &&
         same(a.points(), b.points()) && same(a.homogeneousControlPoints(), b.homogeneousControlPoints());
}

TEST(NurbsEdit, KnotInsertionKeepsTheSurfaceAndAddsOneSpan) {
  double worst = 0.0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    RandomSurfaceSpec spec;
    spec.degreeU = 1 + static_cast<int>(seed % 4);
    spec.degreeV = 1 + static_cast<int>((seed / 4) % 4);
    spec.clamped = seed % 3 != 0;
    spec.rational = seed % 2 == 0;
    spec.domainStart = -0.5;
    spec.domainLength = 2.0;
    NurbsSurface s = makeRandomSurface(seed, spec);
    const ParamDirection dir = seed % 2 ? ParamDirection::U : ParamDirection::V;
    const ParamDomain d = s.domain();
    std::mt19937_64 rng(seed);
    const double value = dir == ParamDirection::U ? std::uniform_real_distribution<double>(d.u0, d.u1)(rng)
                                                  : std::uniform_real_distribution<double>(d.v0, d.v1)(rng);
    NurbsSurface t = withKnotInserted(s, dir, value);
    const bool u = dir == ParamDirection::U;
    EXPECT_EQ(u ? t.countU() : t.countV(), (u ? s.countU() : s.countV()) + 1);
    EXPECT_EQ(u ? t.spanBreaksU().size() : t.spanBreaksV().size(),
              (u ? s.spanBreaksU().size() : s.spanBreaksV().size()) + 1);
    EXPECT_EQ(t.isRational(), s.isRational());
    worst = std::max(worst, worstDifference(s, t, seed + 100));
  }
  std::cout << "[ worst    ] knot insertion, P..Svv relative = " << worst << "\n";
  EXPECT_LT(worst, 1e-12);
}

TEST(NurbsEdit, InsertingAnExistingKnotRaisesItsMultiplicityOnly) {
  NurbsSurface s = makeRandomSurface(7, {.degreeU = 3, .degreeV = 2, .countU = 6, .countV = 5, .maxMultiplicity = 1});
  const double k = s.knotsU()[4];
  NurbsSurface t = withKnotInserted(s, ParamDirection::U, k, 2);
  EXPECT_EQ(t.spanBreaksU().size(), s.spanBreaksU().size());
  EXPECT_EQ(std::count(t.knotsU().begin(), t.knotsU().end(), k), 3);
  EXPECT_LT(worstDifference(s, t, 3), 1e-12);
  EXPECT_THROW(withKnotInserted(t, ParamDirection::U, k), std::invalid_argument);  // multiplicity 4 > 3
  EXPECT_THROW(withKnotInserted(s, ParamDirection::V, s.domain().v1), std::invalid_argument);
  EXPECT_THROW(withKnotInserted(s, ParamDirection::V, s.domain().v0 - 1.0), std::invalid_argument);
}

TEST(NurbsEdit, KnotRemovalUndoesInsertionAndRefusesShapeChanges) {
  double worst = 0.0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    RandomSurfaceSpec spec;
    spec.degreeU = 2 + static_cast<int>(seed % 3);
    spec.degreeV = 2;
    spec.maxMultiplicity = 1;
    NurbsSurface s = makeRandomSurface(seed, spec);
    const double value = s.domain().u0 + 0.37 * (s.domain().u1 - s.domain().u0);
    NurbsSurface t = withKnotInserted(s, ParamDirection::U, value);
    auto back = withKnotRemoved(t, ParamDirection::U, value, 1e-9);
    ASSERT_TRUE(back.has_value()) << "seed " << seed;
    EXPECT_EQ(back->knotsU(), s.knotsU());
    for (size_t k = 0; k < s.points().size(); ++k)
      worst = std::max(worst, relativeError(back->points()[k], s.points()[k]));
    // A knot of a random surface carries a real discontinuity of the p-th derivative: not removable.
    const std::vector<double> breaks = s.spanBreaksU();
    if (breaks.size() > 2) {
      EXPECT_FALSE(withKnotRemoved(s, ParamDirection::U, breaks[1], 1e-6).has_value());
    }
  }
  std::cout << "[ worst    ] insert + remove, control points relative = " << worst << "\n";
  EXPECT_LT(worst, 1e-12);
}

TEST(NurbsEdit, DegreeElevationKeepsTheSurface) {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    RandomSurfaceSpec spec;
    spec.degreeU = 1 + static_cast<int>(seed % 4);
    spec.degreeV = 2;
    NurbsSurface s = makeRandomSurface(seed, spec);
    NurbsSurface t = withDegreeElevated(s, ParamDirection::U);
    EXPECT_EQ(t.degreeU(), s.degreeU() + 1);
    auto ms = knotMultiplicities(s.knotsU()), mt = knotMultiplicities(t.knotsU());
    ASSERT_EQ(ms.size(), mt.size());
    for (size_t k = 0; k < ms.size(); ++k) {
      EXPECT_EQ(mt[k].value, ms[k].value);
      EXPECT_EQ(mt[k].multiplicity, ms[k].multiplicity + 1);
    }
    EXPECT_LT(worstDifference(s, t, seed), 1e-10) << "seed " << seed;
  }
}

// The paper's planar bicubic "polygon" surface: a 7 x 7 net on a rectangular grid (uneven spacing) in
// z = 0, so S = (x(u), y(v), 0) and Suv = 0. Lifting the corner points (0,0) and (6,6) adds
// dz N_0(u) N_0(v) + dz N_6(u) N_6(v) in z, so Suv is non-zero exactly on the supports
// [u_0, u_4) x [v_0, v_4) and [u_6, u_10) x [v_6, v_10) and stays zero everywhere else.
TEST(NurbsEdit, MovedCornersMakeSuvAppearOnlyOnTheirSupport) {
  const std::vector<double> knots = {0, 0, 0, 0, 0.2, 0.45, 0.6, 1, 1, 1, 1};
  const std::vector<double> xs = {0, 0.5, 1.5, 2, 3.5, 4, 5}, ys = {0, 1, 1.5, 2.5, 3, 4.5, 5};
  std::vector<glm::dvec3> net;
  for (double y : ys)
    for (double x : xs) net.emplace_back(x, y, 0.0);
  NurbsSurface polygon(3, 3, knots, knots, 7, 7, net);
  NurbsSurface edited =
      withControlPointsMoved(withControlPointsMoved(polygon, {{0, 0}}, {0, 0, 1.0}), {{6, 6}}, {0, 0, -0.5});
  int inside = 0, outside = 0;
  for (auto [u, v] : randomParameters(polygon.domain(), 1000, 5)) {
    EXPECT_LT(glm::length(polygon.evaluate(u, v).suv), 1e-12);
    const double suv = glm::length(edited.evaluate(u, v).suv);
    const bool inFirst = u < knots[4] && v<knots[4], inLast = u> knots[6] && v > knots[6];
    if (inFirst || inLast) {
      ++inside;
      EXPECT_GT(suv, 1e-6) << u << "," << v;
    } else {
      ++outside;
      EXPECT_LT(suv, 1e-12) << u << "," << v;
    }
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(outside, 500);
  // Near the corners the closed form: Suv = dz N_0'(u) N_0'(v) = 1 * (-3/0.2) * (-3/0.2) at (0,0).
  EXPECT_NEAR(edited.evaluate(0.0, 0.0).suv.z, 225.0, 1e-9);
  EXPECT_NEAR(edited.evaluate(1.0, 1.0).suv.z, -0.5 * (3 / 0.4) * (3 / 0.4), 1e-9);
}

TEST(NurbsEdit, WeightAndPointEditsCheckTheirInput) {
  NurbsSurface s = makeRandomSurface(3, {.degreeU = 2, .degreeV = 3, .countU = 4, .countV = 5});
  NurbsSurface w = withWeight(s, 1, 2, 3.5);
  EXPECT_EQ(w.weight(1, 2), 3.5);
  EXPECT_EQ(w.point(1, 2), s.point(1, 2));
  NurbsSurface p = withControlPoint(s, 3, 4, {1, 2, 3});
  EXPECT_EQ(p.point(3, 4), glm::dvec3(1, 2, 3));
  EXPECT_EQ(p.weight(3, 4), s.weight(3, 4));
  EXPECT_THROW(withWeight(s, 0, 0, 0.0), std::invalid_argument);
  EXPECT_THROW(withWeight(s, 0, 0, -1.0), std::invalid_argument);
  EXPECT_THROW(withWeight(s, 4, 0, 1.0), std::invalid_argument);
  EXPECT_THROW(withControlPointsMoved(s, {{0, 5}}, {1, 0, 0}), std::invalid_argument);
  EXPECT_THROW(withControlPointsMoved(s, {{-1, 0}}, {1, 0, 0}), std::invalid_argument);
}

TEST(NurbsEdit, KnotMoveKeepsOrderAndMultiplicity) {
  NurbsSurface s(2, 1, {0, 0, 0, 1, 1, 2, 3, 3, 3}, {0, 0, 1, 1}, 6, 2, std::vector<glm::dvec3>(12, glm::dvec3(0.0)));
  NurbsSurface t = withKnotMoved(s, ParamDirection::U, 1.0, 1.5);
  EXPECT_EQ(t.knotsU(), (std::vector<double>{0, 0, 0, 1.5, 1.5, 2, 3, 3, 3}));
  EXPECT_THROW(withKnotMoved(s, ParamDirection::U, 1.0, 2.0), std::invalid_argument);  // would reach 2
  EXPECT_THROW(withKnotMoved(s, ParamDirection::U, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(withKnotMoved(s, ParamDirection::U, 0.5, 0.6), std::invalid_argument);  // not a knot
}

TEST(NurbsEdit, KnotSpacingsFollowTheirDefinitions) {
  // Degree 2 in u, 4 points per row at x = 0, 1, 3, 6: chords 1, 2, 3 give parameters 0, 1/6, 1/2, 1 and
  // the averaged interior knot (1/6 + 1/2) / 2 = 1/3, scaled to the domain [0, 2].
  std::vector<glm::dvec3> net;
  for (double y : {0.0, 1.0})
    for (double x : {0.0, 1.0, 3.0, 6.0}) net.emplace_back(x, y, 0.0);
  NurbsSurface s(2, 1, {0, 0, 0, 1.5, 2, 2, 2}, {0, 0, 1, 1}, 4, 2, net);
  EXPECT_EQ(withKnotSpacing(s, ParamDirection::U, KnotSpacing::ChordLength).knotsU(),
            (std::vector<double>{0, 0, 0, 2.0 / 3.0, 2, 2, 2}));
  EXPECT_EQ(withKnotSpacing(s, ParamDirection::U, KnotSpacing::ClampedUniform).knotsU(),
            (std::vector<double>{0, 0, 0, 1, 2, 2, 2}));
  NurbsSurface uniform = withKnotSpacing(s, ParamDirection::U, KnotSpacing::Uniform);
  EXPECT_EQ(uniform.knotsU(), (std::vector<double>{-2, -1, 0, 1, 2, 3, 4}));
  EXPECT_EQ(uniform.domain().u0, 0.0);
  EXPECT_EQ(uniform.domain().u1, 2.0);
}

TEST(NurbsEdit, UndoRestoresTheSurfaceBitwise) {
  NurbsSurface s = makeRandomSurface(11, {.degreeU = 3, .degreeV = 3, .countU = 6, .countV = 6});
  EditHistory h(s);
  h.apply(MovePointsEdit{{{1, 2}, {1, 3}}, {0.1, -0.2, 0.3}});
  h.apply(SetWeightEdit{2, 2, 1.7});
  h.apply(InsertKnotEdit{ParamDirection::V, 0.55});
  h.apply(KnotSpacingEdit{ParamDirection::U, KnotSpacing::ChordLength});
  const NurbsSurface last = h.current();
  EXPECT_FALSE(sameBits(last, s));
  EXPECT_THROW(h.apply(SetWeightEdit{0, 0, -1.0}), std::invalid_argument);
  EXPECT_TRUE(sameBits(h.current(), last));  // a failed edit changes nothing
  while (h.undo()) {
  }
  EXPECT_TRUE(sameBits(h.current(), s));
  while (h.redo()) {
  }
  EXPECT_TRUE(sameBits(h.current(), last));
  h.undo();
  h.apply(ElevateDegreeEdit{ParamDirection::V});
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(h.current().degreeV(), 4);
}

}  // namespace
}  // namespace ab
