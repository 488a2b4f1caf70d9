// Tessellation of a 200-face model: ours (Tessellation, with all ten attributes per vertex) against
// OpenCASCADE's BRepMesh_IncrementalMesh (the mesh alone) on the same faces and the same absolute
// chordal tolerance. The model is synthetic so that the benchmark needs no file: 200 seeded random
// bicubic rational 10 x 10 patches (tests/geometry/test_surfaces), each an untrimmed face, for OCCT one
// TopoDS_Face per patch in a compound. The two meshers place vertices differently, so the triangle counts
// are reported next to the times (counters "triangles").
#include "benchmarks/bench_common.h"
#include "geometry/tessellation/tessellation.h"
#include "io/cad_reader.h"
#include "tests/geometry/occt_peer.h"
#include "tests/geometry/test_surfaces.h"
#include "tests/io/mesh_welding.h"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>

#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

namespace ab::bench {
namespace {

// Model units: the patches span about [-1,1]^2 x [-0.5,0.5].
constexpr double kTolerance = 5e-2;

std::vector<NurbsSurface> patches(int count) {
  std::vector<NurbsSurface> out;
  test::RandomSurfaceSpec spec;
  spec.countU = spec.countV = 10;
  spec.maxMultiplicity = 1;
  for (int k = 0; k < count; ++k) out.push_back(test::makeRandomSurface(5000 + static_cast<std::uint64_t>(k), spec));
  return out;
}

void tessellateOurs(benchmark::State& state) {
  const int faces = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
  SurfaceModel model;
  for (NurbsSurface& s : patches(faces)) model.addFace(std::make_shared<NurbsSurface>(std::move(s)));
  TessellationOptions options;
  options.chordalTolerance = kTolerance;
  options.threads = threads;
  const std::vector<Attribute> attributes(kAllAttributes.begin(), kAllAttributes.end());
  std::size_t triangles = 0, vertices = 0;
  for (auto _ : state) {
    Tessellation t(model, attributes, options);
    triangles = t.triangleCount();
    vertices = t.vertexCount();
    benchmark::DoNotOptimize(t.positions().data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * faces);
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["threads"] = threads;
}

void tessellateOcct(benchmark::State& state) {
  const int faces = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (const NurbsSurface& s : patches(faces)) {
    const ParamDomain d = s.domain();
    builder.Add(compound, BRepBuilderAPI_MakeFace(test::toOcctSurface(s), d.u0, d.u1, d.v0, d.v1, 1e-7).Face());
  }
  std::size_t triangles = 0;
  for (auto _ : state) {
    state.PauseTiming();
    BRepTools::Clean(compound);  // drop the previous iteration's triangulation
    state.ResumeTiming();
    // OCCT's mesher runs faces in parallel on all cores or on one; 2 threads here is "parallel".
    BRepMesh_IncrementalMesh mesh(compound, kTolerance, false, 0.5, threads > 1);
    benchmark::DoNotOptimize(mesh.IsDone());
  }
  for (TopExp_Explorer e(compound, TopAbs_FACE); e.More(); e.Next()) {
    TopLoc_Location location;
    const Handle(Poly_Triangulation) t = BRep_Tool::Triangulation(TopoDS::Face(e.Current()), location);
    if (!t.IsNull()) triangles += static_cast<std::size_t>(t->NbTriangles());
  }
  if (triangles == 0) reportMismatch("tessellation: OCCT produced no triangles");
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * faces);
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["threads"] = threads;
}

// The watertight B-rep path on a real part: tests/data/as1_pe_203.stp (a STEP assembly, 160 faces, planes
// and cylinders, every edge shared), ours with all ten attributes against BRepMesh_IncrementalMesh at the
// same deflection (1e-3 of the bounding-box diagonal, our default; BRepMesh's angular deflection 0.5, its
// default). Counters: triangles, and the naked edge length of each mesh welded at 1e-7 of the model size
// (cracks plus the model's open boundary; 0 for a closed part).
// A larger part (not in the repository: e.g. ../shared/data/11752.stp, 1018 faces) is measured the same way
// as BM_TessellateBrepLarge when the environment variable AB_BENCH_LARGE_STEP names it.
const std::string kBrepFile = std::string(AB_SOURCE_DIR) + "/tests/data/as1_pe_203.stp";

void tessellateBrepOurs(benchmark::State& state, const std::string& file) {
  const int threads = static_cast<int>(state.range(0));
  const SurfaceModel model = readCadFileInProcess(file);
  const double diagonal = test::facesDiagonal(test::readOcctFaces(file));
  TessellationOptions options;
  options.chordalTolerance = 1e-3 * diagonal;
  options.threads = threads;
  const std::vector<Attribute> attributes(kAllAttributes.begin(), kAllAttributes.end());
  std::optional<Tessellation> last;
  for (auto _ : state) {
    // Dropping the previous mesh is not timed, as BRepMesh's BRepTools::Clean is not (below).
    state.PauseTiming();
    last.reset();
    state.ResumeTiming();
    last.emplace(model, attributes, options);
    benchmark::DoNotOptimize(last->positions().data());
  }
  test::Soup soup{last->positions(), {}};
  for (std::size_t k = 0; k < last->triangles().size(); k += 3)
    soup.triangles.push_back({last->triangles()[k], last->triangles()[k + 1], last->triangles()[k + 2]});
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * last->triangleCount()));
  state.counters["faces"] = static_cast<double>(model.faces.size());
  state.counters["triangles"] = static_cast<double>(last->triangleCount());
  state.counters["naked_length"] = test::nakedEdgeLength(soup, 1e-7 * diagonal);
  state.counters["threads"] = threads;
}

void tessellateBrepOcct(benchmark::State& state, const std::string& file) {
  const int threads = static_cast<int>(state.range(0));
  const std::vector<TopoDS_Face> faces = test::readOcctFaces(file);
  const double diagonal = test::facesDiagonal(faces);
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (const TopoDS_Face& f : faces) builder.Add(compound, f);
  for (auto _ : state) {
    state.PauseTiming();
    BRepTools::Clean(compound);
    state.ResumeTiming();
    BRepMesh_IncrementalMesh mesh(compound, 1e-3 * diagonal, false, 0.5, threads > 1);
    benchmark::DoNotOptimize(mesh.IsDone());
  }
  const test::Soup soup = test::brepMeshSoup(faces, std::vector<bool>(faces.size(), true), 0.0, false);
  if (soup.triangles.empty()) reportMismatch("tessellation: OCCT produced no triangles on the B-rep part");
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * soup.triangles.size()));
  state.counters["faces"] = static_cast<double>(faces.size());
  state.counters["triangles"] = static_cast<double>(soup.triangles.size());
  state.counters["naked_length"] = test::nakedEdgeLength(soup, 1e-7 * diagonal);
  state.counters["threads"] = threads;
}

}  // namespace

void registerTessellationBenchmarks(const BenchConfig& config) {
  const int faces = config.smoke ? 1 : 200;
  for (auto [name, fn] :
       {std::pair{"BM_Tessellate/ours", &tessellateOurs}, std::pair{"BM_Tessellate/occt", &tessellateOcct}}) {
    auto* b = benchmark::RegisterBenchmark(name, fn);
    b->ArgNames({"faces", "threads"})->UseRealTime()->Unit(benchmark::kMillisecond);
    for (int t : kThreadCounts) b->Args({faces, t});
  }
  std::vector<std::pair<std::string, std::string>> parts{{"BM_TessellateBrep", kBrepFile}};
  if (const char* large = std::getenv("AB_BENCH_LARGE_STEP"); large && *large && !config.smoke)
    parts.emplace_back("BM_TessellateBrepLarge", large);
  for (const auto& [prefix, file] : parts)
    for (auto [side, fn] : {std::pair{"/ours", &tessellateBrepOurs}, std::pair{"/occt", &tessellateBrepOcct}}) {
      auto* b = benchmark::RegisterBenchmark((prefix + side).c_str(), fn, file);
      // CPU: the whole process's (both sides' helper threads included), so that at 2 threads it shows the
      // work done, not the calling thread's share.
      b->ArgNames({"threads"})->UseRealTime()->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
      for (int t : kThreadCounts) b->Args({t});
    }
}

}  // namespace ab::bench
