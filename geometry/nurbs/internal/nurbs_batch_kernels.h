#pragma once
// Private to nurbs_batch.cpp and nurbs_batch_kernels*.cpp: the batch evaluator's inner loops, compiled once
// per instruction set (baseline x86-64 / SSE2, AVX2, AVX-512) from nurbs_batch_kernels.inc, and chosen at
// run time from what the CPU supports. The contract is agreement with the reference path (NurbsSurface::
// evaluate + computeAttributes) to 1e-14 relative, so the builds contract a*b+c into FMA where the target
// has it (-ffp-contract=fast) and the kernels multiply by reciprocals.
#include "geometry/nurbs/nurbs_batch.h"

#include <cstddef>
#include <span>

namespace ab::detail {

struct BatchKernels {
  BatchIsa isa;
  // Whether the tensor product has a degree-specialised loop for (p, q).
  bool (*specialised)(int p, int q);
  // Points [0, count) of (u, v) into out[first ..]. stream: write with non-temporal stores.
  void (*scattered)(const NurbsSurface& s, const NurbsBatchEvaluator::SpanTable& su,
                    const NurbsBatchEvaluator::SpanTable& sv, const double* u, const double* v, std::size_t count,
                    AttributeBatch& out, std::size_t first, bool stream);
  // Grid tile: columns [i0, i1) of us and rows [j0, j1) of vs (at most kBatchTile each) into
  // out[first + j * us.size() + i].
  void (*tile)(const NurbsSurface& s, const NurbsBatchEvaluator::SpanTable& su,
               const NurbsBatchEvaluator::SpanTable& sv, std::span<const double> us, std::span<const double> vs,
               std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1, AttributeBatch& out, std::size_t first,
               bool stream);
};

inline constexpr std::size_t kBatchTile = 64;

const BatchKernels& batchKernelsBaseline();
#if defined(AB_BATCH_X86_KERNELS)
const BatchKernels& batchKernelsAvx2();
const BatchKernels& batchKernelsAvx512();
#endif

}  // namespace ab::detail
