// The batch evaluator against the reference path: for seeded random surfaces of many degree pairs
// (specialised and generic kernels), rational or not, clamped or not, with repeated knots, every field of
// every point must equal NurbsSurface::evaluate + computeAttributes bit for bit (NaN where the reference
// is NaN), for scattered points and grids, on one and two threads. Points on knots, at the domain ends and
// at the poles of the sphere (undefined normals) are included on purpose.
#include "geometry/nurbs_batch.h"
#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

namespace ab {
namespace {

using test::makeRandomSurface;
using test::RandomSurfaceSpec;

bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) || (std::isnan(a) && std::isnan(b));
}

// The reference values of one point in BatchField order.
std::array<double, kBatchFieldCount> referenceFields(const NurbsSurface& s, double u, double v) {
  const SurfaceSample x = s.evaluate(u, v);
  const GeometricAttributes a = computeAttributes(x);
  return {x.p.x,   x.p.y,   x.p.z,   x.su.x,  x.su.y,  x.su.z,  x.sv.x,  x.sv.y,     x.sv.z,     x.suu.x,    x.suu.y,
          x.suu.z, x.suv.x, x.suv.y, x.suv.z, x.svv.x, x.svv.y, x.svv.z, a.normal.x, a.normal.y, a.normal.z, a.su,
          a.sv,    a.suv,   a.suu,   a.svv,   a.n,     a.K,     a.H,     a.k1,       a.k2};
}

// Counts mismatching points and reports the first few.
int compareWithReference(const NurbsSurface& s, const std::vector<double>& u, const std::vector<double>& v,
                         const AttributeBatch& out, const std::string& what) {
  int bad = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto ref = referenceFields(s, u[i], v[i]);
    for (int f = 0; f < kBatchFieldCount; ++f) {
      const double got = out.value(static_cast<BatchField>(f), i);
      if (sameBits(got, ref[f])) continue;
      if (++bad <= 5)
        ADD_FAILURE() << what << ": point " << i << " (u=" << u[i] << ", v=" << v[i] << ") field " << f << ": batch "
                      << got << " vs reference " << ref[f];
      break;
    }
  }
  return bad;
}

// Parameters that stress the span lookup: random ones plus every knot inside the domain, the domain
// ends, and values one ulp either side of each knot.
std::vector<double> stressParameters(const std::vector<double>& knots, double lo, double hi, int randomCount,
                                     std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pick(lo, hi);
  std::vector<double> t;
  for (int k = 0; k < randomCount; ++k) t.push_back(pick(rng));
  for (double k : knots)
    if (k >= lo && k <= hi)
      for (double x : {k, std::nextafter(k, lo), std::nextafter(k, hi)})
        if (x >= lo && x <= hi) t.push_back(x);
  std::shuffle(t.begin(), t.end(), rng);
  return t;
}

// Every kernel build (those the CPU lacks fall back to a narrower one, which is then tested twice).
constexpr BatchIsa kIsas[] = {BatchIsa::Baseline, BatchIsa::Avx2, BatchIsa::Avx512};

struct Case {
  int p, q;
  bool rational, clamped;
};
const Case kCases[] = {
    {1, 1, false, true}, {1, 3, true, true},   {2, 2, true, false}, {2, 3, true, true}, {3, 1, true, true},
    {3, 3, true, true},  {3, 3, false, false}, {4, 4, true, true},  {5, 5, true, true}, {5, 2, true, false},
    {6, 3, true, true},  {7, 7, true, false},  {10, 1, true, true},
};

NurbsSurface caseSurface(const Case& c, std::uint64_t seed) {
  RandomSurfaceSpec spec;
  spec.degreeU = c.p;
  spec.degreeV = c.q;
  spec.rational = c.rational;
  spec.clamped = c.clamped;
  spec.domainStart = seed % 2 ? -1.75 : 0.0;
  spec.domainLength = seed % 3 ? 1.0 : 13.5;
  return makeRandomSurface(seed, spec);
}

TEST(NurbsBatch, ScatteredPointsMatchReferenceBitForBit) {
  for (const Case& c : kCases)
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const NurbsSurface s = caseSurface(c, seed * 101 + c.p * 11 + c.q);
      const ParamDomain d = s.domain();
      std::mt19937_64 rng(seed);
      std::vector<double> u = stressParameters(s.knotsU(), d.u0, d.u1, 150, rng);
      std::vector<double> v = stressParameters(s.knotsV(), d.v0, d.v1, 150, rng);
      const std::size_t n = std::min(u.size(), v.size());
      u.resize(n);
      v.resize(n);
      for (BatchIsa isa : kIsas) {
        const NurbsBatchEvaluator e(s, isa);
        EXPECT_EQ(e.specialised(), (c.p <= 3 && c.q <= 3) || (c.p == c.q && c.p <= 5));
        for (int threads : {1, 2}) {
          // Offset output and a batch size that is not a multiple of the chunk size.
          AttributeBatch out(n + 3);
          e.evaluate(u, v, out, 3, threads);
          AttributeBatch shifted(n);
          for (int f = 0; f < kBatchFieldCount; ++f)
            std::copy_n(out.field(static_cast<BatchField>(f)) + 3, n, shifted.field(static_cast<BatchField>(f)));
          const std::string what = "degree " + std::to_string(c.p) + "x" + std::to_string(c.q) + " seed " +
                                   std::to_string(seed) + " threads " + std::to_string(threads) + " " +
                                   batchIsaName(e.isa());
          EXPECT_EQ(compareWithReference(s, u, v, shifted, what), 0) << what;
        }
      }
    }
}

TEST(NurbsBatch, LargeBatchesSplitAcrossThreadsMatchReference) {
  // Threads take blocks of 1024 points: 5000 points keep two and three threads busy, with a short
  // last block and an offset output.
  const NurbsSurface s = caseSurface({3, 3, true, true}, 99);
  std::vector<double> u, v;
  for (const auto& [a, b] : test::randomParameters(s.domain(), 5000, 8)) {
    u.push_back(a);
    v.push_back(b);
  }
  for (int threads : {2, 3}) {
    AttributeBatch out(u.size() + 1);
    NurbsBatchEvaluator(s).evaluate(u, v, out, 1, threads);
    AttributeBatch shifted(u.size());
    for (int f = 0; f < kBatchFieldCount; ++f)
      std::copy_n(out.field(static_cast<BatchField>(f)) + 1, u.size(), shifted.field(static_cast<BatchField>(f)));
    EXPECT_EQ(compareWithReference(s, u, v, shifted, "threads " + std::to_string(threads)), 0);
  }
}

TEST(NurbsBatch, LargeGridOnTwoThreadsMatchesReference) {
  // A grid of 5 x 4 tiles (some partial) shared by two threads, into a batch larger than the caches;
  // a sample of every 37th point is compared.
  const NurbsSurface s = caseSurface({2, 3, true, false}, 5);
  const ParamDomain d = s.domain();
  std::vector<double> us, vs;
  for (int i = 0; i < 300; ++i) us.push_back(d.u0 + (d.u1 - d.u0) * i / 299);
  for (int j = 0; j < 250; ++j) vs.push_back(d.v0 + (d.v1 - d.v0) * j / 249);
  AttributeBatch out(us.size() * vs.size());  // 75000 points x 248 bytes
  NurbsBatchEvaluator(s).evaluateGrid(us, vs, out, 0, 2);
  std::vector<double> u, v;
  AttributeBatch sample(0);
  std::vector<std::size_t> picked;
  for (std::size_t k = 0; k < out.size(); k += 37) picked.push_back(k);
  sample.resize(picked.size());
  for (std::size_t k = 0; k < picked.size(); ++k) {
    u.push_back(us[picked[k] % us.size()]);
    v.push_back(vs[picked[k] / us.size()]);
    for (int f = 0; f < kBatchFieldCount; ++f)
      sample.field(static_cast<BatchField>(f))[k] = out.value(static_cast<BatchField>(f), picked[k]);
  }
  EXPECT_EQ(compareWithReference(s, u, v, sample, "large grid"), 0);
}

TEST(NurbsBatch, GridMatchesReferenceBitForBit) {
  for (const Case& c : kCases) {
    const NurbsSurface s = caseSurface(c, 77 + c.p + 13 * c.q);
    const ParamDomain d = s.domain();
    std::mt19937_64 rng(c.p * 100 + c.q);
    // Unsorted stress values along u, a regular grid (with the ends) along v; sizes not multiples of 64.
    const std::vector<double> us = stressParameters(s.knotsU(), d.u0, d.u1, 61, rng);
    std::vector<double> vs;
    for (int j = 0; j <= 70; ++j) vs.push_back(d.v0 + (d.v1 - d.v0) * j / 70);
    std::vector<double> u, v;
    for (double y : vs)
      for (double x : us) {
        u.push_back(x);
        v.push_back(y);
      }
    for (BatchIsa isa : kIsas)
      for (int threads : {1, 2}) {
        const NurbsBatchEvaluator e(s, isa);
        AttributeBatch out(u.size());
        e.evaluateGrid(us, vs, out, 0, threads);
        const std::string what = "grid degree " + std::to_string(c.p) + "x" + std::to_string(c.q) + " threads " +
                                 std::to_string(threads) + " " + batchIsaName(e.isa());
        EXPECT_EQ(compareWithReference(s, u, v, out, what), 0) << what;
      }
  }
}

TEST(NurbsBatch, ClusteredKnotsStillFindTheReferenceSpan) {
  // Spans 1e-9 wide next to spans of 0.5 overflow the span table's bucket cap, so lookups walk several
  // spans; a knot of multiplicity 2 and values on and next to every knot are included.
  const std::vector<double> ku = {0, 0, 0, 1e-9, 2e-9, 3e-9, 3e-9, 0.5, 1, 1, 1};  // degree 2, 8 points
  const std::vector<double> kv = {0, 0, 0.25, 0.5, 0.75, 1, 1};                    // degree 1, 5 points
  std::vector<glm::dvec3> points;
  std::vector<double> weights;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> h(-0.2, 0.2), w(0.5, 2.0);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 8; ++i) {
      points.emplace_back(i, j, h(rng));
      weights.push_back(w(rng));
    }
  const NurbsSurface s(2, 1, ku, kv, 8, 5, points, weights);
  std::mt19937_64 pick(4);
  std::vector<double> u = stressParameters(ku, 0.0, 1.0, 200, pick), v = stressParameters(kv, 0.0, 1.0, 200, pick);
  std::uniform_real_distribution<double> tiny(0.0, 4e-9);
  for (int k = 0; k < 50; ++k) u.insert(u.begin(), tiny(pick));
  u.resize(std::min(u.size(), v.size()));
  v.resize(u.size());
  AttributeBatch out(u.size());
  evaluateNurbsBatch(s, u, v, out);
  EXPECT_EQ(compareWithReference(s, u, v, out, "clustered knots"), 0);
}

TEST(NurbsBatch, UndefinedNormalsAreNaNLikeTheReference) {
  // The sphere's poles (v = 0 and v = 1) have Su = 0: normal and curvatures NaN, lengths still defined.
  const NurbsSurface s = test::makeUnitSphere();
  const ParamDomain d = s.domain();
  std::vector<double> us, vs = {d.v0, 0.25 * (d.v0 + d.v1), d.v1};
  for (int i = 0; i <= 16; ++i) us.push_back(d.u0 + (d.u1 - d.u0) * i / 16);
  AttributeBatch grid(us.size() * vs.size());
  evaluateNurbsGrid(s, us, vs, grid);
  std::vector<double> u, v;
  for (double y : vs)
    for (double x : us) {
      u.push_back(x);
      v.push_back(y);
    }
  AttributeBatch scattered(u.size());
  evaluateNurbsBatch(s, u, v, scattered, 2);
  EXPECT_EQ(compareWithReference(s, u, v, grid, "sphere grid"), 0);
  EXPECT_EQ(compareWithReference(s, u, v, scattered, "sphere scattered"), 0);
  EXPECT_TRUE(std::isnan(grid.value(BatchField::K, 0)));
  EXPECT_TRUE(std::isnan(grid.value(BatchField::NormalZ, u.size() - 1)));
  EXPECT_FALSE(std::isnan(grid.value(BatchField::LenSv, 0)));
  // At the equator-ish middle row the unit sphere's curvatures are those of the closed form, K = 1.
  EXPECT_NEAR(grid.value(BatchField::K, us.size() + 3), 1.0, 1e-12);
}

TEST(NurbsBatch, PerPointAccessorsRoundTrip) {
  const NurbsSurface s = makeRandomSurface(5, RandomSurfaceSpec{});
  const std::vector<double> u = {0.1, 0.9}, v = {0.4, 0.2};
  AttributeBatch out(2);
  evaluateNurbsBatch(s, u, v, out);
  const SurfaceSample ref = s.evaluate(0.9, 0.2), got = out.sample(1);
  EXPECT_EQ(got.suv, ref.suv);
  EXPECT_EQ(got.svv, ref.svv);
  const GeometricAttributes a = out.attributes(1), b = computeAttributes(ref);
  EXPECT_EQ(a.normal, b.normal);
  EXPECT_EQ(a.k2, b.k2);
  EXPECT_EQ(a.n, b.n);
}

}  // namespace
}  // namespace ab
