// Subdivision limit evaluation (exact P and derivatives through the model's OpenSubdiv patch tables, then
// computeAttributes) at random (face, s, t) on a Catmull-Clark control mesh of about 10k (k = 41) and 1M
// (k = 409) quads with extraordinary vertices: a cube whose faces are split into k x k quads (6 k^2 faces,
// eight valence-3 corners), pushed onto the unit sphere. OpenCASCADE has no subdivision surfaces; the peer
// is OpenSubdiv's own pipeline at the same points (BM_SubdivLimit/osd, subdiv_osd_bench.cpp).
#include "base/parallel_for.h"
#include "benchmarks/bench_common.h"
#include "geometry/model/attribute_sampler.h"
#include "geometry/model/attributes.h"
#include "geometry/subdiv/subdiv_surface.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <random>

namespace ab::bench {

ControlMesh cubeSphere(int k) {
  ControlMesh m;
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](std::array<int, 3> c) {
    auto [it, added] = index.try_emplace(c, static_cast<int>(m.points.size()));
    if (added) m.points.push_back(glm::normalize(glm::dvec3(c[0], c[1], c[2]) * (2.0 / k) - 1.0));
    return it->second;
  };
  // Each cube face: fixed axis a at 0 or k, the other two axes b, c spanning it; orientation outward.
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
          auto at = [&](int x, int y) {
            std::array<int, 3> p{};
            p[a] = side * k;
            p[b] = x;
            p[c] = y;
            return vertex(p);
          };
          const int q[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
          m.faceSizes.push_back(4);
          if (side == 1)
            m.faceVertices.insert(m.faceVertices.end(), {q[0], q[1], q[2], q[3]});
          else
            m.faceVertices.insert(m.faceVertices.end(), {q[0], q[3], q[2], q[1]});
        }
    }
  return m;
}

// The seeded (face, s, t) of BM_SubdivLimit, ours and its OpenSubdiv twin alike; sorted: the same points in
// face order (stable), as the product's bulk paths hand them over (runs of points per face).
std::vector<SurfaceLocation> limitPoints(int faces, std::size_t n, bool sorted) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> face(0, faces - 1);
  std::uniform_real_distribution<double> st(0.0, 1.0);
  std::vector<SurfaceLocation> at(n);
  for (SurfaceLocation& l : at) l = {face(rng), st(rng), st(rng)};
  if (sorted)
    std::stable_sort(at.begin(), at.end(),
                     [](const SurfaceLocation& a, const SurfaceLocation& b) { return a.face < b.face; });
  return at;
}

// The timed loop of both: `run` evaluates all n points, `out` is what it writes.
void timeLimitRuns(benchmark::State& state, const std::function<void()>& run, const void* out, std::size_t n,
                   std::size_t faces, int threads) {
  for (auto _ : state) {
    run();
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(n));
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["threads"] = threads;
}

namespace {

void subdivLimit(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const std::size_t n = static_cast<std::size_t>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const bool sorted = state.range(3) != 0;
  const SurfaceModel model = buildSubdivModel(cubeSphere(k), SubdivScheme::Catmark);
  const std::vector<SurfaceLocation> at = limitPoints(static_cast<int>(model.faces.size()), n, sorted);
  std::vector<GeometricAttributes> out(n);
  const std::size_t workers = static_cast<std::size_t>(threads);
  // Scattered points: SubdivFace::evaluate + computeAttributes per point. Sorted: the bulk path,
  // evaluateAttributes through each face's batch evaluator.
  auto run = [&] {
    if (sorted) {
      evaluateAttributes(model, at, threads, [&](std::size_t first, std::span<const GeometricAttributes> values) {
        std::copy(values.begin(), values.end(), out.begin() + static_cast<std::ptrdiff_t>(first));
      });
      return;
    }
    parallelFor(workers, threads, [&](std::size_t w) {
      for (std::size_t i = n * w / workers; i < n * (w + 1) / workers; ++i)
        out[i] = computeAttributes(model.faces[at[i].face].surface->evaluate(at[i].u, at[i].v));
    });
  };
  run();
  // The limit of this mesh lies close to the unit sphere: a cheap guard against evaluating garbage.
  for (std::size_t i = 0; i < std::min<std::size_t>(n, 64); ++i)
    if (!(glm::length(out[i].point) > 0.8 && glm::length(out[i].point) < 1.0 + 1e-9)) {
      reportMismatch("subdiv limit: point off the sphere, |P| = " + std::to_string(glm::length(out[i].point)));
      break;
    }
  timeLimitRuns(state, run, out.data(), n, model.faces.size(), threads);
}

}  // namespace

void registerSubdivOsdBenchmarks(const BenchConfig& config);  // subdiv_osd_bench.cpp

void registerSubdivBenchmarks(const BenchConfig& config) {
  auto* b = benchmark::RegisterBenchmark("BM_SubdivLimit/ours", subdivLimit);
  b->ArgNames({"k", "n", "threads", "sorted"})->UseRealTime()->Unit(benchmark::kMillisecond);
  // k = 41: 6 * 41^2 = 10086 faces; sorted 1: the same points in face order, through the batch path.
  for (int sorted : {0, 1})
    for (int t : kThreadCounts) b->Args({config.smoke ? 3 : 41, config.smoke ? 100 : 65536, t, sorted});
  if (!config.smoke)
    for (int sorted : {0, 1}) b->Args({409, 65536, 1, sorted});  // 6 * 409^2 = 1003686 faces
  registerSubdivOsdBenchmarks(config);
}

}  // namespace ab::bench
