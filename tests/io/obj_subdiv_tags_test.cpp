// OpenSubdiv's tag lines in OBJ control meshes (io/obj_subdiv_tags.h): creases, corners, boundary
// interpolation and creasing method must reach the limit surface. The reference is OpenSubdiv's other
// evaluation path, Far (adaptive TopologyRefiner + PatchTable + PatchMap, double precision), fed from tags
// parsed here independently with the semantics of OpenSubdiv's own regression code (regression/common/
// far_utils.h); ours goes through Bfr. Both must agree at many points of every face to ~1e-10.
#include "base/input_error.h"
#include "geometry/subdiv/subdiv_surface.h"
#include "io/mesh_reader.h"
#include "io/model_loader.h"

#include <gtest/gtest.h>
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

namespace ab {
namespace {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

const std::string kData = AB_TEST_DATA_DIR;

// The reference's own reading of the tags: `t NAME NI/NF[/NS] ints floats strings`.
struct RefTags {
  std::vector<int> creaseVerts, cornerVerts;
  std::vector<float> creaseWeights, cornerWeights;
  Sdc::Options options;
};

RefTags readRefTags(const std::string& path) {
  RefTags r;
  r.options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);  // attrblocks' default
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ss(line);
    std::string t, name, counts;
    if (!(ss >> t) || t != "t") continue;
    ss >> name >> counts;
    int ni = 0, nf = 0, ns = 0;
    char slash;
    std::istringstream cs(counts);
    cs >> ni >> slash >> nf;
    if (cs >> slash) cs >> ns;
    std::vector<int> ints(ni);
    std::vector<float> floats(nf);
    std::vector<std::string> strings(ns);
    for (int& i : ints) ss >> i;
    for (float& f : floats) ss >> f;
    for (std::string& s : strings) ss >> s;
    if (name == "crease") {
      for (int j = 0; j + 1 < ni; j += 2) {
        r.creaseVerts.insert(r.creaseVerts.end(), {ints[j], ints[j + 1]});
        r.creaseWeights.push_back(nf > 1 ? floats[j / 2] : floats[0]);
      }
    } else if (name == "corner") {
      for (int j = 0; j < ni; ++j) {
        r.cornerVerts.push_back(ints[j]);
        r.cornerWeights.push_back(nf > 1 ? floats[j] : floats[0]);
      }
    } else if (name == "interpolateboundary") {
      const Sdc::Options::VtxBoundaryInterpolation modes[] = {Sdc::Options::VTX_BOUNDARY_NONE,
                                                              Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER,
                                                              Sdc::Options::VTX_BOUNDARY_EDGE_ONLY};
      r.options.SetVtxBoundaryInterpolation(modes[ints.at(0)]);
    }
  }
  return r;
}

struct Point3 {
  double x[3] = {0, 0, 0};
  void Clear(void* = nullptr) { x[0] = x[1] = x[2] = 0; }
  void AddWithWeight(const Point3& p, double w) {
    for (int k = 0; k < 3; ++k) x[k] += w * p.x[k];
  }
};

// Far's limit surface of a quad mesh: P, Du, Dv, Duu, Duv, Dvv at (face, u, v).
class FarReference {
 public:
  FarReference(const ControlMesh& mesh, const RefTags& tags, bool withTags) {
    Far::TopologyDescriptor desc;
    desc.numVertices = static_cast<int>(mesh.points.size());
    desc.numFaces = static_cast<int>(mesh.faceSizes.size());
    desc.numVertsPerFace = mesh.faceSizes.data();
    desc.vertIndicesPerFace = mesh.faceVertices.data();
    Sdc::Options options;
    options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    if (withTags) {
      desc.numCreases = static_cast<int>(tags.creaseWeights.size());
      desc.creaseVertexIndexPairs = tags.creaseVerts.data();
      desc.creaseWeights = tags.creaseWeights.data();
      desc.numCorners = static_cast<int>(tags.cornerWeights.size());
      desc.cornerVertexIndices = tags.cornerVerts.data();
      desc.cornerWeights = tags.cornerWeights.data();
      options = tags.options;
    }
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    refiner_.reset(Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, options)));
    Far::PatchTableFactory::Options patchOptions(6);
    patchOptions.SetPatchPrecision<double>();
    patchOptions.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
    patchOptions.useInfSharpPatch = true;
    // Far's default turns smooth boundary corners (valence 2, edge-only interpolation) into sharp regular
    // patches for compatibility; Bfr (and Sdc) keep them smooth.
    patchOptions.generateLegacySharpCornerPatches = false;
    refiner_->RefineAdaptive(patchOptions.GetRefineAdaptiveOptions());
    table_.reset(Far::PatchTableFactory::Create(*refiner_, patchOptions));
    const int refined = refiner_->GetNumVerticesTotal();
    points_.resize(static_cast<size_t>(refined + table_->GetNumLocalPoints()));
    for (size_t v = 0; v < mesh.points.size(); ++v)
      for (int k = 0; k < 3; ++k) points_[v].x[k] = mesh.points[v][k];
    Far::PrimvarRefinerReal<double> primvar(*refiner_);
    Point3* src = points_.data();
    for (int level = 1; level <= refiner_->GetMaxLevel(); ++level) {
      Point3* dst = src + refiner_->GetLevel(level - 1).GetNumVertices();
      primvar.Interpolate(level, src, dst);
      src = dst;
    }
    // PatchTable::ComputeLocalPointValues reads the stencils as float whatever their precision: use the double
    // table directly.
    if (table_->GetNumLocalPoints() > 0)
      table_->GetLocalPointStencilTable<double>()->UpdateValues(points_.data(), points_.data() + refined);
    map_ = std::make_unique<Far::PatchMap>(*table_);
  }

  SurfaceSample evaluate(int face, double u, double v) const {
    const Far::PatchTable::PatchHandle* h = map_->FindPatch(face, u, v);
    const glm::dvec3 zero(0.0);
    SurfaceSample s{zero, zero, zero, zero, zero, zero};
    if (!h) return s;
    double w[6][20];
    table_->EvaluateBasis(*h, u, v, w[0], w[1], w[2], w[3], w[4], w[5]);
    const Far::ConstIndexArray cvs = table_->GetPatchVertices(*h);
    glm::dvec3* out[6] = {&s.p, &s.su, &s.sv, &s.suu, &s.suv, &s.svv};
    for (int d = 0; d < 6; ++d)
      for (int c = 0; c < cvs.size(); ++c)
        for (int k = 0; k < 3; ++k) (*out[d])[k] += w[d][c] * points_[static_cast<size_t>(cvs[c])].x[k];
    return s;
  }

 private:
  std::unique_ptr<Far::TopologyRefiner> refiner_;
  std::unique_ptr<Far::PatchTable> table_;
  std::unique_ptr<Far::PatchMap> map_;
  std::vector<Point3> points_;
};

struct Deviation {
  double p = 0, d1 = 0, d2 = 0, d2Scale = 0;
};

// Largest differences over an 11 x 11 grid per face (ends inset a little: Far's patch map and Bfr split
// faces on the same lines, a point exactly on one may land in either patch).
Deviation compare(const SurfaceModel& model, const FarReference& far) {
  Deviation dev;
  constexpr int kN = 10;
  for (size_t f = 0; f < model.faces.size(); ++f)
    for (int j = 0; j <= kN; ++j)
      for (int i = 0; i <= kN; ++i) {
        const double u = 1e-3 + (1 - 2e-3) * i / kN, v = 1e-3 + (1 - 2e-3) * j / kN;
        const SurfaceSample a = model.faces[f].surface->evaluate(u, v);
        const SurfaceSample b = far.evaluate(static_cast<int>(f), u, v);
        dev.p = std::max(dev.p, glm::length(a.p - b.p));
        dev.d1 = std::max({dev.d1, glm::length(a.su - b.su), glm::length(a.sv - b.sv)});
        dev.d2 = std::max({dev.d2, glm::length(a.suu - b.suu), glm::length(a.suv - b.suv), glm::length(a.svv - b.svv)});
        dev.d2Scale = std::max({dev.d2Scale, glm::length(b.suu), glm::length(b.suv), glm::length(b.svv)});
      }
  return dev;
}

void expectMatchesFar(const std::string& path) {
  SCOPED_TRACE(path);
  const ControlMesh mesh = readControlMesh(path);
  const RefTags tags = readRefTags(path);
  const SurfaceModel model = loadModel(path);
  const Deviation withTags = compare(model, FarReference(mesh, tags, true));
  EXPECT_LT(withTags.p, 1e-10);
  EXPECT_LT(withTags.d1, 1e-10);
  EXPECT_LT(withTags.d2, 1e-9 * std::max(1.0, withTags.d2Scale));
  // The tags matter: without them Far's surface is far away (so the comparison above can fail).
  const Deviation smooth = compare(model, FarReference(mesh, tags, false));
  EXPECT_GT(smooth.p, 1e-3);
}

TEST(ObjSubdivTags, CreasedCubeMatchesFar) { expectMatchesFar(kData + "/catmark_cube_creases1.obj"); }

TEST(ObjSubdivTags, FractionalCreasesCornersEdgeOnlyBoundaryMatchFar) {
  expectMatchesFar(kData + "/catmark_grid_creases_corners.obj");
}

TEST(ObjSubdivTags, CountsAndOptionsReachTheMesh) {
  ObjTagReport report;
  const ControlMesh mesh = readControlMesh(kData + "/catmark_grid_creases_corners.obj", &report);
  EXPECT_EQ(report.creases, 4);
  EXPECT_EQ(report.corners, 2);
  EXPECT_TRUE(report.warnings.empty());
  EXPECT_EQ(mesh.creaseEdges, (std::vector<int>{5, 6, 6, 7, 7, 8, 12, 17}));
  EXPECT_EQ(mesh.creaseSharpness, (std::vector<float>{1.5f, 2.3f, 0.7f, 3.0f}));
  EXPECT_EQ(mesh.cornerVertices, (std::vector<int>{12, 4}));
  EXPECT_EQ(mesh.boundary, BoundaryInterpolation::EdgeOnly);
}

std::string writeFile(const std::string& name, const std::string& content) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "ab_obj_subdiv_tags_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

const char* kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";

TEST(ObjSubdivTags, MalformedTagsNameTheLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"t crease 2/1 0 2 1.0", "tag 'crease': (0, 2) is not an edge of the mesh"},
      {"t crease 2/1 0 9 1.0", "vertex index 9 out of range 0..3"},
      {"t crease 3/1 0 1 2 1.0", "pairs of vertex indices"},
      {"t crease 2/1 0 1", "announces 3 arguments, the line has 2"},
      {"t crease 2/1 0 1 -2", "negative sharpness"},
      {"t crease 2/1 0 1 x", "is not a number"},
      {"t corner 1/1 7 2.0", "vertex index 7 out of range"},
      {"t interpolateboundary 1/0 5", "0 (none), 1 (edges and corners), 2 (edges only)"},
      {"t creasemethod 0/0/1 sharp", "'sharp' is not normal or chaikin"},
      {"t crease two/1 0 1 1.0", "NI/NF"},
  };
  for (const auto& [tag, message] : cases) {
    const std::string path = writeFile("bad.obj", std::string(kQuad) + tag + "\n");
    try {
      loadModel(path);
      ADD_FAILURE() << tag << ": no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(message), std::string::npos) << tag << " -> " << what;
      EXPECT_EQ(what.rfind(path + ":6: ", 0), 0u) << what;
    }
  }
}

TEST(ObjSubdivTags, UnsupportedTagsWarnOncePerName) {
  const std::string path = writeFile(
      "warn.obj", std::string(kQuad) + "t facevaryinginterpolateboundary 1/0 1\nt sparkle 1/0 3\nt sparkle 1/0 4\n" +
                      "t creasemethod 0/0/1 normal\nt creasemethod 0/0/1 chaikin\n");
  ObjTagReport report;
  readControlMesh(path, &report);
  ASSERT_EQ(report.warnings.size(), 3u);
  EXPECT_EQ(report.warnings[2], path +
                                    ":10: tag 'creasemethod chaikin' ignored (not supported by the limit "
                                    "evaluation; uniform creasing used)");
  EXPECT_EQ(report.warnings[0],
            path + ":6: tag 'facevaryinginterpolateboundary' ignored (face-varying data is not read)");
  EXPECT_EQ(report.warnings[1], path + ":7: tag 'sparkle' ignored (not supported)");
}

}  // namespace
}  // namespace ab
