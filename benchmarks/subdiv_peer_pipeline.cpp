// The peer of issue 25's cost-growth table (scripts/subdiv-growth, BENCHMARKS.md): OpenSubdiv's own pipeline
// on a control mesh OBJ, timed phase by phase, against which `attrblocks render`, `info` and `pick` of the same
// file are compared. It reads the OBJ's `v` and `f` lines (plain C++ parsing, no attrblocks code), builds a
// Far::TopologyRefiner (Catmull-Clark; Loop for all-triangle meshes, as ours), refines adaptively to level 6 and
// builds the adaptive Far::PatchTable with our options (Gregory-basis end caps, double precision, infinitely
// sharp patches), interpolates the refined and local points, builds the Far::PatchMap and evaluates 2 limit
// points per face with first and second derivatives (PatchTable::EvaluateBasis). One JSON line on stdout.
//   subdiv_peer_pipeline MESH.obj
//   subdiv_peer_pipeline --torus NU NV OUT.obj   writes a bumpy torus of NU x NV quads (no timing)
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace osd = OpenSubdiv;

struct Point {
  double x = 0, y = 0, z = 0;
  void Clear() { x = y = z = 0; }
  void AddWithWeight(const Point& p, double w) {
    x += w * p.x;
    y += w * p.y;
    z += w * p.z;
  }
};

struct Mesh {
  std::vector<Point> points;
  std::vector<int> sizes, indices;
};

// `v x y z` and `f a b c ...` (a/b/c forms: the vertex index only; negative: relative), nothing else.
Mesh readObj(const char* path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(std::string("cannot read ") + path);
  Mesh m;
  std::string line, word;
  while (std::getline(in, line)) {
    if (line.size() < 2 || line[1] != ' ' || (line[0] != 'v' && line[0] != 'f')) continue;
    std::istringstream s(line.substr(2));
    if (line[0] == 'v') {
      Point p;
      s >> p.x >> p.y >> p.z;
      m.points.push_back(p);
      continue;
    }
    int n = 0;
    while (s >> word) {
      const int i = std::atoi(word.c_str());
      m.indices.push_back(i < 0 ? static_cast<int>(m.points.size()) + i : i - 1);
      ++n;
    }
    m.sizes.push_back(n);
  }
  return m;
}

void writeTorus(int nu, int nv, const char* path) {
  std::ofstream out(path);
  char buf[96];
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * M_PI * i / nu, b = 2 * M_PI * j / nv;
      const double r = 0.35 + 0.03 * std::sin(7 * a) * std::cos(5 * b), c = 1.0 + r * std::cos(b);
      std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", c * std::cos(a), c * std::sin(a), r * std::sin(b));
      out << buf;
    }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      auto at = [&](int di, int dj) { return 1 + (i + di) % nu + ((j + dj) % nv) * nu; };
      out << "f " << at(0, 0) << ' ' << at(1, 0) << ' ' << at(1, 1) << ' ' << at(0, 1) << '\n';
    }
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run(const char* path) {
  const auto t0 = std::chrono::steady_clock::now();
  const Mesh mesh = readObj(path);
  const double read = since(t0);
  osd::Far::TopologyDescriptor desc;
  desc.numVertices = static_cast<int>(mesh.points.size());
  desc.numFaces = static_cast<int>(mesh.sizes.size());
  desc.numVertsPerFace = mesh.sizes.data();
  desc.vertIndicesPerFace = mesh.indices.data();
  const bool triangles = std::all_of(mesh.sizes.begin(), mesh.sizes.end(), [](int n) { return n == 3; });
  osd::Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(osd::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using Factory = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;
  std::unique_ptr<osd::Far::TopologyRefiner> refiner(
      Factory::Create(desc, Factory::Options(triangles ? osd::Sdc::SCHEME_LOOP : osd::Sdc::SCHEME_CATMARK, sdc)));
  osd::Far::PatchTableFactory::Options options(6);
  options.SetEndCapType(osd::Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
  options.SetPatchPrecision<double>();
  options.useInfSharpPatch = true;
  refiner->RefineAdaptive(options.GetRefineAdaptiveOptions());
  std::unique_ptr<osd::Far::PatchTable> table(osd::Far::PatchTableFactory::Create(*refiner, options));
  const int refined = refiner->GetNumVerticesTotal();
  std::vector<Point> points(static_cast<size_t>(refined + table->GetNumLocalPoints()));
  std::copy(mesh.points.begin(), mesh.points.end(), points.begin());
  osd::Far::PrimvarRefinerReal<double> primvars(*refiner);
  Point* src = points.data();
  for (int level = 1; level <= refiner->GetMaxLevel(); ++level) {
    Point* dst = src + refiner->GetLevel(level - 1).GetNumVertices();
    primvars.Interpolate(level, src, dst);
    src = dst;
  }
  if (table->GetNumLocalPoints() > 0)
    table->GetLocalPointStencilTable<double>()->UpdateValues(points.data(), points.data() + refined);
  const osd::Far::PatchMap map(*table);
  const double prepare = since(t0) - read;
  const osd::Far::PtexIndices ptex(*refiner);
  double check = 0;
  for (int f = 0; f < desc.numFaces; ++f)
    for (double st : {0.25, 0.75}) {
      const osd::Far::PatchTable::PatchHandle* h = map.FindPatch(ptex.GetFaceId(f), st, triangles ? 0.2 : st);
      if (h == nullptr) continue;
      double w[6][20];
      table->EvaluateBasis(*h, st, triangles ? 0.2 : st, w[0], w[1], w[2], w[3], w[4], w[5]);
      const osd::Far::ConstIndexArray cvs = table->GetPatchVertices(*h);
      Point d[6];
      for (int c = 0; c < cvs.size(); ++c)
        for (int k = 0; k < 6; ++k) d[k].AddWithWeight(points[static_cast<size_t>(cvs[c])], w[k][c]);
      check += d[0].x + d[3].y;
    }
  const double total = since(t0);
  std::printf(
      "{\"faces\": %d, \"read_s\": %.3f, \"prepare_s\": %.3f, \"evaluate_s\": %.3f, \"total_s\": %.3f, "
      "\"check\": %.6g}\n",
      desc.numFaces, read, prepare, total - read - prepare, total, check);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 5 && std::string(argv[1]) == "--torus") {
      writeTorus(std::atoi(argv[2]), std::atoi(argv[3]), argv[4]);
      return 0;
    }
    if (argc == 2) return run(argv[1]);
    std::fprintf(stderr, "usage: subdiv_peer_pipeline MESH.obj | --torus NU NV OUT.obj\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "subdiv_peer_pipeline: %s\n", e.what());
  }
  return 2;
}
