// The batch evaluator against the reference path: for seeded random surfaces of many degree pairs
// (specialised and generic kernels), rational or not, clamped or not, with repeated knots, every field of
// every point must agree with NurbsSurface::evaluate + computeAttributes to 1e-14 relative (NaN where the
// reference is NaN), for scattered points and grids, on one and two threads, in every kernel build. The
// kernels contract into FMA and multiply by reciprocals, so bits may differ; "relative" is defined at
// fieldScale below. Points on knots, at the domain ends and at the poles of the sphere (undefined
// normals) are included on purpose, and ComparisonCatchesASmallError shows the comparison has teeth.
#include "geometry/nurbs/nurbs_batch.h"
#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <iostream>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

namespace ab {
namespace {

using test::makeRandomSurface;
using test::RandomSurfaceSpec;

// The contract: every field agrees with the scalar reference to 1e-14 relative (the kernels may contract
// into FMA, multiply by reciprocals and sum in another order, so the bits may differ).
constexpr double kRelativeTolerance = 1e-14;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The reference values of one point in BatchField order.
std::array<double, kBatchFieldCount> referenceFields(const NurbsSurface& s, double u, double v) {
  const SurfaceSample x = s.evaluate(u, v);
  const GeometricAttributes a = computeAttributes(x);
  return {x.p.x,   x.p.y,   x.p.z,   x.su.x,  x.su.y,  x.su.z,  x.sv.x,  x.sv.y,     x.sv.z,     x.suu.x,    x.suu.y,
          x.suu.z, x.suv.x, x.suv.y, x.suv.z, x.svv.x, x.svv.y, x.svv.z, a.normal.x, a.normal.y, a.normal.z, a.su,
          a.sv,    a.suv,   a.suu,   a.svv,   a.n,     a.K,     a.H,     a.k1,       a.k2};
}

// The size of what each value of the reference at (u, v) is summed from, which is what "relative" is
// measured against: m[a][b] bounds the terms of d^(a+b)S / du^a dv^b, from the homogeneous sums
// sum |N_k^(a)(u)| |N_l^(b)(v)| |Pw_kl| through the rational quotient rule. A value that cancels to
// about zero (Svv of a bilinear patch, a component near zero) is held to the size of what cancelled,
// not to its own.
struct TermMagnitudes {
  double m[3][3] = {};
};

TermMagnitudes termMagnitudes(const NurbsSurface& s, double u, double v) {
  const int p = s.degreeU(), q = s.degreeV();
  const int su = findKnotSpan(s.knotsU(), p, s.countU() - 1, u), sv = findKnotSpan(s.knotsV(), q, s.countV() - 1, v);
  double nu[3][kMaxNurbsDegree + 1] = {}, nv[3][kMaxNurbsDegree + 1] = {};
  basisFunctionDerivatives(s.knotsU(), su, p, u, std::min(p, 2), nu);
  basisFunctionDerivatives(s.knotsV(), sv, q, v, std::min(q, 2), nv);
  double hom[3][3] = {}, w = 0;
  for (int l = 0; l <= q; ++l)
    for (int k = 0; k <= p; ++k) {
      const glm::dvec4& c =
          s.homogeneousControlPoints()[static_cast<std::size_t>((sv - q + l) * s.countU() + su - p + k)];
      const double size = std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z), std::abs(c.w)});
      w += nu[0][k] * nv[0][l] * c.w;
      for (int a = 0; a <= 2; ++a)
        for (int b = 0; a + b <= 2; ++b) hom[a][b] += std::abs(nu[a][k]) * std::abs(nv[b][l]) * size;
    }
  w = std::abs(w);
  TermMagnitudes t;
  auto& m = t.m;
  m[0][0] = hom[0][0] / w;
  m[1][0] = (hom[1][0] + hom[1][0] * m[0][0]) / w;
  m[0][1] = (hom[0][1] + hom[0][1] * m[0][0]) / w;
  m[2][0] = (hom[2][0] + 2 * hom[1][0] * m[1][0] + hom[2][0] * m[0][0]) / w;
  m[1][1] = (hom[1][1] + hom[1][0] * m[0][1] + hom[0][1] * m[1][0] + hom[1][1] * m[0][0]) / w;
  m[0][2] = (hom[0][2] + 2 * hom[0][1] * m[0][1] + hom[0][2] * m[0][0]) / w;
  return t;
}

// What |got - reference| of field f of one point is divided by: the scale is the larger of the value's own size
// and the size of the terms it is computed from (TermMagnitudes; where a value cancels to much less than
// its terms, the reference itself is only that accurate). Own sizes: the length of the vector for a
// component of P or a derivative, 1 for the unit normal, the value for a length, the larger principal
// curvature |k|max for H, k1, k2 and its square for K. Term sizes: m[a][b] for the derivatives and their
// lengths, m10 m01 for |Su x Sv|, (m10 |Sv| + m01 |Su|) / |Su x Sv| for the normal (what errors of Su and Sv
// held to their terms move it by: at a degree-25 corner the FMA build's normal is 1.5e-14 off the
// reference's), m2 / |Su x Sv| for the curvatures (m2 the largest second-derivative
// term: an error of the second fundamental form over the first) and its square for K. 0 when both are
// NaN, infinity when only one is.
double fieldScale(const std::array<double, kBatchFieldCount>& ref, const TermMagnitudes& t, int f) {
  const auto& m = t.m;
  const double kmax =
      std::max(std::abs(ref[static_cast<int>(BatchField::K1)]), std::abs(ref[static_cast<int>(BatchField::K2)]));
  const double curvatureTerms = std::max({m[2][0], m[1][1], m[0][2]}) / ref[static_cast<int>(BatchField::N)];
  double own, terms;
  if (f < static_cast<int>(BatchField::NormalX)) {  // P, Su, Sv, Suu, Suv, Svv
    const int v = f / 3 * 3;
    own = std::sqrt(ref[v] * ref[v] + ref[v + 1] * ref[v + 1] + ref[v + 2] * ref[v + 2]);
    const double byVector[] = {m[0][0], m[1][0], m[0][1], m[2][0], m[1][1], m[0][2]};
    terms = byVector[f / 3];
  } else if (f < static_cast<int>(BatchField::LenSu)) {  // unit normal: Su x Sv / |Su x Sv| from Su and Sv
    own = 1.0;
    terms = (m[1][0] * ref[static_cast<int>(BatchField::LenSv)] + m[0][1] * ref[static_cast<int>(BatchField::LenSu)]) /
            ref[static_cast<int>(BatchField::N)];
  } else if (f < static_cast<int>(BatchField::K)) {  // |Su|, |Sv|, |Suv|, |Suu|, |Svv|, |Su x Sv|
    own = std::abs(ref[f]);
    const double byLength[] = {m[1][0], m[0][1], m[1][1], m[2][0], m[0][2], m[1][0] * m[0][1]};
    terms = byLength[f - static_cast<int>(BatchField::LenSu)];
  } else if (f == static_cast<int>(BatchField::K)) {
    own = kmax * kmax;
    terms = curvatureTerms * curvatureTerms;
  } else {  // H, k1, k2
    own = kmax;
    terms = curvatureTerms;
  }
  return std::max(own, terms);
}

double relativeError(const std::array<double, kBatchFieldCount>& ref, const TermMagnitudes& t, int f, double got) {
  if (std::isnan(got) || std::isnan(ref[f])) return std::isnan(got) && std::isnan(ref[f]) ? 0.0 : kInfinity;
  const double diff = std::abs(got - ref[f]);
  return diff == 0.0 ? 0.0 : diff / fieldScale(ref, t, f);
}

// Counts the points whose fields are not all within the tolerance and reports the first few; worst (if
// given) receives the largest relative error seen.
int compareWithReference(const NurbsSurface& s, const std::vector<double>& u, const std::vector<double>& v,
                         const AttributeBatch& out, const std::string& what, double* worst = nullptr) {
  int bad = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto ref = referenceFields(s, u[i], v[i]);
    const TermMagnitudes terms = termMagnitudes(s, u[i], v[i]);
    for (int f = 0; f < kBatchFieldCount; ++f) {
      const double got = out.value(static_cast<BatchField>(f), i), error = relativeError(ref, terms, f, got);
      if (worst) *worst = std::max(*worst, error);
      if (error <= kRelativeTolerance) continue;
      if (++bad <= 5)
        ADD_FAILURE() << what << ": point " << i << " (u=" << u[i] << ", v=" << v[i] << ") field " << f << ": batch "
                      << got << " vs reference " << ref[f] << " (relative " << error << ")";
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
    {1, 1, false, true}, {1, 3, true, true},   {2, 2, true, false}, {2, 3, true, true},  {3, 1, true, true},
    {3, 3, true, true},  {3, 3, false, false}, {4, 4, true, true},  {5, 5, true, true},  {5, 2, true, false},
    {6, 3, true, true},  {7, 7, true, false},  {10, 1, true, true}, {11, 3, true, true}, {12, 12, true, false},
    {25, 2, true, true}, {25, 25, true, true},  // above the unrolled degrees: the generic basis loop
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

TEST(NurbsBatch, ScatteredPointsAgreeWithReference) {
  double worst = 0;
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
          EXPECT_EQ(compareWithReference(s, u, v, shifted, what, &worst), 0) << what;
        }
      }
    }
  // For the record (BENCHMARKS.md): how close the kernels come to the reference.
  std::cout << "largest relative difference, scattered points: " << worst << "\n";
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

TEST(NurbsBatch, GridAgreesWithReference) {
  double worst = 0;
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
        EXPECT_EQ(compareWithReference(s, u, v, out, what, &worst), 0) << what;
      }
  }
  std::cout << "largest relative difference, grids: " << worst << "\n";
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
  // The accessors hand back the batch's own fields...
  const SurfaceSample got = out.sample(1);
  EXPECT_EQ(got.suv,
            glm::dvec3(out.value(BatchField::SuvX, 1), out.value(BatchField::SuvY, 1), out.value(BatchField::SuvZ, 1)));
  EXPECT_EQ(got.svv.z, out.value(BatchField::SvvZ, 1));
  const GeometricAttributes a = out.attributes(1);
  EXPECT_EQ(a.normal.y, out.value(BatchField::NormalY, 1));
  EXPECT_EQ(a.k2, out.value(BatchField::K2, 1));
  EXPECT_EQ(a.n, out.value(BatchField::N, 1));
  // ... which are the reference's to rounding.
  const GeometricAttributes b = computeAttributes(s.evaluate(0.9, 0.2));
  EXPECT_NEAR(a.k2, b.k2, 1e-12 * (1 + std::abs(b.k2)));
  EXPECT_NEAR(glm::length(a.normal - b.normal), 0.0, 1e-13);
}

// The comparison itself has teeth: a batch that is right except for one value is reported when that
// value is off by 1e-12 of itself (position, a first derivative, the normal, a length: fields whose scale
// is their own size at some point), or by 1e-13 of its scale (a second derivative, a curvature).
TEST(NurbsBatch, ComparisonCatchesASmallError) {
  RandomSurfaceSpec spec;
  spec.rational = true;
  const NurbsSurface s = makeRandomSurface(17, spec);
  std::vector<double> u, v;
  for (const auto& [a, b] : test::randomParameters(s.domain(), 40, 3)) {
    u.push_back(a);
    v.push_back(b);
  }
  AttributeBatch good(u.size());
  evaluateNurbsBatch(s, u, v, good);
  ASSERT_EQ(compareWithReference(s, u, v, good, "unchanged"), 0);
  auto expectCaught = [&](BatchField f, std::size_t i, double delta) {
    AttributeBatch bad = good;
    bad.field(f)[i] += delta;
    int reported = 0;
    EXPECT_NONFATAL_FAILURE(reported = compareWithReference(s, u, v, bad, "perturbed"), "perturbed");
    EXPECT_EQ(reported, 1) << "field " << static_cast<int>(f) << " point " << i;
  };
  for (BatchField f : {BatchField::Px, BatchField::SvY, BatchField::NormalZ, BatchField::LenSu}) {
    std::size_t i = 0;  // the first point where the value is not small next to its scale
    for (; i < u.size(); ++i) {
      const auto ref = referenceFields(s, u[i], v[i]);
      const double value = ref[static_cast<int>(f)];
      if (std::abs(value) > 0.1 * fieldScale(ref, termMagnitudes(s, u[i], v[i]), static_cast<int>(f))) break;
    }
    ASSERT_LT(i, u.size()) << static_cast<int>(f);
    expectCaught(f, i, 1e-12 * good.value(f, i));
  }
  for (BatchField f : {BatchField::SuuZ, BatchField::SuvX, BatchField::K, BatchField::H, BatchField::K2}) {
    const auto ref = referenceFields(s, u[5], v[5]);
    expectCaught(f, 5, 1e-13 * fieldScale(ref, termMagnitudes(s, u[5], v[5]), static_cast<int>(f)));
  }
}

}  // namespace
}  // namespace ab
