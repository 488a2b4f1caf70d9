#pragma once
// Shared pieces of attrblocks_bench: the run configuration (full sizes or the tiny smoke-test sizes),
// the registration hooks of each benchmark file, and a failure flag that turns disagreement between our
// results and OpenCASCADE's into a non-zero exit status (so the smoke test checks more than "it runs").
#include "geometry/subdiv/subdiv_surface.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace ab::bench {

struct BenchConfig {
  bool smoke = false;                                 // tiny sizes: every case runs once, quickly (CTest)
  std::string dataDir = AB_SOURCE_DIR "/tests/data";  // --data DIR: the files the GPU suite loads
};

// Called from main() before benchmark::Initialize; each file registers its cases.
void registerControlBenchmarks(const BenchConfig& config);  // bench_main.cpp
void registerNurbsBenchmarks(const BenchConfig& config);
void registerSubdivBenchmarks(const BenchConfig& config);
void registerTessellationBenchmarks(const BenchConfig& config);
void registerInversionBenchmarks(const BenchConfig& config);
void registerProductBenchmarks(const BenchConfig& config);  // product_bench.cpp
void registerFieldBenchmarks(const BenchConfig& config);    // field_bench.cpp
void registerRenderBenchmarks(const BenchConfig& config);   // only with AB_BENCH_RENDER (render library built)
void registerEditBenchmarks(const BenchConfig& config);     // only with AB_BENCH_RENDER
void registerPickBenchmarks(const BenchConfig& config);     // only with AB_BENCH_RENDER

// Records a failed cross-check (printed at the end; main returns 1).
// A Catmull-Clark cage of the unit sphere: a cube with k x k quads per side projected onto the sphere
// (extraordinary vertices of valence 3 at the cube's corners); subdiv_bench.cpp.
ControlMesh cubeSphere(int k);

void reportMismatch(const std::string& what);
bool anyMismatch();

// CPU seconds used by the whole process (all threads) so far. Google Benchmark's cpu_time covers the main
// thread only; items per process CPU-second show whether extra threads do extra work or just wait.
// AB_EGL_DEVICE set (scripts/bench --gpu): EGL devices before Mesa's surfaceless platform, as the app passes
// it on (render/gl_context.h: render reads no environment).
inline bool eglDevicesFirst() {
  const char* s = std::getenv("AB_EGL_DEVICE");
  return s != nullptr && *s != '\0';
}

inline double processCpuSeconds() {
  rusage r{};
  getrusage(RUSAGE_SELF, &r);
  return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

// Thread counts the cases run with.
inline const std::vector<int> kThreadCounts = {1, 2};

}  // namespace ab::bench
