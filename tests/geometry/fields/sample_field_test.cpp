// SampleField (Shepard IDW): exact at the samples, bounded by their range, and equal to the brute-force
// O(N) interpolant when k = all (and a kd-tree k-nearest search equal to a brute-force k-nearest one).
#include "geometry/fields/sample_field.h"

#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

namespace ab {
namespace {

std::vector<SurfaceDatum> randomSamples(const Surface& s, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> value(-5.0, 20.0);
  std::vector<SurfaceDatum> out;
  for (auto [u, v] : test::randomParameters(s.domain(), n, seed))
    out.push_back({{0, u, v}, s.evaluate(u, v).p, value(rng)});
  return out;
}

TEST(SampleField, ExactAtSamplesAndBounded) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const NurbsSurface s = test::makeRandomSurface(seed, {});
    for (IdwSpace space : {IdwSpace::Space, IdwSpace::Parameter}) {
      const auto samples = randomSamples(s, 50 + static_cast<int>(seed) * 20, seed);
      const SampleField field(samples, {2.0, 0, space});
      for (const SurfaceDatum& d : samples) EXPECT_EQ(field.evaluate(d.location, d.point), d.value);
      for (auto [u, v] : test::randomParameters(s.domain(), 200, seed + 100)) {
        const double f = field.evaluate({0, u, v}, s.evaluate(u, v).p);
        EXPECT_GE(f, field.minimum());
        EXPECT_LE(f, field.maximum());
      }
    }
  }
}

TEST(SampleField, EqualsBruteForceWhenKIsAll) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const NurbsSurface s = test::makeRandomSurface(seed, {});
    const auto samples = randomSamples(s, 200, seed);
    for (double power : {1.0, 2.0, 3.5}) {
      const IdwOptions opt{power, 0, IdwSpace::Space};
      const SampleField field(samples, opt);
      ASSERT_EQ(field.neighbours(), 200);  // fewer than 256: all
      for (auto [u, v] : test::randomParameters(s.domain(), 100, seed + 7)) {
        const glm::dvec3 p = s.evaluate(u, v).p;
        const double ref = shepardBruteForce(samples, {0, u, v}, p, opt);
        EXPECT_NEAR(field.evaluate({0, u, v}, p), ref, 1e-12 * std::max(1.0, std::abs(ref)));
      }
    }
  }
}

TEST(SampleField, KNearestMatchesBruteForceNearestSet) {
  const NurbsSurface s = test::makeRandomSurface(3, {});
  const auto samples = randomSamples(s, 1000, 3);
  const SampleField field(samples, {});
  ASSERT_EQ(field.neighbours(), 32);  // 256 or more: 32
  for (auto [u, v] : test::randomParameters(s.domain(), 50, 11)) {
    const glm::dvec3 p = s.evaluate(u, v).p;
    std::vector<SurfaceDatum> nearest = samples;
    std::sort(nearest.begin(), nearest.end(), [&](const SurfaceDatum& a, const SurfaceDatum& b) {
      return glm::length(a.point - p) < glm::length(b.point - p);
    });
    nearest.resize(32);
    const double ref = shepardBruteForce(nearest, {0, u, v}, p, {});
    EXPECT_NEAR(field.evaluate({0, u, v}, p), ref, 1e-12 * std::max(1.0, std::abs(ref)));
  }
}

// The brute-force Shepard sum over the k samples nearest to p.
double bruteForceNearest(std::vector<SurfaceDatum> samples, const glm::dvec3& p, std::size_t k) {
  std::sort(samples.begin(), samples.end(), [&](const SurfaceDatum& a, const SurfaceDatum& b) {
    return glm::length(a.point - p) < glm::length(b.point - p);
  });
  samples.resize(k);
  return shepardBruteForce(samples, {0, 0.0, 0.0}, p, {});
}

// evaluate() starts each search from the bound the thread's previous query leaves (its k-th distance plus
// the step): along a dense walk like a tessellation's rows, and when queries alternate between two fields
// (the bound of one is wrong for the other, also for a new field at a freed field's address), the result
// stays the brute-force k nearest.
TEST(SampleField, SearchBoundFromThePreviousQueryKeepsTheKNearest) {
  const NurbsSurface s = test::makeRandomSurface(5, {});
  const ParamDomain d = s.domain();
  const auto a = randomSamples(s, 2000, 5), b = randomSamples(s, 700, 6);
  const SampleField fa(a, {}), fb(b, {2.0, 40, IdwSpace::Space});
  for (int j = 0; j <= 10; ++j)
    for (int i = 0; i <= 200; ++i) {
      const double u = d.u0 + (d.u1 - d.u0) * i / 200.0, v = d.v0 + (d.v1 - d.v0) * j / 10.0;
      const glm::dvec3 p = s.evaluate(u, v).p;
      const double ra = bruteForceNearest(a, p, 32);
      ASSERT_NEAR(fa.evaluate({0, u, v}, p), ra, 1e-12 * std::max(1.0, std::abs(ra))) << i << " " << j;
      if (i % 17 == 0) {
        const double rb = bruteForceNearest(b, p, 40);
        ASSERT_NEAR(fb.evaluate({0, u, v}, p), rb, 1e-12 * std::max(1.0, std::abs(rb))) << i << " " << j;
      }
    }
  // A dense field's last query leaves a small bound; a sparse field built in its place (the allocator
  // hands out the freed tree's address again) must not take it for its own.
  std::optional<SampleField> field;
  for (std::uint64_t seed = 7; seed < 12; ++seed) {
    const auto c = randomSamples(s, seed % 2 ? 3000 : 300, seed);
    field.reset();
    field.emplace(c, IdwOptions{2.0, 32, IdwSpace::Space});
    const double u = 0.5 * (d.u0 + d.u1), v = 0.5 * (d.v0 + d.v1);  // the same point every time
    const glm::dvec3 p = s.evaluate(u, v).p;
    const double r = bruteForceNearest(c, p, 32);
    ASSERT_NEAR(field->evaluate({0, u, v}, p), r, 1e-12 * std::max(1.0, std::abs(r))) << seed;
  }
}

TEST(SampleField, ParameterSpaceUsesOnlyTheFacesSamples) {
  std::vector<SurfaceDatum> samples = {{{0, 0.1, 0.1}, {0, 0, 0}, 1.0}, {{1, 0.1, 0.1}, {0, 0, 0}, 5.0}};
  const SampleField field(samples, {2.0, 0, IdwSpace::Parameter});
  EXPECT_EQ(field.evaluate({0, 0.9, 0.9}, {}), 1.0);
  EXPECT_EQ(field.evaluate({1, 0.9, 0.9}, {}), 5.0);
  EXPECT_TRUE(std::isnan(field.evaluate({2, 0.5, 0.5}, {})));
}

TEST(SampleField, RejectsEmptyAndBadPower) {
  EXPECT_THROW(SampleField({}, {}), std::invalid_argument);
  EXPECT_THROW(SampleField({{{0, 0, 0}, {0, 0, 0}, 1.0}}, {0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace ab
