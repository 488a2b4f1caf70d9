// attrblocks_bench: one binary, every case with its OpenCASCADE peer where OCCT can do the same work
// (BM_<Case>/ours/... and BM_<Case>/occt/...). `--smoke` registers tiny sizes for the CTest smoke run;
// all other arguments are Google Benchmark's (--benchmark_filter, --benchmark_out, --benchmark_min_time).
#include "benchmarks/bench_common.h"
#include "geometry/nurbs_batch.h"

#include <Standard_Version.hxx>

#include <cstdio>
#include <cstring>
#include <mutex>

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

}  // namespace ab::bench

int main(int argc, char** argv) {
  using namespace ab;
  ab::bench::BenchConfig config;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--smoke") == 0)
      config.smoke = true;
    else
      argv[kept++] = argv[i];
  }
  argc = kept;
  ab::bench::registerNurbsBenchmarks(config);
  ab::bench::registerSubdivBenchmarks(config);
  ab::bench::registerInversionBenchmarks(config);
  ab::bench::registerTessellationBenchmarks(config);
#if defined(AB_BENCH_RENDER)
  ab::bench::registerRenderBenchmarks(config);
#endif
  {
    // Which kernel build the batch evaluator picks on this CPU, for the report.
    const NurbsSurface bilinear(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
    benchmark::AddCustomContext("batch_isa", batchIsaName(NurbsBatchEvaluator(bilinear).isa()));
    benchmark::AddCustomContext("occt_version", OCC_VERSION_COMPLETE);
  }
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
