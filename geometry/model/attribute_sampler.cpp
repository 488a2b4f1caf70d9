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

}  // namespace

void evaluateAttributes(const SurfaceModel& model, std::span<const SurfaceLocation> where, int threads,
                        const AttributeSink& sink, EvaluationPath path) {
  std::vector<Block> blocks;
  std::vector<std::unique_ptr<BatchAttributeEvaluator>> evaluators(model.faces.size());
  std::vector<char> prepared(model.faces.size(), 0);
  for (std::size_t k = 0; k < where.size(); ++k) {
    const std::size_t face = static_cast<std::size_t>(where[k].face);
    if (blocks.empty() || blocks.back().count == kBlock || where[blocks.back().first].face != where[k].face)
      blocks.push_back({k, 0});
    ++blocks.back().count;
    if (path == EvaluationPath::Batch && !prepared[face]) {
      prepared[face] = 1;
      evaluators[face] = model.faces[face].surface->batchEvaluator();
    }
  }
  // Blocks differ in size (a face's points end a block), so they are shared with stealing; below
  // about a thousand points (0.2 us each) a helper is not worth waking.
  parallelForShared(blocks.size(), where.size() < 2 * kPointsPerThread ? 1 : threads, 1, [&](std::size_t b) {
    const Block& block = blocks[b];
    const std::span<const SurfaceLocation> at = where.subspan(block.first, block.count);
    const std::size_t face = static_cast<std::size_t>(at.front().face);
    // Scratch kept per thread (a block per face: a B-rep model has many small ones).
    thread_local std::vector<GeometricAttributes> values;
    values.resize(block.count);
    if (const BatchAttributeEvaluator* batch = evaluators[face].get()) {
      thread_local std::vector<double> u, v;
      u.resize(block.count), v.resize(block.count);
      for (std::size_t i = 0; i < block.count; ++i) {
        u[i] = at[i].u;
        v[i] = at[i].v;
      }
      batch->evaluate(u, v, values);
    } else {
      const Surface& surface = *model.faces[face].surface;
      for (std::size_t i = 0; i < block.count; ++i) values[i] = computeAttributes(surface.evaluate(at[i].u, at[i].v));
    }
    sink(block.first, values);
  });
}

}  // namespace ab
