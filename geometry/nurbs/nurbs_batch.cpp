#include "geometry/nurbs/nurbs_batch.h"

#include "base/parallel_for.h"
#include "geometry/nurbs/internal/nurbs_batch_kernels.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

namespace ab {

const char* batchIsaName(BatchIsa isa) {
  switch (isa) {
    case BatchIsa::Best:
      return "best";
    case BatchIsa::Baseline:
      return "baseline";
    case BatchIsa::Avx2:
      return "avx2";
    case BatchIsa::Avx512:
      return "avx512";
  }
  return "?";
}

void AttributeBatch::resize(std::size_t count) {
  count_ = count;
  stride_ = (count + 7) / 8 * 8 + 24;
  data_.assign(stride_ * kBatchFieldCount, 0.0);
}

SurfaceSample AttributeBatch::sample(std::size_t i) const {
  auto vec = [&](BatchField x) {
    const int f = static_cast<int>(x);
    return glm::dvec3(value(x, i), value(static_cast<BatchField>(f + 1), i), value(static_cast<BatchField>(f + 2), i));
  };
  SurfaceSample s;
  s.p = vec(BatchField::Px);
  s.su = vec(BatchField::SuX);
  s.sv = vec(BatchField::SvX);
  s.suu = vec(BatchField::SuuX);
  s.suv = vec(BatchField::SuvX);
  s.svv = vec(BatchField::SvvX);
  return s;
}

GeometricAttributes AttributeBatch::attributes(std::size_t i) const {
  GeometricAttributes a;
  a.point = glm::dvec3(value(BatchField::Px, i), value(BatchField::Py, i), value(BatchField::Pz, i));
  a.normal = glm::dvec3(value(BatchField::NormalX, i), value(BatchField::NormalY, i), value(BatchField::NormalZ, i));
  a.su = value(BatchField::LenSu, i);
  a.sv = value(BatchField::LenSv, i);
  a.suv = value(BatchField::LenSuv, i);
  a.suu = value(BatchField::LenSuu, i);
  a.svv = value(BatchField::LenSvv, i);
  a.n = value(BatchField::N, i);
  a.K = value(BatchField::K, i);
  a.H = value(BatchField::H, i);
  a.k1 = value(BatchField::K1, i);
  a.k2 = value(BatchField::K2, i);
  return a;
}

namespace {

NurbsBatchEvaluator::SpanTable makeSpanTable(const std::vector<double>& knots, int degree, int count) {
  NurbsBatchEvaluator::SpanTable t;
  t.knots = &knots;
  t.degree = degree;
  t.last = count - 1;
  t.lo = knots[degree];
  t.hi = knots[count];
  // Buckets no wider than half the narrowest span hold at most one knot, so find() steps at most once
  // (without a loop branch to mispredict); very uneven knots cap the table and find() walks further.
  double narrowest = t.hi - t.lo;
  for (int i = degree; i < count; ++i)
    if (knots[i + 1] > knots[i]) narrowest = std::min(narrowest, knots[i + 1] - knots[i]);
  const int buckets = static_cast<int>(std::clamp(std::ceil(2.0 * (t.hi - t.lo) / narrowest), 16.0, 65536.0));
  t.bucketsPerUnit = buckets / (t.hi - t.lo);
  t.firstSpan.resize(buckets);
  t.buckets.resize(buckets);
  for (int b = 0; b < buckets; ++b) {
    const int before = findKnotSpan(knots, degree, t.last, t.lo + (t.hi - t.lo) * b / buckets);
    t.firstSpan[b] = before;
    const double split = before < t.last ? knots[before + 1] : t.hi;
    t.buckets[b] = {split, {before, findKnotSpan(knots, degree, t.last, split)}};
  }
  return t;
}

// The widest kernel build that is at most `wanted` and that the CPU runs.
const detail::BatchKernels& pickKernels(BatchIsa wanted) {
#if defined(AB_BATCH_X86_KERNELS)
  const bool any = wanted == BatchIsa::Best;
  if ((any || wanted == BatchIsa::Avx512) && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512vl"))
    return detail::batchKernelsAvx512();
  if ((any || wanted != BatchIsa::Baseline) && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    return detail::batchKernelsAvx2();
#else
  (void)wanted;
#endif
  return detail::batchKernelsBaseline();
}

// Runs `work` on `threads` threads, the calling thread being one of them, over the items [0, count) in blocks
// of `block` (base/parallel_for.h's parallelForShared: kept helper threads, each with its own share of the
// blocks, stealing from the others' when it runs out, so that a thread that started late or runs slower
// simply takes fewer blocks). Every item writes its own outputs, so the results do not depend on who computes
// what.
template <class Work>
void shareWork(std::size_t count, std::size_t block, int threads, const AttributeBatch& out, const Work& work) {
  const std::size_t blocks = (count + block - 1) / block;
  const std::size_t wanted = threads > 0 ? static_cast<std::size_t>(threads) : hardwareThreads();
  const std::size_t workers = std::max<std::size_t>(1, std::min(blocks, wanted));
  // Non-temporal stores skip the read-for-ownership of each output line. Measured on the benchmark
  // machine (316 x 316 grid, 25 MB out) they pay once several threads share the memory bus (2 threads:
  // 69 instead of 59 M points/s) and cost a single thread (38 instead of 53), so only that case streams.
  constexpr std::size_t kStreamBytes = std::size_t{16} << 20;
  const bool stream = workers > 1 && out.size() * kBatchFieldCount * sizeof(double) > kStreamBytes;
  parallelForShared(blocks, static_cast<int>(workers), 1,
                    [&](std::size_t b) { work(b * block, std::min(count, (b + 1) * block), stream); });
}

}  // namespace

NurbsBatchEvaluator::NurbsBatchEvaluator(const NurbsSurface& surface, BatchIsa isa)
    : surface_(surface),
      spansU_(makeSpanTable(surface.knotsU(), surface.degreeU(), surface.countU())),
      spansV_(makeSpanTable(surface.knotsV(), surface.degreeV(), surface.countV())),
      kernels_(&pickKernels(isa)) {}

bool NurbsBatchEvaluator::specialised() const { return kernels_->specialised(surface_.degreeU(), surface_.degreeV()); }
BatchIsa NurbsBatchEvaluator::isa() const { return kernels_->isa; }

void NurbsBatchEvaluator::evaluate(std::span<const double> u, std::span<const double> v, AttributeBatch& out,
                                   std::size_t first, int threads) const {
  // Blocks of 16 chunks (1024 points): whole chunks, so no two threads share one, and few enough
  // counter updates not to matter.
  shareWork(std::min(u.size(), v.size()), 16 * detail::kBatchTile, threads, out,
            [&](std::size_t b, std::size_t e, bool stream) {
              kernels_->scattered(surface_, spansU_, spansV_, u.data() + b, v.data() + b, e - b, out, first + b,
                                  stream);
            });
}

void NurbsBatchEvaluator::evaluateGrid(std::span<const double> us, std::span<const double> vs, AttributeBatch& out,
                                       std::size_t first, int threads) const {
  const std::size_t t = detail::kBatchTile, tilesU = (us.size() + t - 1) / t, tilesV = (vs.size() + t - 1) / t;
  // Tiles column by column: threads then work on tiles above one another, which share no output cache
  // lines, rather than side by side, which share a line at every row of their common edge.
  shareWork(tilesU * tilesV, 1, threads, out, [&](std::size_t k, std::size_t, bool stream) {
    const std::size_t ti = k / tilesV, tj = k % tilesV;
    kernels_->tile(surface_, spansU_, spansV_, us, vs, ti * t, std::min(us.size(), (ti + 1) * t), tj * t,
                   std::min(vs.size(), (tj + 1) * t), out, first, stream);
  });
}

void evaluateNurbsBatch(const NurbsSurface& surface, std::span<const double> u, std::span<const double> v,
                        AttributeBatch& out, int threads) {
  NurbsBatchEvaluator(surface).evaluate(u, v, out, 0, threads);
}

void evaluateNurbsGrid(const NurbsSurface& surface, std::span<const double> us, std::span<const double> vs,
                       AttributeBatch& out, int threads) {
  NurbsBatchEvaluator(surface).evaluateGrid(us, vs, out, 0, threads);
}

namespace {

// NurbsSurface::batchEvaluator: the batch evaluator behind the Surface question, on one thread per call
// (callers share blocks of points between threads themselves), with its scratch kept per thread.
class NurbsAttributeBatch final : public BatchAttributeEvaluator {
 public:
  explicit NurbsAttributeBatch(const NurbsSurface& surface) : batch_(surface) {}
  void evaluate(std::span<const double> u, std::span<const double> v,
                std::span<GeometricAttributes> out) const override {
    thread_local AttributeBatch values;
    values.resize(u.size());
    batch_.evaluate(u, v, values);
    for (std::size_t i = 0; i < u.size(); ++i) out[i] = values.attributes(i);
  }

 private:
  NurbsBatchEvaluator batch_;
};

}  // namespace

std::unique_ptr<BatchAttributeEvaluator> NurbsSurface::batchEvaluator() const {
  return std::make_unique<NurbsAttributeBatch>(*this);
}

}  // namespace ab
