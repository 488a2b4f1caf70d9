#pragma once
// The fast path for full geometric attributes of one NurbsSurface at many parameters: position, first and
// second derivatives, unit normal, derivative lengths, K, H, k1, k2 -- the values of NurbsSurface::evaluate
// followed by computeAttributes to 1e-14 relative (tests/geometry/nurbs/nurbs_batch_test.cpp says what relative
// means there), not their bits: the kernels contract a*b+c into FMA where the CPU has it, multiply by
// reciprocals instead of dividing, and sum in their own order. What is different is the shape of the work:
//  - span lookup is a table lookup prepared once per surface (no binary search per point);
//  - basis functions are computed eight points at a time, lane i of a vector being point i, with the
//    degree as a template parameter, so the Cox-de Boor recurrences are unrolled and live in registers
//    (degrees 1..10; above, up to 25, the reference's A2.3 point by point: slower, never refused);
//  - the tensor product uses degree-specialised loops for common degree pairs (with AVX-512: two control
//    rows per register), a generic loop otherwise;
//  - the rational quotient rule and the attributes run over structure-of-arrays chunks (vectorised sqrt,
//    divisions), and results go to structure-of-arrays output; nothing is allocated per point.
// On a regular grid the u pass of the tensor product depends only on the grid column, so it is computed
// once per column and control row and reused for every grid row (span and basis reuse), and the v pass is
// vectorised across the columns of a tile.
#include "geometry/model/attributes.h"
#include "geometry/nurbs/nurbs_surface.h"

#include <cstddef>
#include <new>
#include <span>
#include <vector>

namespace ab {

// The arrays of an AttributeBatch, one double per point each: P, Su, Sv, Suu, Suv, Svv, unit normal (x, y,
// z each), then the scalar attributes of GeometricAttributes.
// clang-format off
enum class BatchField : int {
  Px, Py, Pz, SuX, SuY, SuZ, SvX, SvY, SvZ, SuuX, SuuY, SuuZ, SuvX, SuvY, SuvZ, SvvX, SvvY, SvvZ,
  NormalX, NormalY, NormalZ, LenSu, LenSv, LenSuv, LenSuu, LenSvv, N, K, H, K1, K2
};
// clang-format on
inline constexpr int kBatchFieldCount = 31;

// std::allocator with 64-byte (cache line) alignment, so that threads writing neighbouring blocks of an
// AttributeBatch share no cache lines beyond the block edges.
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{64})); }
  void deallocate(T* p, std::size_t) { ::operator delete (p, std::align_val_t{64}); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const {
    return true;
  }
};

// AttributeBatch: structure-of-arrays results for `size()` points, one contiguous array per BatchField
// (all in a single allocation, see stride()). Undefined normals and curvatures are NaN, as in computeAttributes.
class AttributeBatch {
 public:
  AttributeBatch() = default;
  explicit AttributeBatch(std::size_t count) { resize(count); }

  // Old contents are not kept.
  void resize(std::size_t count);
  std::size_t size() const { return count_; }

  double* field(BatchField f) { return data_.data() + static_cast<std::size_t>(f) * stride_; }
  const double* field(BatchField f) const { return data_.data() + static_cast<std::size_t>(f) * stride_; }
  // Distance between consecutive fields, in doubles: the size rounded up to whole cache lines plus three
  // more, so that fields never lie a power of two apart (which makes them compete for cache sets).
  std::size_t stride() const { return stride_; }
  double value(BatchField f, std::size_t i) const { return field(f)[i]; }

  // Point i in the reference types (for tests and per-point consumers).
  SurfaceSample sample(std::size_t i) const;
  GeometricAttributes attributes(std::size_t i) const;

 private:
  std::vector<double, CacheLineAllocator<double>> data_;
  std::size_t count_ = 0, stride_ = 0;
};

// Instruction sets the inner loops are built for; Best picks the widest the CPU supports. Avx2 includes
// FMA. The builds round differently (FMA or not, vector widths), all within the 1e-14 contract.
enum class BatchIsa { Best, Baseline, Avx2, Avx512 };
const char* batchIsaName(BatchIsa isa);

namespace detail {
struct BatchKernels;
}

// Batch evaluator prepared for one surface (span tables, kernel choice). It keeps a reference to the
// surface, which must outlive it. All methods are const and may run concurrently.
class NurbsBatchEvaluator {
 public:
  // isa: a set the CPU (or this build) lacks falls back to the widest one available.
  explicit NurbsBatchEvaluator(const NurbsSurface& surface, BatchIsa isa = BatchIsa::Best);

  // out[first + i] = attributes at (u[i], v[i]) for i < u.size(); u and v have the same size and out holds
  // at least first + u.size() points. threads <= 0: hardware concurrency.
  void evaluate(std::span<const double> u, std::span<const double> v, AttributeBatch& out, std::size_t first = 0,
                int threads = 1) const;

  // Tensor grid: out[first + j * us.size() + i] = attributes at (us[i], vs[j]) (u index fastest, as the
  // control net). us and vs may be in any order; sorted values give the best reuse.
  void evaluateGrid(std::span<const double> us, std::span<const double> vs, AttributeBatch& out, std::size_t first = 0,
                    int threads = 1) const;

  const NurbsSurface& surface() const { return surface_; }
  // Whether a degree-specialised tensor-product loop serves this surface (else the generic loop).
  bool specialised() const;
  // The instruction set in use.
  BatchIsa isa() const;

  // Span table: a uniform bucket grid over the domain whose buckets name the first span they overlap.
  struct SpanTable {
    const std::vector<double>* knots = nullptr;
    int degree = 0, last = 0;  // last = control point count - 1
    double lo = 0, hi = 0, bucketsPerUnit = 0;
    std::vector<int> firstSpan;
    // What the kernels read instead of firstSpan: the span at the bucket's start (span[0]), the next knot
    // value (split) and the span from there on (span[1]), so that a bucket holding one knot needs no
    // search and no branch (span[t >= split]).
    struct Bucket {
      double split;
      int span[2];
    };
    std::vector<Bucket> buckets;
    // Same result as findKnotSpan(*knots, degree, last, t). Inline: it runs once per point and direction.
    int find(double t) const {
      if (!(t > lo && t < hi)) return findKnotSpan(*knots, degree, last, t);  // ends and NaN: the reference
      const double* k = knots->data();
      const auto bucket = static_cast<std::size_t>((t - lo) * bucketsPerUnit);
      int s = firstSpan[bucket < firstSpan.size() ? bucket : firstSpan.size() - 1];
      // The bucket start is rounded, so step back if it overshot; then forward to the largest s with
      // knots[s] <= t, which is what findKnotSpan's upper_bound returns inside the domain.
      while (k[s] > t) --s;
      s += (s < last) & (k[s + 1] <= t);
      while (s < last && k[s + 1] <= t) ++s;
      return s;
    }
  };

 private:
  const NurbsSurface& surface_;
  SpanTable spansU_, spansV_;
  const detail::BatchKernels* kernels_;
};

// Convenience wrappers that prepare an evaluator for one call.
void evaluateNurbsBatch(const NurbsSurface& surface, std::span<const double> u, std::span<const double> v,
                        AttributeBatch& out, int threads = 1);
void evaluateNurbsGrid(const NurbsSurface& surface, std::span<const double> us, std::span<const double> vs,
                       AttributeBatch& out, int threads = 1);

}  // namespace ab
