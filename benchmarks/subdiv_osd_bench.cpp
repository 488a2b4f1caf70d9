// BM_SubdivLimit's OpenSubdiv twin (BM_SubdivLimit/osd): OpenSubdiv's own pipeline on the same cube-sphere
// control mesh (subdiv_bench.cpp's cubeSphere) and the same seeded (face, s, t): Far::TopologyRefiner,
// adaptive Far::PatchTable (level 6, Gregory-basis end caps, double precision, as ours), Far::PatchMap, then
// per point FindPatch + PatchTable::EvaluateBasis and the sums of P and its first and second derivatives
// over the patch's control points. Ours (BM_SubdivLimit/ours) does the same and computeAttributes on top.
// sorted 1: the same points in face order for both (ours then through the batch path).
#include "base/parallel_for.h"
#include "benchmarks/bench_common.h"
#include "geometry/subdiv/subdiv_surface.h"

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <glm/geometric.hpp>

#include <functional>
#include <memory>

namespace ab::bench {

// subdiv_bench.cpp: the mesh, the points and the timed loop of BM_SubdivLimit.
ControlMesh cubeSphere(int k);
std::vector<SurfaceLocation> limitPoints(int faces, std::size_t n, bool sorted);
void timeLimitRuns(benchmark::State& state, const std::function<void()>& run, const void* out, std::size_t n,
                   std::size_t faces, int threads);

namespace {

namespace osd = OpenSubdiv;

struct OsdPoint {
  glm::dvec3 p{0.0};
  void Clear() { p = glm::dvec3(0.0); }
  void AddWithWeight(const OsdPoint& src, double w) { p += w * src.p; }
};

struct OsdLimit {
  std::unique_ptr<const osd::Far::PatchTable> table;
  std::unique_ptr<const osd::Far::PatchMap> map;
  std::vector<OsdPoint> points;
};

OsdLimit buildOsd(const ControlMesh& mesh) {
  osd::Far::TopologyDescriptor desc;
  desc.numVertices = static_cast<int>(mesh.points.size());
  desc.numFaces = static_cast<int>(mesh.faceSizes.size());
  desc.numVertsPerFace = mesh.faceSizes.data();
  desc.vertIndicesPerFace = mesh.faceVertices.data();
  osd::Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(osd::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using Factory = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;
  std::unique_ptr<osd::Far::TopologyRefiner> refiner(
      Factory::Create(desc, Factory::Options(osd::Sdc::SCHEME_CATMARK, sdc)));
  osd::Far::PatchTableFactory::Options options(6);
  options.SetEndCapType(osd::Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
  options.SetPatchPrecision<double>();
  options.useInfSharpPatch = true;
  refiner->RefineAdaptive(options.GetRefineAdaptiveOptions());
  OsdLimit out;
  out.table.reset(osd::Far::PatchTableFactory::Create(*refiner, options));
  const int refined = refiner->GetNumVerticesTotal();
  out.points.resize(static_cast<size_t>(refined + out.table->GetNumLocalPoints()));
  for (size_t i = 0; i < mesh.points.size(); ++i) out.points[i].p = mesh.points[i];
  osd::Far::PrimvarRefinerReal<double> primvars(*refiner);
  OsdPoint* src = out.points.data();
  for (int level = 1; level <= refiner->GetMaxLevel(); ++level) {
    OsdPoint* dst = src + refiner->GetLevel(level - 1).GetNumVertices();
    primvars.Interpolate(level, src, dst);
    src = dst;
  }
  if (out.table->GetNumLocalPoints() > 0)
    out.table->GetLocalPointStencilTable<double>()->UpdateValues(out.points.data(), out.points.data() + refined);
  out.map = std::make_unique<const osd::Far::PatchMap>(*out.table);
  return out;
}

struct OsdSample {
  glm::dvec3 d[6];
};

OsdSample evaluateOsd(const OsdLimit& limit, int face, double s, double t) {
  OsdSample r{};
  const osd::Far::PatchTable::PatchHandle* h = limit.map->FindPatch(face, s, t);
  if (h == nullptr) return r;
  double w[6][20];
  limit.table->EvaluateBasis(*h, s, t, w[0], w[1], w[2], w[3], w[4], w[5]);
  const osd::Far::ConstIndexArray cvs = limit.table->GetPatchVertices(*h);
  for (int c = 0; c < cvs.size(); ++c)
    for (int k = 0; k < 6; ++k) r.d[k] += w[k][c] * limit.points[static_cast<size_t>(cvs[c])].p;
  return r;
}

void subdivLimitOsd(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const std::size_t n = static_cast<std::size_t>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const bool sorted = state.range(3) != 0;
  const ControlMesh mesh = cubeSphere(k);
  const OsdLimit limit = buildOsd(mesh);
  // The same seeded points as BM_SubdivLimit/ours (quads: face = ptex face, (s,t) = ptex (u,v)).
  const std::vector<SurfaceLocation> at = limitPoints(static_cast<int>(mesh.faceSizes.size()), n, sorted);
  std::vector<OsdSample> out(n);
  const std::size_t workers = static_cast<std::size_t>(threads);
  auto run = [&] {
    parallelFor(workers, threads, [&](std::size_t w) {
      for (std::size_t i = n * w / workers; i < n * (w + 1) / workers; ++i)
        out[i] = evaluateOsd(limit, at[i].face, at[i].u, at[i].v);
    });
  };
  run();
  // Cross-check against ours at the first points: the same surface to rounding.
  const SurfaceModel model = buildSubdivModel(mesh, SubdivScheme::Catmark);
  for (std::size_t i = 0; i < std::min<std::size_t>(n, 64); ++i) {
    const SurfaceSample s = model.faces[at[i].face].surface->evaluate(at[i].u, at[i].v);
    if (!(glm::length(s.p - out[i].d[0]) < 1e-12 && glm::length(s.suu - out[i].d[3]) < 1e-8)) {
      reportMismatch("subdiv limit: OpenSubdiv twin disagrees with ours at point " + std::to_string(i));
      break;
    }
  }
  timeLimitRuns(state, run, out.data(), n, mesh.faceSizes.size(), threads);
}

}  // namespace

void registerSubdivOsdBenchmarks(const BenchConfig& config) {
  auto* b = benchmark::RegisterBenchmark("BM_SubdivLimit/osd", subdivLimitOsd);
  b->ArgNames({"k", "n", "threads", "sorted"})->UseRealTime()->Unit(benchmark::kMillisecond);
  for (int sorted : {0, 1})
    for (int t : kThreadCounts) b->Args({config.smoke ? 3 : 41, config.smoke ? 100 : 65536, t, sorted});
  if (!config.smoke)
    for (int sorted : {0, 1}) b->Args({409, 65536, 1, sorted});  // 6 * 409^2 = 1003686 faces
}

}  // namespace ab::bench
