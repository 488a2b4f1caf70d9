// The batch evaluator's inner loops (what they compute and why: nurbs_batch.h; how they are built:
// nurbs_batch_kernels.h). Included once per instruction set by nurbs_batch_kernels_*.cpp, which define
// AB_BATCH_KERNELS_NAME and AB_BATCH_KERNELS_ISA; everything else here has internal linkage, so the builds
// cannot mix. Every formula is its reference line's (NurbsSurface::evaluate + computeAttributes), but the
// contract is agreement to 1e-14 relative, not bits: a*b+c contracts into FMA, quotients by the same
// divisor multiply by one reciprocal, and sums may run in another order. No -ffast-math: NaN tests and
// the selects of undefined normals must stay exact.
#include "geometry/nurbs/internal/nurbs_batch_kernels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#if defined(__AVX512F__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace ab::detail {
namespace {

constexpr int kChunk = static_cast<int>(kBatchTile);  // points per structure-of-arrays chunk, grid tile width
constexpr int kM = kMaxNurbsDegree + 1;               // basis functions per direction, at most
constexpr int kHomogeneous = 24;                      // A^(k,l) for k+l <= 2, 4 components each

// Order of the homogeneous derivatives in a chunk: A00, A10, A01, A20, A11, A02.
enum { kA00 = 0, kA10 = 4, kA01 = 8, kA20 = 12, kA11 = 16, kA02 = 20 };

using BasisChunk = double[3][kM][kChunk];
// Knot windows in structure-of-arrays layout: window[m][i] = knots[span_i - p + 1 + m], m < 2p, the knots
// that the basis functions of point i read.
using KnotWindow = double[2 * kMaxNurbsDegree][kChunk];  // used up to the unrolled degrees

// Eight doubles with element-wise IEEE operations (a GCC vector extension): one AVX-512 register, two
// AVX or four SSE2 registers, whatever the build targets. Chunks are padded to whole Vecs.
typedef double Vec __attribute__((vector_size(64)));
constexpr int kLanes = 8;
inline Vec loadVec(const double* p) {
  Vec v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void storeVec(double* p, const Vec& v) { std::memcpy(p, &v, sizeof v); }

// basisFunctionDerivatives (Piegl & Tiller A2.3) for points [0, n) at once (n a multiple of kLanes):
// ders[k][j][i] for point i, whose span is span[i]; window is scratch for the knots each point reads. The degree is a
// template parameter and every loop over it is unrolled, so the recurrence of eight points at a time lives in
// registers, lane i being point i. The reference's divisions by knot differences become multiplications by their
// reciprocals (P (P + 1) / 2 divisions per point instead of about 3 P (P + 1) / 2).
template <int P>
void basisChunk(const double* knots, const int* span, const double* t, int n, KnotWindow& window, BasisChunk& ders) {
  constexpr int kOrder = P < 2 ? P : 2;
  for (int i = 0; i < n; ++i) {
    const double* k = knots + (span[i] - P + 1);
#pragma GCC unroll 32
    for (int m = 0; m < 2 * P; ++m) window[m][i] = k[m];
  }
  for (int g = 0; g < n; g += kLanes) {
    const Vec tt = loadVec(t + g);
    Vec left[P + 1], right[P + 1], ndu[P + 1][P + 1], inv[P + 1][P + 1];
#pragma GCC unroll 16
    for (int j = 1; j <= P; ++j) {
      left[j] = tt - loadVec(window[P - j] + g);
      right[j] = loadVec(window[P - 1 + j] + g) - tt;
    }
    ndu[0][0] = tt - tt + 1.0;
#pragma GCC unroll 16
    for (int j = 1; j <= P; ++j) {
      Vec saved = tt - tt;
#pragma GCC unroll 16
      for (int r = 0; r < j; ++r) {
        ndu[j][r] = right[r + 1] + left[j - r];
        inv[j][r] = 1.0 / ndu[j][r];
        const Vec temp = ndu[r][j - 1] * inv[j][r];
        ndu[r][j] = saved + right[r + 1] * temp;
        saved = left[j - r] * temp;
      }
      ndu[j][j] = saved;
    }
#pragma GCC unroll 16
    for (int j = 0; j <= P; ++j) storeVec(ders[0][j] + g, ndu[j][P]);
#pragma GCC unroll 16
    for (int r = 0; r <= P; ++r) {
      Vec a[2][P + 1];
      a[0][0] = tt - tt + 1.0;
      double f = P;
#pragma GCC unroll 4
      for (int k = 1; k <= kOrder; ++k) {
        const int s1 = (k - 1) % 2, s2 = k % 2, rk = r - k, pk = P - k;
        Vec d = tt - tt;
        if (r >= k) {
          a[s2][0] = a[s1][0] * inv[pk + 1][rk];
          d = a[s2][0] * ndu[rk][pk];
        }
        const int j1 = rk >= -1 ? 1 : -rk, j2 = (r - 1 <= pk) ? k - 1 : P - r;
#pragma GCC unroll 16
        for (int j = j1; j <= j2; ++j) {
          a[s2][j] = (a[s1][j] - a[s1][j - 1]) * inv[pk + 1][rk + j];
          d += a[s2][j] * ndu[rk + j][pk];
        }
        if (r <= pk) {
          a[s2][k] = -a[s1][k - 1] * inv[pk + 1][r];
          d += a[s2][k] * ndu[r][pk];
        }
        storeVec(ders[k][r] + g, d * f);
        f *= (P - k);
      }
    }
  }
  for (int k = kOrder + 1; k <= 2; ++k)
    for (int j = 0; j <= P; ++j)
      for (int i = 0; i < n; ++i) ders[k][j][i] = 0.0;
}

// Degrees above kMaxUnrolledDegree (rare: some exporters write degree 11, OpenCASCADE reads up to 25):
// the reference's own A2.3 (shared::basisDerivatives) point by point, slower but never refused.
constexpr int kMaxUnrolledDegree = 10;
void basisChunkAnyDegree(const double* knots, int p, const int* span, const double* t, int n, BasisChunk& ders) {
  for (int i = 0; i < n; ++i) {
    double d[3][shared::kBasisSize];
    shared::basisDerivatives(knots, 0, span[i], p, t[i], d[0], d[1], d[2]);
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j <= p; ++j) ders[k][j][i] = d[k][j];
  }
}

using BasisFn = void (*)(const double*, const int*, const double*, int, KnotWindow&, BasisChunk&);

template <int... Ps>
constexpr BasisFn basisFor(int degree, std::integer_sequence<int, Ps...>) {
  constexpr BasisFn table[] = {nullptr, &basisChunk<Ps + 1>...};
  return table[degree];
}

// The basis of one direction for points [0, n): the unrolled kernel of its degree where there is one.
void basisOf(int degree, const double* knots, const int* span, const double* t, int n, KnotWindow& window,
             BasisChunk& ders) {
  if (degree > kMaxUnrolledDegree) return basisChunkAnyDegree(knots, degree, span, t, n, ders);
  basisFor(degree, std::make_integer_sequence<int, kMaxUnrolledDegree>{})(knots, span, t, n, window, ders);
}

struct V3 {
  double x, y, z;
};
// glm::dot(a, b) is (ax*bx + ay*by) + az*bz and glm::length is sqrt(dot(a, a)): same order here.
inline double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Rational quotient rule (NurbsSurface::evaluate, A4.4) and computeAttributes for n points whose
// homogeneous derivatives are h[kA.. + component][i], relative to origin[component][i] (the span block's first
// point, as shared::homogeneousDerivatives); field f of point i goes to dst[f * stride + i]. The
// NaN branch of computeAttributes becomes selects so that the loop vectorises; every value is still the
// reference's. __restrict: h and dst never overlap, which the vectoriser cannot prove.
void finishChunk(const double (*__restrict h)[kChunk], const double (*__restrict origin)[kChunk], int n,
                 double* __restrict dst, std::size_t stride) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kMax = std::numeric_limits<double>::max();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto vec = [&](int a, int i) { return V3{h[a][i], h[a + 1][i], h[a + 2][i]}; };
  auto put = [&](BatchField f, int i, const V3& x) {
    dst[int(f) * stride + i] = x.x;
    dst[(int(f) + 1) * stride + i] = x.y;
    dst[(int(f) + 2) * stride + i] = x.z;
  };
  // The fields of dst never overlap (stride >= n), which GCC cannot see through the run-time stride.
#pragma GCC ivdep
  for (int i = 0; i < n; ++i) {
    const double inv = 1.0 / h[kA00 + 3][i];
    const double w10 = h[kA10 + 3][i], w01 = h[kA01 + 3][i], w20 = h[kA20 + 3][i], w11 = h[kA11 + 3][i],
                 w02 = h[kA02 + 3][i];
    const V3 a00 = vec(kA00, i), a10 = vec(kA10, i), a01 = vec(kA01, i), a20 = vec(kA20, i), a11 = vec(kA11, i),
             a02 = vec(kA02, i);
    const V3 p{a00.x * inv, a00.y * inv, a00.z * inv};
    const V3 su{(a10.x - w10 * p.x) * inv, (a10.y - w10 * p.y) * inv, (a10.z - w10 * p.z) * inv};
    const V3 sv{(a01.x - w01 * p.x) * inv, (a01.y - w01 * p.y) * inv, (a01.z - w01 * p.z) * inv};
    const double w10x2 = 2.0 * w10, w01x2 = 2.0 * w01;
    const V3 suu{(a20.x - w10x2 * su.x - w20 * p.x) * inv, (a20.y - w10x2 * su.y - w20 * p.y) * inv,
                 (a20.z - w10x2 * su.z - w20 * p.z) * inv};
    const V3 suv{(a11.x - w10 * sv.x - w01 * su.x - w11 * p.x) * inv,
                 (a11.y - w10 * sv.y - w01 * su.y - w11 * p.y) * inv,
                 (a11.z - w10 * sv.z - w01 * su.z - w11 * p.z) * inv};
    const V3 svv{(a02.x - w01x2 * sv.x - w02 * p.x) * inv, (a02.y - w01x2 * sv.y - w02 * p.y) * inv,
                 (a02.z - w01x2 * sv.z - w02 * p.z) * inv};
    put(BatchField::Px, i, V3{p.x + origin[0][i], p.y + origin[1][i], p.z + origin[2][i]});
    put(BatchField::SuX, i, su);
    put(BatchField::SvX, i, sv);
    put(BatchField::SuuX, i, suu);
    put(BatchField::SuvX, i, suv);
    put(BatchField::SvvX, i, svv);

    // computeAttributes.
    const double e = dot(su, su), f = dot(su, sv), g = dot(sv, sv);
    dst[int(BatchField::LenSu) * stride + i] = std::sqrt(e);
    dst[int(BatchField::LenSv) * stride + i] = std::sqrt(g);
    dst[int(BatchField::LenSuv) * stride + i] = std::sqrt(dot(suv, suv));
    dst[int(BatchField::LenSuu) * stride + i] = std::sqrt(dot(suu, suu));
    dst[int(BatchField::LenSvv) * stride + i] = std::sqrt(dot(svv, svv));
    const V3 cross{su.y * sv.z - sv.y * su.z, su.z * sv.x - sv.z * su.x, su.x * sv.y - sv.x * su.y};
    const double len = std::sqrt(dot(cross, cross));
    dst[int(BatchField::N) * stride + i] = len;
    // computeAttributes' test !(n > 1e-14 (e+g)) || !isfinite(n) as one comparison (infinite n: never).
    const double threshold = len <= kMax ? 1e-14 * (e + g) : kInf;
    // Three divisions per point (1/w above, 1/|Su x Sv|, 1/E); the other quotients multiply by these.
    const double invLen = 1.0 / len, invDet = invLen * invLen;
    const V3 normal{cross.x * invLen, cross.y * invLen, cross.z * invLen};
    const double l = dot(suu, normal), m = dot(suv, normal), nn = dot(svv, normal);
    const double kGauss = (l * nn - m * m) * invDet;
    const double hMean = (e * nn - 2.0 * f * m + g * l) * (0.5 * invDet);
    // Half-difference of the principal curvatures from the second fundamental form in the frame
    // t1 = Su/|Su|, t2 = N x t1, as computeAttributes takes it.
    const double h11 = l * (1.0 / e), h12 = (m - f * h11) * invLen, h22 = (e * nn - f * (2.0 * m - f * h11)) * invDet;
    const double half = 0.5 * (h11 - h22), disc = std::sqrt(half * half + h12 * h12);
    dst[int(BatchField::NormalX) * stride + i] = len > threshold ? normal.x : kNaN;
    dst[int(BatchField::NormalY) * stride + i] = len > threshold ? normal.y : kNaN;
    dst[int(BatchField::NormalZ) * stride + i] = len > threshold ? normal.z : kNaN;
    dst[int(BatchField::K) * stride + i] = len > threshold ? kGauss : kNaN;
    dst[int(BatchField::H) * stride + i] = len > threshold ? hMean : kNaN;
    dst[int(BatchField::K1) * stride + i] = len > threshold ? hMean + disc : kNaN;
    dst[int(BatchField::K2) * stride + i] = len > threshold ? hMean - disc : kNaN;
  }
}

// Four doubles (x, y, z, w of a homogeneous point) as one value with element-wise IEEE operations, so the
// same results as four scalar lines: one AVX register where the build has AVX, two SSE2 registers otherwise.
#if defined(__AVX__)
typedef double Quad __attribute__((vector_size(32)));
inline double lane(const Quad& q, int m) { return q[m]; }
#else
typedef double Pair __attribute__((vector_size(16)));
struct Quad {
  Pair lo, hi;
};
inline Quad& operator+=(Quad& a, const Quad& b) {
  a.lo += b.lo;
  a.hi += b.hi;
  return a;
}
inline Quad operator*(double s, const Quad& b) { return {s * b.lo, s * b.hi}; }
inline double lane(const Quad& q, int m) { return m < 2 ? q.lo[m] : q.hi[m - 2]; }
#endif

inline Quad load(const glm::dvec4& p) {
  Quad q;
  std::memcpy(&q, &p, sizeof q);  // glm::dvec4 is only 8-byte aligned: an unaligned load
  return q;
}

// shared::relativeTo (w (P - o), w); with all weights 1 (kRational false) the product w o is o, so the same
// bits without the multiplication.
template <bool kRational>
inline glm::dvec4 relativeTo(const glm::dvec4& cw, const glm::dvec3& o) {
  if constexpr (kRational) return shared::relativeTo(cw, o);
  return {cw.x - o.x, cw.y - o.y, cw.z - o.z, cw.w};
}

// Scratch for one chunk of scattered points or one grid tile (about 65 KB).
struct Chunk {
  int n = 0;
  alignas(64) double u[kChunk];
  alignas(64) double v[kChunk];
  alignas(64) int spanU[kChunk];
  alignas(64) int spanV[kChunk];
  alignas(64) KnotWindow window;  // scratch of basisChunk
  alignas(64) BasisChunk bu;
  alignas(64) BasisChunk bv;
  alignas(64) double h[kHomogeneous][kChunk];
  alignas(64) double origin[3][kChunk];              // what h is relative to: each point's span block's first point
  alignas(64) double res[kBatchFieldCount][kChunk];  // staging for non-temporal stores
};

using SpanTable = NurbsBatchEvaluator::SpanTable;

// Spans of the n parameters in t (one direction); pads t and span to a whole number of Vecs with copies
// of the last point (whose padded results are computed and never stored) and returns the padded count.
// Inside the domain a span comes from the table's bucket (SpanTable::Bucket) without a search; a result
// that does not bracket t (a bucket holding more than one knot, or rounding at a bucket edge) is walked
// to the right span, so the result is always findKnotSpan's.
int prepareDirection(const SpanTable& table, double* t, int n, int* span) {
  const double lo = table.lo, hi = table.hi, perUnit = table.bucketsPerUnit;
  const SpanTable::Bucket* buckets = table.buckets.data();
  const double* knots = table.knots->data();
  const std::size_t lastBucket = table.buckets.size() - 1;
  const int last = table.last;
  for (int i = 0; i < n; ++i) {
    const double x = t[i];
    if (!(x > lo && x < hi)) [[unlikely]] {
      span[i] = table.find(x);
      continue;
    }
    const auto index = static_cast<std::size_t>((x - lo) * perUnit);
    const SpanTable::Bucket& b = buckets[index < lastBucket ? index : lastBucket];
    int sp = b.span[x >= b.split];  // an index, not a branch: which side of the split is data
    if (!(knots[sp] <= x && x < knots[sp + 1])) [[unlikely]] {
      while (knots[sp] > x) --sp;
      while (sp < last && knots[sp + 1] <= x) ++sp;
    }
    span[i] = sp;
  }
  const int padded = (n + kLanes - 1) / kLanes * kLanes;
  for (int i = n; i < padded; ++i) {
    t[i] = t[n - 1];
    span[i] = span[n - 1];
  }
  return padded;
}

// The tensor product of NurbsSurface::evaluate for each point of a chunk: first along u for each control
// row, then along v, accumulating from zero in the reference's order, the points relative to their span
// block's first point (c.origin, as shared::homogeneousDerivatives). P, Q < 0: degrees known at run time.
template <int P, int Q, bool kRational>
void tensorChunkOf(const NurbsSurface& s, Chunk& c) {
  const int p = P < 0 ? s.degreeU() : P, q = Q < 0 ? s.degreeV() : Q, nu = s.countU();
  const glm::dvec4* cw = s.homogeneousControlPoints().data();
  const glm::dvec3* points = s.points().data();
  for (int i = 0; i < c.n; ++i) {
    const std::size_t firstPoint = static_cast<std::size_t>(c.spanV[i] - q) * nu + (c.spanU[i] - p);
    const glm::dvec4* block = cw + firstPoint;
    const glm::dvec3 origin = points[firstPoint];  // the Cartesian point, not w P / w: no division
    for (int m = 0; m < 3; ++m) c.origin[m][i] = origin[m];
    Quad a00 = {}, a10 = {}, a01 = {}, a20 = {}, a11 = {}, a02 = {};
    for (int l = 0; l <= q; ++l) {
      const glm::dvec4* row = block + static_cast<std::size_t>(l) * nu;
      Quad t0 = {}, t1 = {}, t2 = {};
      for (int k = 0; k <= p; ++k) {
        const Quad cp = load(relativeTo<kRational>(row[k], origin));
        t0 += c.bu[0][k][i] * cp;
        t1 += c.bu[1][k][i] * cp;
        t2 += c.bu[2][k][i] * cp;
      }
      const double n0 = c.bv[0][l][i], n1 = c.bv[1][l][i], n2 = c.bv[2][l][i];
      a00 += n0 * t0;
      a01 += n1 * t0;
      a02 += n2 * t0;
      a10 += n0 * t1;
      a11 += n1 * t1;
      a20 += n0 * t2;
    }
    for (int m = 0; m < 4; ++m) {
      c.h[kA00 + m][i] = lane(a00, m);
      c.h[kA10 + m][i] = lane(a10, m);
      c.h[kA01 + m][i] = lane(a01, m);
      c.h[kA20 + m][i] = lane(a20, m);
      c.h[kA11 + m][i] = lane(a11, m);
      c.h[kA02 + m][i] = lane(a02, m);
    }
  }
}

template <int P, int Q>
void tensorChunk(const NurbsSurface& s, Chunk& c) {
  if (s.isRational())
    tensorChunkOf<P, Q, true>(s, c);
  else
    tensorChunkOf<P, Q, false>(s, c);
}

#if defined(__AVX512F__)
// GCC 12's AVX-512 intrinsics start from _mm512_undefined_pd(), which -Wmaybe-uninitialized reports once
// they are inlined (GCC bug 105593); nothing here reads an undefined lane.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// Columns [col, col + 8) of rows[0..7] into dst[j * kChunk], j < 8: one 8 x 8 transpose (unpack pairs,
// then 128-bit and 256-bit blocks).
inline void transpose8(const double (&rows)[kLanes][kHomogeneous], int col, double* dst) {
  __m512d r[8], t[8], x[8];
  for (int e = 0; e < 8; ++e) r[e] = _mm512_load_pd(rows[e] + col);
  for (int e = 0; e < 8; e += 2) {
    t[e] = _mm512_unpacklo_pd(r[e], r[e + 1]);      // r_e[0] r_e+1[0] r_e[2] r_e+1[2] ...
    t[e + 1] = _mm512_unpackhi_pd(r[e], r[e + 1]);  // r_e[1] r_e+1[1] r_e[3] r_e+1[3] ...
  }
  const __m512i even = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), odd = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  for (int h = 0; h < 8; h += 4) {  // rows h .. h + 3: x[h + m] holds columns m and m + 4 (m = 0, 2, 1, 3)
    x[h + 0] = _mm512_permutex2var_pd(t[h], even, t[h + 2]);      // columns 0 and 4
    x[h + 1] = _mm512_permutex2var_pd(t[h], odd, t[h + 2]);       // columns 2 and 6
    x[h + 2] = _mm512_permutex2var_pd(t[h + 1], even, t[h + 3]);  // columns 1 and 5
    x[h + 3] = _mm512_permutex2var_pd(t[h + 1], odd, t[h + 3]);   // columns 3 and 7
  }
  const int column[4] = {0, 2, 1, 3};
  for (int m = 0; m < 4; ++m) {
    _mm512_store_pd(dst + column[m] * kChunk, _mm512_shuffle_f64x2(x[m], x[4 + m], 0x44));
    _mm512_store_pd(dst + (column[m] + 4) * kChunk, _mm512_shuffle_f64x2(x[m], x[4 + m], 0xEE));
  }
}

// The tensor product with AVX-512 for degrees known at compile time. Per point, one register holds a
// control point of row l in its low half and of row l + 1 in its high half, so the u pass runs eight
// doubles wide with the basis value broadcast, and the v pass multiplies by [N_l x 4 | N_l+1 x 4]; the
// halves are summed once at the end. Eight points' results are transposed into the chunk's
// structure-of-arrays h. Padded lanes (i >= c.n) repeat the chunk's last point.
template <int P, int Q, bool kRational>
void tensorChunkAvx512Of(const NurbsSurface& s, Chunk& c) {
  const std::size_t nu = static_cast<std::size_t>(s.countU()), rowStride = 4 * nu;
  const double* cw = &s.homogeneousControlPoints().data()->x;
  const glm::dvec3* points = s.points().data();
  alignas(64) double rows[kLanes][kHomogeneous];
  for (int g = 0; g < c.n; g += kLanes) {
    for (int e = 0; e < kLanes; ++e) {
      const int i = g + e;
      const std::size_t firstPoint = static_cast<std::size_t>(c.spanV[i] - Q) * nu + (c.spanU[i] - P);
      const double* base = cw + 4 * firstPoint;
      // Relative to the block's first point (shared::relativeTo: x - w o, the product rounded first).
      const double ox = points[firstPoint].x, oy = points[firstPoint].y, oz = points[firstPoint].z;
      c.origin[0][i] = ox;
      c.origin[1][i] = oy;
      c.origin[2][i] = oz;
      const __m256d o4 = _mm256_setr_pd(ox, oy, oz, 0.0);
      auto relative = [o4](const double* at) {
        const __m256d x = _mm256_loadu_pd(at);
        if constexpr (!kRational) return _mm256_sub_pd(x, o4);
        return _mm256_sub_pd(x, _mm256_mul_pd(_mm256_permute4x64_pd(x, 0xFF), o4));
      };
      __m512d a00 = _mm512_setzero_pd(), a10 = a00, a20 = a00, a01 = a00, a11 = a00, a02 = a00;
#pragma GCC unroll 8
      for (int l = 0; l <= Q; l += 2) {
        const bool pair = l + 1 <= Q;
        const double* r0 = base + l * rowStride;
        __m512d t0 = _mm512_setzero_pd(), t1 = t0, t2 = t0;
#pragma GCC unroll 16
        for (int k = 0; k <= P; ++k) {
          // [row l | row l + 1] (or [row l | 0]) from two broadcast loads, no shuffle.
          const __m256d lo = relative(r0 + 4 * k);
          const __m512d cp =
              pair ? _mm512_mask_broadcast_f64x4(_mm512_broadcast_f64x4(lo), 0xF0, relative(r0 + rowStride + 4 * k))
                   : _mm512_maskz_broadcast_f64x4(0x0F, lo);
          t0 = _mm512_fmadd_pd(_mm512_set1_pd(c.bu[0][k][i]), cp, t0);
          t1 = _mm512_fmadd_pd(_mm512_set1_pd(c.bu[1][k][i]), cp, t1);
          t2 = _mm512_fmadd_pd(_mm512_set1_pd(c.bu[2][k][i]), cp, t2);
        }
        // Without a second row the high halves of t are zero, so any high coefficient will do.
        auto coefficient = [&](int d) {
          const __m512d low = _mm512_set1_pd(c.bv[d][l][i]);
          return pair ? _mm512_mask_blend_pd(0xF0, low, _mm512_set1_pd(c.bv[d][l + 1][i])) : low;
        };
        const __m512d n0 = coefficient(0), n1 = coefficient(1), n2 = coefficient(2);
        a00 = _mm512_fmadd_pd(n0, t0, a00);
        a01 = _mm512_fmadd_pd(n1, t0, a01);
        a02 = _mm512_fmadd_pd(n2, t0, a02);
        a10 = _mm512_fmadd_pd(n0, t1, a10);
        a11 = _mm512_fmadd_pd(n1, t1, a11);
        a20 = _mm512_fmadd_pd(n0, t2, a20);
      }
      // [x.low + x.high | y.low + y.high], in the order of h: A00 A10 | A01 A20 | A11 A02.
      auto fold = [](__m512d x, __m512d y) {
        return _mm512_add_pd(_mm512_shuffle_f64x2(x, y, 0x44), _mm512_shuffle_f64x2(x, y, 0xEE));
      };
      _mm512_store_pd(rows[e] + kA00, fold(a00, a10));
      _mm512_store_pd(rows[e] + kA01, fold(a01, a20));
      _mm512_store_pd(rows[e] + kA11, fold(a11, a02));
    }
    for (int b = 0; b < kHomogeneous; b += 8) transpose8(rows, b, &c.h[b][g]);
  }
}

template <int P, int Q>
void tensorChunkAvx512(const NurbsSurface& s, Chunk& c) {
  if (s.isRational())
    tensorChunkAvx512Of<P, Q, true>(s, c);
  else
    tensorChunkAvx512Of<P, Q, false>(s, c);
}
#pragma GCC diagnostic pop
#define AB_TENSOR(P, Q) &tensorChunkAvx512<P, Q>
#else
#define AB_TENSOR(P, Q) &tensorChunk<P, Q>
#endif

// Finishes a chunk into out[at, at + n): straight into the batch (its padded stride keeps the 31 output
// streams off each other's cache sets), or through the scratch and non-temporal stores when asked to.
void finishInto(Chunk& c, int n, AttributeBatch& out, std::size_t at, bool stream) {
#if defined(__SSE2__)
  if (stream) {
    finishChunk(c.h, c.origin, n, &c.res[0][0], kChunk);
    for (int f = 0; f < kBatchFieldCount; ++f) {
      double* dst = out.field(static_cast<BatchField>(f)) + at;
      int i = 0;
      if (reinterpret_cast<std::uintptr_t>(dst) % 16 != 0 && n > 0) dst[i++] = c.res[f][0];
      for (; i + 1 < n; i += 2) _mm_stream_pd(dst + i, _mm_loadu_pd(c.res[f] + i));
      if (i < n) dst[i] = c.res[f][i];
    }
    return;
  }
#else
  (void)stream;
#endif
  finishChunk(c.h, c.origin, n, out.field(BatchField::Px) + at, out.stride());
}

// Non-temporal stores are weakly ordered: fence them before the results are handed to another thread.
void endStreaming(bool stream) {
#if defined(__SSE2__)
  if (stream) _mm_sfence();
#else
  (void)stream;
#endif
}

// One scratch chunk per thread, allocated on first use.
Chunk& chunkScratch() {
  thread_local std::unique_ptr<Chunk> slot;
  if (!slot) slot = std::make_unique<Chunk>();
  return *slot;
}

using TensorKernel = void (*)(const NurbsSurface&, Chunk&);
struct KernelEntry {
  int p, q;
  TensorKernel kernel;
};
// The degree pairs of most data: bilinear to bicubic in any mix, biquartic, biquintic.
constexpr KernelEntry kKernels[] = {
    {1, 1, AB_TENSOR(1, 1)}, {1, 2, AB_TENSOR(1, 2)}, {1, 3, AB_TENSOR(1, 3)}, {2, 1, AB_TENSOR(2, 1)},
    {2, 2, AB_TENSOR(2, 2)}, {2, 3, AB_TENSOR(2, 3)}, {3, 1, AB_TENSOR(3, 1)}, {3, 2, AB_TENSOR(3, 2)},
    {3, 3, AB_TENSOR(3, 3)}, {4, 4, AB_TENSOR(4, 4)}, {5, 5, AB_TENSOR(5, 5)},
};
#undef AB_TENSOR

TensorKernel tensorKernel(int p, int q) {
  for (const KernelEntry& k : kKernels)
    if (k.p == p && k.q == q) return k.kernel;
  return &tensorChunk<-1, -1>;
}

bool specialised(int p, int q) { return tensorKernel(p, q) != &tensorChunk<-1, -1>; }

void scattered(const NurbsSurface& s, const SpanTable& spansU, const SpanTable& spansV, const double* u,
               const double* v, std::size_t count, AttributeBatch& out, std::size_t first, bool stream) {
  Chunk& c = chunkScratch();
  const TensorKernel tensor = tensorKernel(s.degreeU(), s.degreeV());
  const double *knotsU = s.knotsU().data(), *knotsV = s.knotsV().data();
  for (std::size_t start = 0; start < count; start += kChunk) {
    c.n = static_cast<int>(std::min<std::size_t>(kChunk, count - start));
    std::copy_n(u + start, c.n, c.u);
    std::copy_n(v + start, c.n, c.v);
    const int padded = prepareDirection(spansU, c.u, c.n, c.spanU);
    prepareDirection(spansV, c.v, c.n, c.spanV);
    basisOf(s.degreeU(), knotsU, c.spanU, c.u, padded, c.window, c.bu);
    basisOf(s.degreeV(), knotsV, c.spanV, c.v, padded, c.window, c.bv);
    tensor(s, c);
    finishInto(c, c.n, out, first + start, stream);
  }
  endStreaming(stream);
}

#include "geometry/nurbs/internal/nurbs_batch_tile.inc"

}  // namespace

const BatchKernels& AB_BATCH_KERNELS_NAME() {
  static constexpr BatchKernels kernels{AB_BATCH_KERNELS_ISA, &specialised, &scattered, &tile};
  return kernels;
}

}  // namespace ab::detail
