// The product's bulk evaluation paths, each timed through the batch evaluator (what the product runs) and
// point by point through Surface::evaluate (the path it replaced), on the 200 seeded bicubic rational
// 10 x 10 patches of BM_Tessellate:
//  - BM_TessellateVertices: the attribute time of BM_Tessellate, evaluateAttributes at every vertex
//    (face, u, v) of the tessellation that BM_Tessellate/ours builds;
//  - BM_ExportGrid: `attrblocks export --grid 64,64` of 10 of the patches (writeGridCsv into memory),
//    round-trip number formatting included (it dominates: 15 numbers per point).
// Both paths give the same bits (tests/geometry/tessellation/tessellation_test.cpp, tests/io/export_test.cpp).
#include "benchmarks/bench_common.h"
#include "geometry/model/attribute_sampler.h"
#include "geometry/tessellation/tessellation.h"
#include "io/export_formats.h"
#include "tests/geometry/test_surfaces.h"

#include <memory>
#include <sstream>

namespace ab::bench {
namespace {

SurfaceModel patchModel(int faces) {
  SurfaceModel model;
  test::RandomSurfaceSpec spec;
  spec.countU = spec.countV = 10;
  spec.maxMultiplicity = 1;
  for (int k = 0; k < faces; ++k)
    model.addFace(std::make_shared<NurbsSurface>(test::makeRandomSurface(5000 + static_cast<std::uint64_t>(k), spec)));
  return model;
}

EvaluationPath pathOf(const benchmark::State& state) {
  return state.range(2) != 0 ? EvaluationPath::Batch : EvaluationPath::Scalar;
}

void tessellateVertices(benchmark::State& state) {
  const int faces = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
  const SurfaceModel model = patchModel(faces);
  TessellationOptions options;
  options.chordalTolerance = 5e-2;  // BM_Tessellate's
  const Tessellation t(model, {}, options);
  std::vector<SurfaceLocation> where(t.vertexCount());
  for (std::size_t i = 0; i < where.size(); ++i) where[i] = {t.faceIds()[i], t.u()[i], t.v()[i]};
  std::vector<double> k1(where.size());
  for (auto _ : state) {
    evaluateAttributes(
        model, where, threads,
        [&](std::size_t first, std::span<const GeometricAttributes> values) {
          for (std::size_t j = 0; j < values.size(); ++j) k1[first + j] = values[j].k1;
        },
        pathOf(state));
    benchmark::DoNotOptimize(k1.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * where.size()));
  state.counters["vertices"] = static_cast<double>(where.size());
  state.counters["threads"] = threads;
}

void exportGrid(benchmark::State& state) {
  const int faces = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
  const SurfaceModel model = patchModel(faces);
  const std::vector<Attribute> attributes(kAllAttributes.begin(), kAllAttributes.end());
  constexpr int kGrid = 64;
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::ostringstream out;
    writeGridCsv(model, attributes, kGrid, kGrid, out, threads, pathOf(state));
    bytes = out.str().size();
    benchmark::DoNotOptimize(bytes);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * faces * kGrid * kGrid);
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["threads"] = threads;
}

}  // namespace

void registerProductBenchmarks(const BenchConfig& config) {
  for (auto [name, fn, faces] : {std::tuple{"BM_TessellateVertices", &tessellateVertices, config.smoke ? 1 : 200},
                                 std::tuple{"BM_ExportGrid", &exportGrid, config.smoke ? 1 : 10}}) {
    for (int batch : {0, 1}) {
      const std::string full = std::string(name) + (batch ? "/batch" : "/scalar");
      auto* b = benchmark::RegisterBenchmark(full.c_str(), fn);
      b->ArgNames({"faces", "threads", "batch"})->UseRealTime()->Unit(benchmark::kMillisecond);
      for (int t : kThreadCounts) b->Args({faces, t, batch});
    }
  }
}

}  // namespace ab::bench
