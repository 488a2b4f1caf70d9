// Automatic ranges: the weighted quantile against sorting (seeded random data), the auto range of a cone
// (singular apex) against the closed-form area distribution of its mean curvature, noise-floor flat ranges,
// sign-changing attributes, end caps (extend flags), the rule labels and `render -v`'s line.
#include "render_fixtures.h"

#include "render/auto_range.h"
#include "render/prepared_scene.h"
#include "render/visible_triangles.h"

#include "geometry/nurbs/nurbs_surface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace ab {
namespace {

// The smallest value whose cumulative weight (in sorted order) reaches q of the total: the definition
// weightedQuantile implements, by sorting.
double sortedQuantile(std::vector<WeightedValue> s, double q) {
  std::sort(s.begin(), s.end(), [](const WeightedValue& a, const WeightedValue& b) { return a.value < b.value; });
  double total = 0.0;
  for (const WeightedValue& x : s) total += x.weight;
  double cum = 0.0;
  for (const WeightedValue& x : s) {
    cum += x.weight;
    if (cum >= q * total) return x.value;
  }
  return s.back().value;
}

TEST(WeightedQuantile, MatchesSortingForRandomData) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    std::mt19937_64 rng(seed);
    const int n = 1 + static_cast<int>(rng() % 3000);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<WeightedValue> s(static_cast<std::size_t>(n));
    const bool ties = seed % 3 == 0;  // many equal values
    for (WeightedValue& x : s)
      x = {ties ? std::floor(unit(rng) * 7.0) : std::tan(3.0 * (unit(rng) - 0.5)), unit(rng) + 0.01};
    for (double q : {0.0, 0.02, 0.3, 0.5, 0.98, 1.0}) {
      std::vector<WeightedValue> work = s;
      ASSERT_EQ(weightedQuantile(work, q), sortedQuantile(s, q)) << "seed " << seed << " n " << n << " q " << q;
    }
  }
  std::vector<WeightedValue> none = {{std::nan(""), 1.0}, {1.0, 0.0}};
  EXPECT_TRUE(std::isnan(weightedQuantile(none, 0.5)));
}

TEST(WeightedQuantile, WeightsCountNotSamples) {
  // One heavy sample at 1 and 99 light ones at 100: the median is 1.
  std::vector<WeightedValue> s(99, {100.0, 1.0});
  s.push_back({1.0, 1000.0});
  EXPECT_EQ(weightedQuantile(s, 0.5), 1.0);
}

// A right circular cone (base radius R at z = 0, apex at height h, v = 1) as a rational NURBS of degree
// (2, 1). At the apex Su vanishes (degenerate normal) and |H| = cos(a) / (2 rho) grows without bound
// (rho the distance from the axis, a the half angle); K = 0 everywhere.
SurfaceModel cone(double R, double h) {
  const double w = 1.0 / std::sqrt(2.0);
  const double cx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1}, cy[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
  const double cw[9] = {1, w, 1, w, 1, w, 1, w, 1};
  std::vector<glm::dvec3> points;
  std::vector<double> weights;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 9; ++i) {
      const double rho = j == 0 ? R : 0.0;
      points.emplace_back(rho * cx[i], rho * cy[i], j == 0 ? 0.0 : h);
      weights.push_back(cw[i]);
    }
  SurfaceModel m;
  m.addFace(std::make_shared<NurbsSurface>(2, 1,
                                           std::vector<double>{0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1},
                                           std::vector<double>{0, 0, 1, 1}, 9, 2, points, weights));
  return m;
}

Scene sceneOf(const std::string& attributes) {
  return parseScene(R"({"surface": "cone.obj", "attributes": [)" + attributes + R"(], "image": {"legend": false}})",
                    "cone.scene.json");
}

TEST(AutoRange, ConeApexDoesNotDominateMeanCurvature) {
  const double R = 2.0, h = 3.0, cosA = h / std::hypot(R, h);
  // A fine tessellation, so that the triangles around the apex resolve the growth of |H| towards it.
  PrepareOptions fine;
  fine.tolerance = 2e-4;
  const PreparedScene p = prepareScene(sceneOf(R"({"name": "H", "ramp": "BuRd"}, {"name": "K"})"), cone(R, h), fine);
  const PreparedScene sequential = prepareScene(sceneOf(R"({"name": "H"})"), cone(R, h), fine);
  // Area below distance rho from the axis is (rho / R)^2 of the lateral area, so the fraction of the area
  // where |H| > x is (cos(a) / (2 x R))^2 and the area-weighted 98th percentile of |H| is
  // cos(a) / (2 R sqrt(0.02)).
  const double h98 = cosA / (2.0 * R * std::sqrt(0.02));
  auto areaBelow = [&](double x) { return x > 0.0 ? 1.0 - std::min(1.0, std::pow(cosA / (2.0 * x * R), 2)) : 0.0; };
  auto coverage = [&](double lo, double hi) {  // H has one sign on the cone: the range covers |H| in [a, b]
    const double a = lo < 0.0 && hi > 0.0 ? 0.0 : std::min(std::abs(lo), std::abs(hi));
    return areaBelow(std::max(std::abs(lo), std::abs(hi))) - areaBelow(a);
  };
  for (const ResolvedRange& r : {p.displays[0].range(), sequential.displays[0].range()}) {
    SCOPED_TRACE(rangeReport("H", r) + ", " + std::to_string(p.indices.size() / 3) + " triangles");
    EXPECT_EQ(r.rule, RangeRule::Auto);
    const double reach = std::max(std::abs(r.lo), std::abs(r.hi));
    EXPECT_LE(reach, 2.0 * h98);
    EXPECT_GE(reach, h98 / 2.0);
    EXPECT_GE(coverage(r.lo, r.hi), 0.9);
    EXPECT_TRUE(r.extendLow || r.extendHigh) << "the apex values lie beyond the range";
  }
  // The diverging ramp is symmetric about 0.
  EXPECT_NEAR(p.displays[0].range().lo, -p.displays[0].range().hi, 1e-12 * p.displays[0].range().hi);
  // K is round-off only: flat, reported as its value (0), no end caps.
  EXPECT_EQ(p.displays[1].range().rule, RangeRule::Flat);
  EXPECT_EQ(p.displays[1].range().flatValue, 0.0);
  EXPECT_FALSE(p.displays[1].range().extendLow || p.displays[1].range().extendHigh);
  EXPECT_EQ(rangeReport("K", p.displays[1].range()), "attribute K range [0, 0] (flat)");
  // minmax reaches beyond the auto range (towards the apex) and needs no end caps.
  const PreparedScene q = prepareScene(sceneOf(R"({"name": "H", "range": "minmax"})"), cone(R, h), fine);
  EXPECT_EQ(q.displays[0].range().rule, RangeRule::Minmax);
  EXPECT_GT(std::max(std::abs(q.displays[0].range().lo), std::abs(q.displays[0].range().hi)),
            std::abs(p.displays[0].range().hi));
  EXPECT_FALSE(q.displays[0].range().extendLow || q.displays[0].range().extendHigh);
}

TEST(AutoRange, SignChangingValuesAreSymmetricAboutZero) {
  // Torus K = cos(phi) / (r (R + r cos(phi))) in [-1/2, 1/4] changes sign: a sequential ramp gets a
  // symmetric auto range too, minmax keeps the exact extremes.
  auto torus = [](const std::string& attribute) {
    const Scene s =
        parseScene(R"({"surface": "torus.obj", "attributes": [)" + attribute + R"(], "image": {"legend": false}})",
                   test::examplePath("ranges.scene.json"));
    return prepareScene(s, test::sceneModel(s)).displays[0].range();
  };
  const ResolvedRange automatic = torus(R"({"name": "K"})"), minmax = torus(R"({"name": "K", "range": "minmax"})");
  EXPECT_EQ(automatic.lo, -automatic.hi);
  EXPECT_GT(automatic.hi, 0.3);
  EXPECT_LE(automatic.hi, 0.5);
  EXPECT_EQ(rangeRuleLabel(automatic), "auto 2-98%");
  EXPECT_NEAR(minmax.lo, -0.5, 1e-6);
  EXPECT_NEAR(minmax.hi, 0.25, 1e-6);
  EXPECT_EQ(rangeRuleLabel(minmax), "minmax");
}

TEST(AutoRange, ManualRangesReportValuesOutside) {
  const std::vector<WeightedValue> samples = {{-1.0, 1.0}, {0.0, 1.0}, {3.0, 1.0}};
  AttributeSpec spec;
  spec.name = "H";
  spec.range = {RangeKind::Explicit, -0.5, 5.0};
  const ResolvedRange r = resolveAttributeRange(spec, samples, 0.0, "x.json");
  EXPECT_EQ(r.rule, RangeRule::Manual);
  EXPECT_TRUE(r.extendLow);
  EXPECT_FALSE(r.extendHigh);
  EXPECT_EQ(rangeReport("H", r), "attribute H range [-0.5, 5] (manual)");
  spec.range = {RangeKind::Percentile, 1.0, 99.0};
  EXPECT_EQ(rangeRuleLabel(resolveAttributeRange(spec, samples, 0.0, "x.json")), "percentile 1-99%");
}

TEST(AutoRange, PlanarAreaDoesNotCollapseTheCurvatureRange) {
  // 97% of the area planar (H = round-off), 3% a fillet with H = 0.5: the auto range shows the fillet.
  std::vector<WeightedValue> samples;
  for (int i = 0; i < 97; ++i) samples.push_back({1e-15 * (i % 2 ? 1 : -1), 1.0});
  for (int i = 0; i < 3; ++i) samples.push_back({0.5, 1.0});
  AttributeSpec spec;
  spec.name = "H";
  spec.attribute = Attribute::H;
  spec.diverging = true;
  const ResolvedRange r = resolveAttributeRange(spec, samples, attributeNoiseFloor(Attribute::H, 10.0), "x.json");
  EXPECT_EQ(r.rule, RangeRule::Auto);
  EXPECT_EQ(r.lo, -0.5);
  EXPECT_EQ(r.hi, 0.5);
}

// Lengths near 0 (|Suv| of a tube: round-off around 0) have no magnitude to be relative to: they are flat when
// they spread over at most 1e-6 of the model size (|N|: 1e-6 L^2), and vary otherwise.
TEST(AutoRange, LengthsWithinTheModelSizeFloorAreFlat) {
  const double modelSize = 187.3;  // the offset tube's diagonal
  EXPECT_EQ(attributeFlatFloor(Attribute::Suv, modelSize), 1e-6 * modelSize);
  EXPECT_EQ(attributeFlatFloor(Attribute::N, modelSize), 1e-6 * modelSize * modelSize);
  EXPECT_EQ(attributeFlatFloor(Attribute::H, modelSize), attributeNoiseFloor(Attribute::H, modelSize));
  for (const Attribute a : {Attribute::Su, Attribute::Suv, Attribute::Svv, Attribute::N})
    for (const double spread : {1e-12, 1e-6 * modelSize * 0.9, 1e-3 * modelSize}) {
      std::vector<WeightedValue> samples;
      for (int i = 0; i < 200; ++i) samples.push_back({spread * (i % 7) / 6.0, 1.0});
      AttributeSpec spec;
      spec.name = std::string(attributeName(a));
      spec.attribute = a;
      const ResolvedRange r = resolveAttributeRange(spec, samples, attributeNoiseFloor(a, modelSize), "x.json",
                                                    attributeFlatFloor(a, modelSize));
      SCOPED_TRACE(spec.name + " spread " + std::to_string(spread));
      EXPECT_EQ(r.rule == RangeRule::Flat, spread <= attributeFlatFloor(a, modelSize));
    }
}

// Radii above 1e6 of the model size invert the round-off of a zero curvature (rmax of a bent sheet's straight
// direction: 3e15 to 7e16): they stay out of the span and take the top colour, so a cylinder's rmax is one colour,
// not a spread of noise; the finite radii keep their percentiles. Only the radii are treated so.
TEST(AutoRange, RadiiBeyondTheModelScaleAreInfinite) {
  const double modelSize = 2.9;
  EXPECT_EQ(attributeInfiniteAbove(shared::kAttrRmax, modelSize), 1e6 * modelSize);
  EXPECT_EQ(attributeInfiniteAbove(shared::kAttrRmin, modelSize), 1e6 * modelSize);
  EXPECT_EQ(attributeInfiniteAbove(shared::kAttrK, modelSize), std::numeric_limits<double>::infinity());
  EXPECT_EQ(attributeInfiniteAbove(shared::kAttrSu, modelSize), std::numeric_limits<double>::infinity());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<WeightedValue> noise, mixed;
  for (int i = 0; i < 400; ++i) {
    noise.push_back({3e15 + 7e16 * unit(rng), 1.0});
    mixed.push_back(i % 2 ? WeightedValue{1.2 + 4.7 * unit(rng), 1.0} : noise.back());
  }
  mixed.push_back({std::numeric_limits<double>::infinity(), 1.0});  // an exact zero curvature
  AttributeSpec spec;
  spec.name = spec.kind = "rmax";
  spec.code = shared::kAttrRmax;
  auto resolve = [&](const std::vector<WeightedValue>& samples, double infiniteAbove) {
    return resolveAttributeRange(spec, samples, 0.0, "x.json", attributeFlatFloor(shared::kAttrRmax, modelSize),
                                 infiniteAbove);
  };
  const ResolvedRange all = resolve(noise, attributeInfiniteAbove(shared::kAttrRmax, modelSize));
  EXPECT_EQ(all.rule, RangeRule::Flat);
  EXPECT_EQ(all.flatValue, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(all.extendHigh);
  EXPECT_LT(all.lo, all.hi);
  EXPECT_LE(all.hi, 3e15);  // every noise value above the span: one colour
  EXPECT_EQ(rangeReport("rmax", all), "attribute rmax range [inf, inf] (flat)");
  const ResolvedRange some = resolve(mixed, attributeInfiniteAbove(shared::kAttrRmax, modelSize));
  EXPECT_EQ(some.rule, RangeRule::Auto);
  EXPECT_GT(some.lo, 1.2);
  EXPECT_LT(some.hi, 5.9);
  EXPECT_TRUE(some.extendHigh);
  // Without the bound (the old behaviour, and every other attribute) the noise spreads the ramp to 1e16.
  EXPECT_GT(resolve(mixed, std::numeric_limits<double>::infinity()).hi, 1e15);
  // A plane's rmin: +inf at every sample (both curvatures exactly 0).
  const ResolvedRange plane =
      resolve(std::vector<WeightedValue>(10, {std::numeric_limits<double>::infinity(), 1.0}), 1e6 * modelSize);
  EXPECT_EQ(plane.flatValue, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(plane.extendHigh);
}

// Round-off of a constant attribute (|Su| = 93.6705 +- 5e-6 on an offset tube: 5e-8 relative) is flat for every
// attribute and rule that reads the data, at any scale; a spread of 1e-5 relative is not.
TEST(AutoRange, ConstantUpToRoundOffIsFlatForEveryAttribute) {
  std::mt19937_64 rng(26);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const Attribute a : {Attribute::Su, Attribute::Suv, Attribute::N, Attribute::H})
    for (const double scale : {1e-6, 1.0, 93.6705, 1e8})
      for (const double spread : {5e-8, 1e-5}) {
        std::vector<WeightedValue> samples;
        for (int i = 0; i < 500; ++i) samples.push_back({scale * (1.0 + spread * unit(rng)), 1.0 + unit(rng) * 0.5});
        for (const RangeKind kind : {RangeKind::Auto, RangeKind::Minmax}) {
          AttributeSpec spec;
          spec.name = std::string(attributeName(a));
          spec.attribute = a;
          spec.range.kind = kind;
          const ResolvedRange r = resolveAttributeRange(spec, samples, attributeNoiseFloor(a, 10.0), "x.json");
          SCOPED_TRACE(spec.name + " scale " + std::to_string(scale) + " spread " + std::to_string(spread));
          // H at 1e-6 spreads over less than its noise floor (1e-6 / L, L = 10): flat whatever its relative spread.
          const bool underFloor = 2.0 * spread * scale <= attributeNoiseFloor(a, 10.0);
          EXPECT_EQ(r.rule == RangeRule::Flat, spread < kRelativeNoise || underFloor);
          if (r.rule == RangeRule::Flat && !underFloor) {
            EXPECT_NEAR(r.flatValue, scale, 1e-6 * scale);
          }
        }
      }
}

// Visibility for range samples is per face: a face on the outside counts with every triangle, however small
// its triangles are against the ray grid's spacing; a face hidden inside the part counts with none.
TEST(VisibleTriangles, WholeFacesOnTheOutsideHiddenFacesOut) {
  std::vector<glm::dvec3> p;
  std::vector<std::uint32_t> tri;
  std::vector<std::int32_t> face;
  auto quad = [&](glm::dvec3 o, glm::dvec3 a, glm::dvec3 b, int n, int id) {  // n x n cells
    const std::uint32_t first = static_cast<std::uint32_t>(p.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        p.push_back(o + a * (double(i) / n) + b * (double(j) / n));
        face.push_back(id);
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::uint32_t k = first + static_cast<std::uint32_t>(i + j * (n + 1)),
                            w = static_cast<std::uint32_t>(n + 1);
        tri.insert(tri.end(), {k, k + 1, k + w + 1, k, k + w + 1, k + w});
      }
  };
  // A closed cube [-1, 1]^3 (faces 0-5), a square hidden inside it (face 6) and a finely meshed patch on
  // top (face 7: cells of 0.002, the rays are about 0.014 apart).
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      glm::dvec3 o(-1.0), a(0.0), b(0.0);
      o[axis] = side;
      a[(axis + 1) % 3] = 2.0;
      b[(axis + 2) % 3] = 2.0;
      quad(o, a, b, 2, static_cast<int>(face.empty() ? 0 : face.back() + 1));
    }
  quad({-0.25, -0.25, 0.0}, {0.5, 0, 0}, {0, 0.5, 0}, 2, 6);
  quad({-0.1, -0.1, 1.01}, {0.2, 0, 0}, {0, 0.2, 0}, 100, 7);
  const std::size_t nt = tri.size() / 3;
  const std::vector<std::uint8_t> byTriangle = visibleTriangles(p, tri, glm::dvec3(0.0), 1.8);
  const std::vector<std::uint8_t> byFace = visibleTriangles(p, tri, glm::dvec3(0.0), 1.8, &face);
  ASSERT_EQ(byFace.size(), nt);
  std::size_t fineHitByTriangle = 0, fine = 0;
  for (std::size_t t = 0; t < nt; ++t) {
    const int f = face[tri[3 * t]];
    EXPECT_EQ(byFace[t], f == 6 ? 0 : 1) << "face " << f;
    if (f == 7) ++fine, fineHitByTriangle += byTriangle[t];
  }
  // Triangle by triangle, most of the fine patch is missed between the rays (what made ranges depend on
  // the tessellation).
  EXPECT_LT(fineHitByTriangle, fine / 2);
}

}  // namespace
}  // namespace ab
