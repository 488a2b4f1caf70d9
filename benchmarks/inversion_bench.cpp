// Point inversion (closest point on the surface) of points near a bicubic rational 10 x 10 patch: ours
// (ClosestPointFinder: Embree point query on the tessellation + exact Newton) against OpenCASCADE's
// GeomAPI_ProjectPointOnSurf, each prepared once per run (our finder with its tessellation, OCCT's Init on
// the surface and its bounds) and then queried per point. The points are S(u,v) + d N with random (u,v)
// and |d| <= 0.05; both must report the same distance. BM_PointInversionThroughput: ours alone at 1M
// points (OCCT would take minutes there).
#include "base/parallel_for.h"
#include "benchmarks/bench_common.h"
#include "geometry/analysis/closest_point.h"
#include "tests/geometry/occt_peer.h"
#include "tests/geometry/test_surfaces.h"

#include <GeomAPI_ProjectPointOnSurf.hxx>

#include <cmath>
#include <memory>
#include <random>

namespace ab::bench {
namespace {

struct InversionInputs {
  std::shared_ptr<NurbsSurface> surface;
  std::vector<glm::dvec3> points;
};

InversionInputs inversionInputs(std::size_t n) {
  test::RandomSurfaceSpec spec;
  spec.countU = spec.countV = 10;
  spec.maxMultiplicity = 1;
  InversionInputs in{std::make_shared<NurbsSurface>(test::makeRandomSurface(1033, spec)), {}};
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> offset(-0.05, 0.05);
  for (const auto& [u, v] : test::randomParameters(in.surface->domain(), static_cast<int>(n), 77)) {
    const SurfaceSample s = in.surface->evaluate(u, v);
    in.points.push_back(s.p + offset(rng) * glm::normalize(glm::cross(s.su, s.sv)));
  }
  return in;
}

// withPeer: also run OCCT once on the first 64 points and compare the distances.
void inversion(benchmark::State& state, bool ours, bool withPeer) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const InversionInputs in = inversionInputs(n);
  SurfaceModel model;
  model.addFace(in.surface);
  const ClosestPointFinder finder(model);
  const Handle(Geom_BSplineSurface) occt = test::toOcctSurface(*in.surface);
  const ParamDomain d = in.surface->domain();
  std::vector<double> distance(n), occtDistance(n);
  const std::size_t workers = static_cast<std::size_t>(threads);
  auto runOurs = [&](std::vector<double>& out) {
    parallelFor(workers, threads, [&](std::size_t w) {
      for (std::size_t i = n * w / workers; i < n * (w + 1) / workers; ++i) {
        const std::optional<ClosestPoint> c = finder.find(in.points[i]);
        out[i] = c ? c->distance : std::nan("");
      }
    });
  };
  auto runOcct = [&](std::vector<double>& out) {
    parallelFor(workers, threads, [&](std::size_t w) {
      GeomAPI_ProjectPointOnSurf projector;
      projector.Init(occt, d.u0, d.u1, d.v0, d.v1);
      for (std::size_t i = n * w / workers; i < n * (w + 1) / workers; ++i) {
        projector.Perform(gp_Pnt(in.points[i].x, in.points[i].y, in.points[i].z));
        out[i] = projector.NbPoints() > 0 ? projector.LowerDistance() : std::nan("");
      }
    });
  };
  runOurs(distance);
  if (withPeer) runOcct(occtDistance);
  for (std::size_t i = 0; withPeer && i < std::min<std::size_t>(n, 64); ++i)
    if (!(std::abs(distance[i] - occtDistance[i]) < 1e-6)) {
      reportMismatch("inversion: point " + std::to_string(i) + " distance " + std::to_string(distance[i]) +
                     " vs OCCT " + std::to_string(occtDistance[i]));
      break;
    }
  for (auto _ : state) {
    if (ours)
      runOurs(distance);
    else
      runOcct(distance);
    benchmark::DoNotOptimize(distance.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(n));
  state.counters["threads"] = threads;
}

}  // namespace

void registerInversionBenchmarks(const BenchConfig& config) {
  for (bool ours : {true, false}) {
    auto* b = benchmark::RegisterBenchmark(ours ? "BM_PointInversion/ours" : "BM_PointInversion/occt",
                                           [ours](benchmark::State& s) { inversion(s, ours, true); });
    b->ArgNames({"n", "threads"})->UseRealTime()->Unit(benchmark::kMillisecond);
    for (int t : kThreadCounts) b->Args({config.smoke ? 16 : 4096, t});
  }
  auto* b = benchmark::RegisterBenchmark("BM_PointInversionThroughput/ours",
                                         [](benchmark::State& s) { inversion(s, true, false); });
  b->ArgNames({"n", "threads"})->UseRealTime()->Unit(benchmark::kMillisecond);
  for (int t : kThreadCounts) b->Args({config.smoke ? 64 : 1'000'000, t});
}

}  // namespace ab::bench
