// Full geometric attributes of NURBS surfaces (P, Su, Sv, Suu, Suv, Svv, unit normal, derivative lengths,
// |Su x Sv|, K, H, k1, k2), ours against OpenCASCADE on identical inputs and into identical output
// (an AttributeBatch, structure of arrays):
//  - ours: NurbsBatchEvaluator::evaluate (scattered) and ::evaluateGrid (grid, span and basis reuse);
//  - occt: GeomLProp_SLProps::SetParameters per point (which evaluates Geom_BSplineSurface::D2, BSplSLib)
//    followed by its normal and curvature queries; on grids also per point, OCCT has no grid evaluator.
// Surfaces are seeded random 10 x 10 rational nets with simple random knots (tests/geometry/test_surfaces).
// Before timing, each case compares both results at the first points and fails the run if they disagree.
#include "base/parallel_for.h"
#include "benchmarks/bench_common.h"
#include "geometry/nurbs/nurbs_batch.h"
#include "tests/geometry/occt_peer.h"
#include "tests/geometry/test_surfaces.h"

#include <GeomLProp_SLProps.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace ab::bench {
namespace {

NurbsSurface benchSurface(int p, int q) {
  test::RandomSurfaceSpec spec;
  spec.degreeU = p;
  spec.degreeV = q;
  spec.countU = 10;
  spec.countV = 10;
  spec.rational = true;
  spec.maxMultiplicity = 1;
  return test::makeRandomSurface(1000 + 10 * p + q, spec);
}

void put(AttributeBatch& out, BatchField f, std::size_t i, const gp_XYZ& x) {
  out.field(f)[i] = x.X();
  out.field(static_cast<BatchField>(static_cast<int>(f) + 1))[i] = x.Y();
  out.field(static_cast<BatchField>(static_cast<int>(f) + 2))[i] = x.Z();
}

// The OpenCASCADE peer: the same fields for points [begin, end) into out[begin, end).
void occtRange(const Handle(Geom_BSplineSurface) & surface, const double* u, const double* v, std::size_t begin,
               std::size_t end, AttributeBatch& out) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  GeomLProp_SLProps props(surface, 2, 1e-12);
  for (std::size_t i = begin; i < end; ++i) {
    props.SetParameters(u[i], v[i]);
    const gp_Vec &su = props.D1U(), &sv = props.D1V(), &suu = props.D2U(), &suv = props.DUV(), &svv = props.D2V();
    put(out, BatchField::Px, i, props.Value().XYZ());
    put(out, BatchField::SuX, i, su.XYZ());
    put(out, BatchField::SvX, i, sv.XYZ());
    put(out, BatchField::SuuX, i, suu.XYZ());
    put(out, BatchField::SuvX, i, suv.XYZ());
    put(out, BatchField::SvvX, i, svv.XYZ());
    out.field(BatchField::LenSu)[i] = su.Magnitude();
    out.field(BatchField::LenSv)[i] = sv.Magnitude();
    out.field(BatchField::LenSuv)[i] = suv.Magnitude();
    out.field(BatchField::LenSuu)[i] = suu.Magnitude();
    out.field(BatchField::LenSvv)[i] = svv.Magnitude();
    out.field(BatchField::N)[i] = su.Crossed(sv).Magnitude();
    const bool normal = props.IsNormalDefined();
    put(out, BatchField::NormalX, i, normal ? props.Normal().XYZ() : gp_XYZ(kNaN, kNaN, kNaN));
    const bool curvature = normal && props.IsCurvatureDefined();
    out.field(BatchField::K)[i] = curvature ? props.GaussianCurvature() : kNaN;
    out.field(BatchField::H)[i] = curvature ? props.MeanCurvature() : kNaN;
    out.field(BatchField::K1)[i] = curvature ? props.MaxCurvature() : kNaN;
    out.field(BatchField::K2)[i] = curvature ? props.MinCurvature() : kNaN;
  }
}

void occtEvaluate(const Handle(Geom_BSplineSurface) & surface, const std::vector<double>& u,
                  const std::vector<double>& v, AttributeBatch& out, int threads) {
  const std::size_t n = u.size(), workers = static_cast<std::size_t>(threads);
  parallelFor(workers, threads, [&](std::size_t w) {
    occtRange(surface, u.data(), v.data(), n * w / workers, n * (w + 1) / workers, out);
  });
}

// Ours and OCCT's at the first `count` points must agree to rounding: position, normal, K, and H up to
// OCCT's sign convention (its mean curvature follows its normal, as ours does, but check |H| only).
void crossCheck(const std::string& name, const AttributeBatch& ours, const AttributeBatch& occt, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    const GeometricAttributes a = ours.attributes(i), b = occt.attributes(i);
    const double scale = 1.0 + std::abs(b.k1) + std::abs(b.k2);
    const bool ok = glm::length(a.point - b.point) < 1e-9 && glm::length(a.normal - b.normal) < 1e-8 &&
                    std::abs(a.K - b.K) < 1e-7 * scale * scale &&
                    std::abs(std::abs(a.H) - std::abs(b.H)) < 1e-7 * scale && std::abs(a.n - b.n) < 1e-9 * (1.0 + b.n);
    if (!ok) {
      reportMismatch(name + ": point " + std::to_string(i) + " K " + std::to_string(a.K) + " vs " +
                     std::to_string(b.K) + ", H " + std::to_string(a.H) + " vs " + std::to_string(b.H));
      return;
    }
  }
}

struct Inputs {
  NurbsSurface surface;
  Handle(Geom_BSplineSurface) occt;
  std::vector<double> u, v;    // every point (scattered, or the grid expanded)
  std::vector<double> us, vs;  // grid lines (grid cases only)
};

Inputs makeInputs(int p, int q, std::size_t points, std::size_t gridSide) {
  Inputs in{benchSurface(p, q), {}, {}, {}, {}, {}};
  in.occt = test::toOcctSurface(in.surface);
  const ParamDomain d = in.surface.domain();
  if (gridSide == 0) {
    for (const auto& [u, v] : test::randomParameters(d, static_cast<int>(points), 42)) {
      in.u.push_back(u);
      in.v.push_back(v);
    }
    return in;
  }
  for (std::size_t i = 0; i < gridSide; ++i) {
    in.us.push_back(d.u0 + (d.u1 - d.u0) * static_cast<double>(i) / static_cast<double>(gridSide - 1));
    in.vs.push_back(d.v0 + (d.v1 - d.v0) * static_cast<double>(i) / static_cast<double>(gridSide - 1));
  }
  for (double v : in.vs)
    for (double u : in.us) {
      in.u.push_back(u);
      in.v.push_back(v);
    }
  return in;
}

// One case: args p, q, n (points, or grid side when grid), threads.
void runCase(benchmark::State& state, bool ours, bool grid) {
  const int p = static_cast<int>(state.range(0)), q = static_cast<int>(state.range(1));
  const std::size_t size = static_cast<std::size_t>(state.range(2));
  const int threads = static_cast<int>(state.range(3));
  const Inputs in = makeInputs(p, q, grid ? 0 : size, grid ? size : 0);
  const std::size_t n = in.u.size();
  const NurbsBatchEvaluator evaluator(in.surface);
  auto runOurs = [&](AttributeBatch& out) {
    if (grid)
      evaluator.evaluateGrid(in.us, in.vs, out, 0, threads);
    else
      evaluator.evaluate(in.u, in.v, out, 0, threads);
  };
  {
    // Cross-check on a spread-out subset (up to 16 x 16 grid lines, or the first 256 points).
    Inputs sub{benchSurface(p, q), in.occt, {}, {}, {}, {}};
    const std::size_t stride = grid ? std::max<std::size_t>(1, size / 16) : 1;
    for (std::size_t i = 0; grid && i < size; i += stride) {
      sub.us.push_back(in.us[i]);
      sub.vs.push_back(in.vs[i]);
    }
    for (double v : sub.vs)
      for (double u : sub.us) {
        sub.u.push_back(u);
        sub.v.push_back(v);
      }
    if (!grid) {
      sub.u.assign(in.u.begin(), in.u.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(n, 256)));
      sub.v.assign(in.v.begin(), in.v.begin() + static_cast<std::ptrdiff_t>(sub.u.size()));
    }
    AttributeBatch a(sub.u.size()), b(sub.u.size());
    const NurbsBatchEvaluator e(sub.surface);
    if (grid)
      e.evaluateGrid(sub.us, sub.vs, a, 0, threads);
    else
      e.evaluate(sub.u, sub.v, a, 0, threads);
    occtEvaluate(in.occt, sub.u, sub.v, b, threads);
    const std::string what = std::string(grid ? "grid" : "random") + " p=" + std::to_string(p) +
                             " q=" + std::to_string(q) + " size=" + std::to_string(size);
    crossCheck(what, a, b, sub.u.size());
  }
  AttributeBatch out(n);
  const double cpu0 = processCpuSeconds();
  for (auto _ : state) {
    if (ours)
      runOurs(out);
    else
      occtEvaluate(in.occt, in.u, in.v, out, threads);
    benchmark::DoNotOptimize(out.field(BatchField::K));
    benchmark::ClobberMemory();
  }
  const double items = static_cast<double>(state.iterations()) * static_cast<double>(n);
  state.counters["items_per_cpu_second"] = items / std::max(processCpuSeconds() - cpu0, 1e-9);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(n));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(n) *
                          static_cast<int64_t>(sizeof(double) * kBatchFieldCount));
  state.counters["threads"] = threads;
  state.counters["points"] = static_cast<double>(n);
  state.counters["specialised"] = evaluator.specialised() ? 1 : 0;
}

void registerCase(const std::string& name, bool grid, const std::vector<std::vector<int64_t>>& args) {
  for (bool ours : {true, false}) {
    auto* b = benchmark::RegisterBenchmark((name + (ours ? "/ours" : "/occt")).c_str(),
                                           [ours, grid](benchmark::State& s) { runCase(s, ours, grid); });
    b->ArgNames({"p", "q", grid ? "side" : "n", "threads"})->UseRealTime()->Unit(benchmark::kMillisecond);
    for (const auto& a : args) b->Args(a);
  }
}

}  // namespace

void registerNurbsBenchmarks(const BenchConfig& config) {
  const int64_t points = config.smoke ? 200 : 65536, side = config.smoke ? 20 : 316;
  const std::vector<std::pair<int, int>> degrees = {{1, 1}, {1, 3}, {2, 2}, {3, 3}, {4, 4}, {5, 5}, {6, 6}};
  std::vector<std::vector<int64_t>> random, grid, randomSizes, gridSizes;
  for (const auto& [p, q] : degrees)
    for (int t : kThreadCounts) {
      random.push_back({p, q, points, t});
      grid.push_back({p, q, side, t});
    }
  // Problem-size sweeps (bicubic, one thread) for the log-log plot.
  for (int64_t n :
       config.smoke ? std::vector<int64_t>{64} : std::vector<int64_t>{1024, 4096, 16384, 65536, 262144, 1048576})
    randomSizes.push_back({3, 3, n, 1});
  for (int64_t s : config.smoke ? std::vector<int64_t>{8} : std::vector<int64_t>{32, 64, 128, 256, 512, 1000})
    gridSizes.push_back({3, 3, s, 1});
  registerCase("BM_NurbsRandom", false, random);
  registerCase("BM_NurbsGrid", true, grid);
  registerCase("BM_NurbsRandomSize", false, randomSizes);
  registerCase("BM_NurbsGridSize", true, gridSizes);
}

}  // namespace ab::bench
