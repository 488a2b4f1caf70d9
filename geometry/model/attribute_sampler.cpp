#include "geometry/model/attribute_sampler.h"

#include "base/parallel_for.h"

#include <algorithm>
#include <memory>
#include <vector>

namespace ab {
namespace {

// Points per block: large enough to fill the batch evaluator's chunks, small enough to spread over threads.
constexpr std::size_t kBlock = 512, kPointsPerThread = 512;

struct Block {
  std::size_t first = 0, count = 0;
};

// A million-face model's records, face objects and per-face data are cache misses per point, one after the
// other: fetched ahead instead, each step a few points before the one that reads what it fetched: the face
// record, then its surface object, then the surface's own stages (Surface::prefetch).
constexpr int kPrefetchStages = 5;
constexpr std::size_t kAhead[kPrefetchStages] = {12, 9, 6, 4, 2};  // points ahead (measured on BM_SubdivLimit)

void prefetchAhead(const SurfaceModel& model, std::span<const SurfaceLocation> at, std::size_t i, int stage) {
  if (i >= at.size()) return;
  const SurfaceLocation& l = at[i];
  const ModelFace& record = model.faces[static_cast<std::size_t>(l.face)];
  if (stage == 0)
    __builtin_prefetch(&record);
  else if (stage == 1)
    __builtin_prefetch(record.surface.get());
  else
    record.surface->prefetch(stage - 2, l.u, l.v);
}

}  // namespace

void evaluateAttributes(const SurfaceModel& model, std::span<const SurfaceLocation> where, int threads,
                        const AttributeSink& sink, EvaluationPath path) {
  // Blocks of up to kBlock consecutive locations, over as many faces as they hold: a million-face mesh with a
  // few points per face would otherwise be a block, a thread hand-over and a sink call per face.
  std::vector<Block> blocks;
  for (std::size_t k = 0; k < where.size(); k += kBlock) blocks.push_back({k, std::min(kBlock, where.size() - k)});
  // About a thousand points (0.2 us each) are not worth waking a helper for.
  parallelForShared(blocks.size(), where.size() < 2 * kPointsPerThread ? 1 : threads, 1, [&](std::size_t b) {
    const Block& block = blocks[b];
    const std::span<const SurfaceLocation> at = where.subspan(block.first, block.count);
    // Scratch kept per thread (a B-rep model has many small blocks).
    thread_local std::vector<GeometricAttributes> values;
    thread_local std::vector<double> u, v;
    values.resize(block.count);
    // Each run of one face through its batch evaluator (made for the run: a few pointers, no per-model table
    // of evaluators a million faces long), or point by point; the runs ahead prefetched.
    for (std::size_t first = 0, last = 0; first < block.count; first = last) {
      for (int stage = 0; stage < kPrefetchStages; ++stage) prefetchAhead(model, at, first + kAhead[stage], stage);
      const std::size_t face = static_cast<std::size_t>(at[first].face);
      for (last = first + 1; last < block.count && at[last].face == at[first].face;) ++last;
      const std::span<GeometricAttributes> out(values.data() + first, last - first);
      const Surface& surface = *model.faces[face].surface;
      bool batched = false;
      if (path == EvaluationPath::Batch) {
        u.resize(out.size()), v.resize(out.size());
        for (std::size_t i = 0; i < out.size(); ++i) {
          u[i] = at[first + i].u;
          v[i] = at[first + i].v;
        }
        batched = surface.evaluateBatch(u, v, out);
      }
      if (!batched)
        for (std::size_t i = 0; i < out.size(); ++i)
          out[i] = computeAttributes(surface.evaluate(at[first + i].u, at[first + i].v));
    }
    sink(block.first, values);
  });
}

}  // namespace ab
