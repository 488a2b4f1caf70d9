// attrblocks_bench: one binary, every case with its OpenCASCADE peer where OCCT can do the same work
// (BM_<Case>/ours/... and BM_<Case>/occt/...). `--smoke` registers tiny sizes for the CTest smoke run;
// all other arguments are Google Benchmark's (--benchmark_filter, --benchmark_out, --benchmark_min_time).
// The GPU suite of scripts/run-gpu.sh (with the render library): `--gpu-suite [--results-md FILE]` runs only
// its frames (gpu_bench.cpp), `--accuracy DIR` writes the compute-shader accuracy table (gpu_accuracy.cpp),
// `--gl-info FILE` the GL vendor, renderer and version; `--data DIR` is where the suite's files are
// (default: the source tree's tests/data).
#include "benchmarks/bench_common.h"
#if defined(AB_BENCH_RENDER)
#include "benchmarks/gpu_report.h"
#include "benchmarks/render_cases.h"
#endif
#include "geometry/nurbs/nurbs_batch.h"

#include <Standard_Version.hxx>

#include "base/parallel_for.h"

#include <malloc.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>

namespace ab::bench {
namespace {

std::mutex& mismatchMutex() {
  static std::mutex m;
  return m;
}
std::vector<std::string>& mismatches() {
  static std::vector<std::string> list;
  return list;
}

}  // namespace

void reportMismatch(const std::string& what) {
  std::lock_guard<std::mutex> lock(mismatchMutex());
  mismatches().push_back(what);
}

bool anyMismatch() {
  std::lock_guard<std::mutex> lock(mismatchMutex());
  return !mismatches().empty();
}

namespace {

// Control for the thread-scaling numbers: an embarrassingly parallel arithmetic loop (no memory traffic)
// on 1 and 2 threads. On a shared machine its 2-thread speed-up is what any code could get at that time.
void parallelControl(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const std::int64_t steps = state.range(1);
  std::vector<double> sums(static_cast<std::size_t>(threads));
  const double cpu0 = processCpuSeconds();
  for (auto _ : state) {
    parallelFor(static_cast<std::size_t>(threads), threads, [&](std::size_t w) {
      double x = 1.0;
      for (std::int64_t i = 0; i < steps; ++i) x = x * 0.999999 + 1e-7;
      sums[w] = x;
    });
    benchmark::DoNotOptimize(sums.data());
  }
  state.SetItemsProcessed(state.iterations() * steps * threads);
  state.counters["items_per_cpu_second"] =
      static_cast<double>(state.iterations() * steps * threads) / std::max(processCpuSeconds() - cpu0, 1e-9);
}

}  // namespace

void registerControlBenchmarks(const BenchConfig& config) {
  auto* b = benchmark::RegisterBenchmark("BM_ParallelControl/spin", parallelControl);
  b->ArgNames({"threads", "steps"})->UseRealTime()->Unit(benchmark::kMillisecond);
  for (int t : kThreadCounts) b->Args({t, config.smoke ? 1000 : 20'000'000});
}

}  // namespace ab::bench

namespace {

// Which kernel build the batch evaluator picks on this CPU, and the OCCT version, for the report.
void addContext() {
  using namespace ab;
  const NurbsSurface bilinear(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
  benchmark::AddCustomContext("batch_isa", batchIsaName(NurbsBatchEvaluator(bilinear).isa()));
  benchmark::AddCustomContext("occt_version", OCC_VERSION_COMPLETE);
}

#if defined(AB_BENCH_RENDER)
// Only the GPU suite's cases; with `resultsMd`, one Markdown row per case goes there as it finishes.
int runGpuSuite(const ab::bench::BenchConfig& config, const std::string& resultsMd, int argc, char** argv) {
  ab::bench::registerGpuSuite(config);
  addContext();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (resultsMd.empty()) {
    benchmark::RunSpecifiedBenchmarks();
  } else {
    ab::bench::MarkdownRowReporter reporter(resultsMd);
    benchmark::RunSpecifiedBenchmarks(&reporter);
  }
  benchmark::Shutdown();
  return 0;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  using namespace ab;
  // The render frames allocate their read-back images anew (about 18 MB per 1080p frame). With glibc's dynamic
  // mmap and trim thresholds that memory went back to the kernel after every frame in some processes and not
  // in others, depending on what had run before: BM_RenderFrame/fill cost 50-60 ms of CPU per frame when run
  // alone or first (page faults on the main thread) and 8 ms after the scene frames. Fixed thresholds keep
  // it in the heap, so every benchmark of a run, the control included, sees the same allocator.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  ab::bench::BenchConfig config;
  std::string glInfo, accuracy, resultsMd;
  bool gpuSuite = false;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const bool hasValue = i + 1 < argc;
    if (std::strcmp(argv[i], "--smoke") == 0)
      config.smoke = true;
    else if (std::strcmp(argv[i], "--gpu-suite") == 0)
      gpuSuite = true;
    else if (std::strcmp(argv[i], "--data") == 0 && hasValue)
      config.dataDir = argv[++i];
    else if (std::strcmp(argv[i], "--gl-info") == 0 && hasValue)
      glInfo = argv[++i];
    else if (std::strcmp(argv[i], "--accuracy") == 0 && hasValue)
      accuracy = argv[++i];
    else if (std::strcmp(argv[i], "--results-md") == 0 && hasValue)
      resultsMd = argv[++i];
    else
      argv[kept++] = argv[i];
  }
  argc = kept;
#if defined(AB_BENCH_RENDER)
  // The GPU suite's modes (scripts/run-gpu.sh): GL strings, the accuracy table, or only the suite's frames.
  if (!glInfo.empty()) return ab::bench::writeGlInfo(glInfo);
  if (!accuracy.empty()) return ab::bench::runAccuracy(config, accuracy);
  if (gpuSuite) return runGpuSuite(config, resultsMd, argc, argv);
#else
  if (gpuSuite || !glInfo.empty() || !accuracy.empty()) {
    std::fprintf(stderr, "attrblocks_bench: built without the render library (no GPU suite)\n");
    return 2;
  }
#endif
  ab::bench::registerControlBenchmarks(config);
  ab::bench::registerNurbsBenchmarks(config);
  ab::bench::registerSubdivBenchmarks(config);
  ab::bench::registerInversionBenchmarks(config);
  ab::bench::registerTessellationBenchmarks(config);
  ab::bench::registerProductBenchmarks(config);
  ab::bench::registerFieldBenchmarks(config);
#if defined(AB_BENCH_RENDER)
  ab::bench::registerRenderBenchmarks(config);
  ab::bench::registerEditBenchmarks(config);
  ab::bench::registerPickBenchmarks(config);
#endif
  addContext();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (ab::bench::anyMismatch()) {
    for (const std::string& m : ab::bench::mismatches()) std::fprintf(stderr, "cross-check failed: %s\n", m.c_str());
    return 1;
  }
  return 0;
}
