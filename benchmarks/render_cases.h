#pragma once
// The frame cases of render_bench.cpp that other benchmark files register with their own models and sizes
// (gpu_bench.cpp: the GPU measurement suite of scripts/run-gpu.sh).
#include "benchmarks/bench_common.h"
#include "render/gl_context.h"

#include <benchmark/benchmark.h>
#include "geometry/model/surface_model.h"

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ab::bench {

// A headless GL context for the benchmark `what`, or null after marking the run skipped and reported.
std::unique_ptr<GlContext> openContext(benchmark::State& state, const char* what);
// A scene of a side x side lens array over the ten geometric attributes (each at least once from side 4).
std::string sceneText(int side, bool exact, bool inFloat);
// One viewport frame of `model` through SceneRenderer, read back: range(0) exact (1) or interpolated (0),
// range(1) the side of the lens array, range(2) exact in float (1) or double (0).
void renderFrame(benchmark::State& state, int width, int height, const SurfaceModel& model);
// The bare control: glClear, two full-screen triangles with 16 varyings, glReadPixels into a preallocated
// buffer.
void fillFrame(benchmark::State& state, int width, int height);

// The surface kinds of the GPU suite, by name, built (or loaded from config.dataDir) when called:
// gpu_bench.cpp.
std::vector<std::pair<std::string, std::function<SurfaceModel()>>> gpuSuiteModels(const BenchConfig& config);
// The GPU suite's frames (attrblocks_bench --gpu-suite) and its accuracy table (--accuracy DIR; returns the
// exit status): gpu_bench.cpp, gpu_accuracy.cpp.
void registerGpuSuite(const BenchConfig& config);
int runAccuracy(const BenchConfig& config, const std::string& dir);

}  // namespace ab::bench
