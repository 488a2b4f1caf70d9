// Exports read back by independent readers: PLY by a small reader written here from the PLY spec and by
// OpenMesh, VTU by VTK's own XML reader (python3-vtk, tests/io/read_vtu.py), CSV by strtod. Every value is
// compared with computeAttributes at the (face,u,v) the file states. Also the atomic write helper.
#include "base/input_error.h"
#include "geometry/tessellation/tessellation.h"
#include "io/atomic_file.h"
#include "io/export_formats.h"
#include "io/model_loader.h"
#include "tests/geometry/batch_contract.h"

#include <gtest/gtest.h>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace ab {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir =
      fs::temp_directory_path() / (std::string("ab_export_") + info->test_suite_name() + "_" + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

SurfaceModel example(const std::string& name) { return loadModel(std::string(AB_SOURCE_DIR) + "/examples/" + name); }

std::vector<Attribute> allAttributes() { return {kAllAttributes.begin(), kAllAttributes.end()}; }

// Float (or double) read back vs the double the point-by-point reference computes: NaN matches NaN,
// otherwise equal to the batch evaluator's contract (tests/geometry/batch_contract.h), which computes the
// exported values, after the rounding to float of a float field.
void expectValue(double got, double want, bool isFloat, const std::string& what) {
  if (isFloat)
    EXPECT_TRUE(test::floatAgreesWithReference(static_cast<float>(got), want)) << what << ": " << got << " vs " << want;
  else
    EXPECT_TRUE(test::agreesWithReference(got, want)) << what << ": " << got << " vs " << want;
}

// A PLY reader from the format description: header lines, then binary little-endian records.
struct PlyData {
  struct Property {
    std::string type, name;
  };
  size_t vertices = 0, faces = 0;
  std::vector<Property> vertexProperties;
  std::vector<std::map<std::string, double>> vertex;
  std::vector<std::vector<int>> face;
};

PlyData readPly(const std::string& bytes) {
  PlyData d;
  std::istringstream in(bytes);
  std::string line, element;
  std::getline(in, line);
  EXPECT_EQ(line, "ply");
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "format") {
      ls >> word;
      EXPECT_EQ(word, "binary_little_endian");
    } else if (word == "element") {
      size_t n;
      ls >> element >> n;
      (element == "vertex" ? d.vertices : d.faces) = n;
    } else if (word == "property" && element == "vertex") {
      PlyData::Property p;
      ls >> p.type >> p.name;
      d.vertexProperties.push_back(p);
    } else if (word == "property") {
      EXPECT_EQ(line, "property list uchar int vertex_indices");
    }
  }
  auto take = [&](auto value) {
    in.read(reinterpret_cast<char*>(&value), sizeof value);
    return value;
  };
  for (size_t k = 0; k < d.vertices; ++k) {
    std::map<std::string, double> v;
    for (const auto& p : d.vertexProperties) {
      if (p.type == "float")
        v[p.name] = take(float{});
      else if (p.type == "double")
        v[p.name] = take(double{});
      else if (p.type == "int")
        v[p.name] = take(std::int32_t{});
      else
        ADD_FAILURE() << "type " << p.type;
    }
    d.vertex.push_back(v);
  }
  for (size_t k = 0; k < d.faces; ++k) {
    const int n = take(std::uint8_t{});
    std::vector<int> f;
    for (int i = 0; i < n; ++i) f.push_back(take(std::int32_t{}));
    d.face.push_back(f);
  }
  EXPECT_TRUE(in.good());
  EXPECT_EQ(in.peek(), EOF);
  return d;
}

TEST(ExportPly, ReadBackValuesAreComputeAttributesAtTheStatedLocation) {
  for (const char* name : {"torus.obj", "sphere.obj"}) {
    const SurfaceModel model = example(name);
    const Tessellation t(model, allAttributes());
    std::ostringstream out;
    writePly(t, out);
    const PlyData d = readPly(out.str());
    ASSERT_EQ(d.vertices, t.vertexCount());
    ASSERT_EQ(d.faces, t.triangleCount());
    std::vector<std::string> names;
    for (const auto& p : d.vertexProperties) names.push_back(p.name);
    std::vector<std::string> want = {"x", "y", "z", "nx", "ny", "nz", "face", "u", "v"};
    for (Attribute a : kAllAttributes) want.emplace_back(attributeName(a));
    EXPECT_EQ(names, want);
    size_t nanNormals = 0;
    for (size_t k = 0; k < d.vertices; ++k) {
      const auto& v = d.vertex[k];
      const ModelFace& face = model.faces.at(static_cast<size_t>(v.at("face")));
      const GeometricAttributes a = computeAttributes(face.surface->evaluate(v.at("u"), v.at("v")));
      const glm::dvec3 n = a.normal;
      nanNormals += std::isnan(n.x) ? 1 : 0;
      const double xyz[6] = {a.point.x, a.point.y, a.point.z, n.x, n.y, n.z};
      for (int c = 0; c < 6; ++c)
        expectValue(v.at(want[static_cast<size_t>(c)]), xyz[c], true, want[static_cast<size_t>(c)]);
      for (Attribute attr : kAllAttributes)
        expectValue(v.at(std::string(attributeName(attr))), a.value(attr), true, std::string(attributeName(attr)));
    }
    EXPECT_EQ(nanNormals > 0, std::string(name) == "sphere.obj");  // the poles
    for (size_t k = 0; k < d.faces; ++k)
      ASSERT_EQ(d.face[k],
                (std::vector<int>{static_cast<int>(t.triangles()[3 * k]), static_cast<int>(t.triangles()[3 * k + 1]),
                                  static_cast<int>(t.triangles()[3 * k + 2])}));
  }
}

TEST(ExportPly, OpenMeshReadsPositionsAndTriangles) {
  const fs::path dir = scratch();
  const Tessellation t(example("torus.obj"), {Attribute::K, Attribute::H});
  const std::string path = (dir / "torus.ply").string();
  writePlyFile(t, path);
  OpenMesh::TriMesh_ArrayKernelT<> mesh;
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::LSB;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(mesh, path, opt));
  ASSERT_EQ(mesh.n_vertices(), t.vertexCount());
  ASSERT_EQ(mesh.n_faces(), t.triangleCount());
  for (size_t k = 0; k < t.vertexCount(); ++k) {
    const auto p = mesh.point(mesh.vertex_handle(static_cast<unsigned>(k)));
    for (int c = 0; c < 3; ++c) ASSERT_EQ(p[c], static_cast<float>(t.positions()[k][c]));
  }
  size_t k = 0;
  for (auto fh : mesh.faces()) {
    for (auto vh : mesh.fv_range(fh)) ASSERT_EQ(static_cast<uint32_t>(vh.idx()), t.triangles()[k++]);
  }
}

TEST(ExportVtu, VtkReadsEveryArrayBack) {
  const fs::path dir = scratch();
  const SurfaceModel model = example("sphere.obj");
  const std::vector<Attribute> attrs = {Attribute::K, Attribute::H, Attribute::Su, Attribute::Sv, Attribute::K2};
  const Tessellation t(model, attrs);
  const std::string path = (dir / "sphere.vtu").string();
  writeVtuFile(t, path);
  const std::string listing = (dir / "listing.txt").string();
  const std::string cmd =
      "/usr/bin/python3 '" + std::string(AB_SOURCE_DIR) + "/tests/io/read_vtu.py' '" + path + "' > '" + listing + "'";
  const int raw = std::system(cmd.c_str());
  if (WIFEXITED(raw) && WEXITSTATUS(raw) == 3) GTEST_SKIP() << "python3-vtk is not installed";
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << cmd;

  std::istringstream in(slurp(listing));
  std::string word;
  size_t points = 0, cells = 0;
  in >> word >> points >> word >> cells;
  ASSERT_EQ(points, t.vertexCount());
  ASSERT_EQ(cells, t.triangleCount());
  for (size_t c = 0; c < cells; ++c) {
    int type;
    uint32_t i[3];
    in >> word >> type >> i[0] >> i[1] >> i[2];
    ASSERT_EQ(type, 5);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(i[k], t.triangles()[3 * c + k]);
  }
  std::vector<glm::dvec3> xyz(points);
  for (auto& p : xyz) in >> word >> p.x >> p.y >> p.z;
  EXPECT_EQ(xyz, t.positions());
  std::map<std::string, std::vector<std::vector<double>>> arrays;
  std::map<std::string, std::string> types;
  while (in >> word && word == "array") {
    std::string name, type;
    int n;
    in >> name >> n >> type;
    types[name] = type;
    auto& a = arrays[name];
    a.assign(points, std::vector<double>(static_cast<size_t>(n)));
    for (auto& row : a)
      for (double& x : row) {
        std::string s;
        in >> s;
        x = std::strtod(s.c_str(), nullptr);
      }
  }
  std::string normalsName;
  in >> normalsName;
  EXPECT_EQ(normalsName, "Normals");
  EXPECT_EQ(types["u"], "double");
  EXPECT_EQ(types["face"], "int");
  EXPECT_EQ(types["K"], "float");
  for (size_t k = 0; k < points; ++k) {
    const int face = static_cast<int>(arrays.at("face")[k][0]);
    const double u = arrays.at("u")[k][0], v = arrays.at("v")[k][0];
    ASSERT_EQ(face, 0);
    const GeometricAttributes a = computeAttributes(model.faces[0].surface->evaluate(u, v));
    for (int c = 0; c < 3; ++c) {
      expectValue(xyz[k][c], a.point[c], false, "point");
      expectValue(arrays.at("Normals")[k][static_cast<size_t>(c)], a.normal[c], false, "normal");
    }
    for (Attribute attr : attrs)
      expectValue(arrays.at(std::string(attributeName(attr)))[k][0], a.value(attr), true,
                  std::string(attributeName(attr)));
  }
  EXPECT_EQ(arrays.size(), 4 + attrs.size());
}

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

TEST(ExportCsv, GridRowsAreExactEvaluations) {
  const SurfaceModel model = example("bicubic.obj");
  const std::vector<Attribute> attrs = {Attribute::H, Attribute::Suv, Attribute::K1};
  std::ostringstream out;
  writeGridCsv(model, attrs, 5, 3, out, 3);
  const auto rows = csvRows(out.str());
  ASSERT_EQ(rows.size(), 1u + 5 * 3);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"face", "u", "v", "x", "y", "z", "H", "suv", "k1", "inside"}));
  const ParamDomain& d = model.faces[0].domain;
  // The values are the point-by-point reference's to the batch evaluator's contract (1e-14 relative,
  // tests/geometry/nurbs/nurbs_batch_test.cpp; plus 1e-12 of the column's largest value for values that cancel
  // to about zero), printed so that they read back exactly.
  std::vector<std::array<double, 6>> wants;
  std::array<double, 6> largest{};
  for (size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), 10u);
    EXPECT_EQ(rows[r][9], "1");                     // untrimmed: every point is on the face
    const size_t i = (r - 1) % 5, j = (r - 1) / 5;  // u fastest
    const double u = std::strtod(rows[r][1].c_str(), nullptr), v = std::strtod(rows[r][2].c_str(), nullptr);
    EXPECT_EQ(std::strtod(rows[r][0].c_str(), nullptr), 0.0);
    EXPECT_DOUBLE_EQ(u, d.u0 + (d.u1 - d.u0) * static_cast<double>(i) / 4);
    EXPECT_DOUBLE_EQ(v, d.v0 + (d.v1 - d.v0) * static_cast<double>(j) / 2);
    const GeometricAttributes a = computeAttributes(model.faces[0].surface->evaluate(u, v));
    wants.push_back({a.point.x, a.point.y, a.point.z, a.H, a.suv, a.k1});
    for (size_t c = 0; c < 6; ++c) largest[c] = std::max(largest[c], std::abs(wants.back()[c]));
  }
  for (size_t r = 1; r < rows.size(); ++r)
    for (size_t c = 0; c < 6; ++c) {
      const double x = std::strtod(rows[r][3 + c].c_str(), nullptr), want = wants[r - 1][c];
      EXPECT_LE(std::abs(x - want), 1e-14 * std::abs(want) + 1e-12 * largest[c])
          << "row " << r << " " << rows[0][3 + c] << ": " << rows[r][3 + c] << " vs " << want;
    }
  // The domain corners are in the grid exactly.
  EXPECT_EQ(std::strtod(rows.back()[1].c_str(), nullptr), d.u1);
  EXPECT_EQ(std::strtod(rows.back()[2].c_str(), nullptr), d.v1);
  std::ostringstream bad;
  EXPECT_THROW(writeGridCsv(model, attrs, 1, 3, bad), InputError);
  // The batch evaluator (the default) and the point-by-point reference print the same rows, the numbers
  // equal to the batch contract (1e-14 relative, tests/geometry/nurbs/nurbs_batch_test.cpp; plus 1e-12 of the
  // column's largest value for values that cancel to about zero).
  std::ostringstream batch, scalar;
  writeGridCsv(model, allAttributes(), 17, 13, batch, 2, EvaluationPath::Batch);
  writeGridCsv(model, allAttributes(), 17, 13, scalar, 2, EvaluationPath::Scalar);
  const auto got = csvRows(batch.str()), want = csvRows(scalar.str());
  ASSERT_EQ(got.size(), want.size());
  ASSERT_EQ(got[0], want[0]);
  std::vector<double> columnLargest(want[0].size(), 0.0);
  for (size_t r = 1; r < want.size(); ++r)
    for (size_t c = 0; c < want[r].size(); ++c) {
      const double y = std::strtod(want[r][c].c_str(), nullptr);
      if (std::isfinite(y)) columnLargest[c] = std::max(columnLargest[c], std::abs(y));
    }
  for (size_t r = 1; r < want.size(); ++r) {
    ASSERT_EQ(got[r].size(), want[r].size()) << r;
    for (size_t c = 0; c < want[r].size(); ++c) {
      if (got[r][c] == want[r][c]) continue;
      const double x = std::strtod(got[r][c].c_str(), nullptr), y = std::strtod(want[r][c].c_str(), nullptr);
      EXPECT_LE(std::abs(x - y), 1e-14 * std::abs(y) + 1e-12 * columnLargest[c])
          << "row " << r << " column " << want[0][c] << ": " << got[r][c] << " vs " << want[r][c];
    }
  }
}

// Trimmed faces keep all their grid points (no face is lost); `inside` says which lie in the trimmed region.
TEST(ExportCsv, TrimmedFacesFlagOutsidePoints) {
  SurfaceModel model = example("bicubic.obj");
  const ParamDomain d = model.faces[0].domain;
  // Keep the lower-left triangle of the domain.
  model.faces[0].trims.push_back({{{d.u0, d.v0}, {d.u1, d.v0}, {d.u0, d.v1}}, true});
  std::ostringstream out;
  writeGridCsv(model, {}, 11, 11, out);
  const auto rows = csvRows(out.str());
  ASSERT_EQ(rows.size(), 1u + 121);
  size_t inside = 0;
  for (size_t r = 1; r < rows.size(); ++r) {
    const double u = std::strtod(rows[r][1].c_str(), nullptr), v = std::strtod(rows[r][2].c_str(), nullptr);
    const double a = (u - d.u0) / (d.u1 - d.u0), b = (v - d.v0) / (d.v1 - d.v0), t = a + b;
    ASSERT_TRUE(rows[r].back() == "0" || rows[r].back() == "1");
    if (rows[r].back() == "1") ++inside;
    // Points strictly inside or outside the triangle are flagged so; those on its edges may go either way.
    if (a > 1e-9 && b > 1e-9 && t < 1.0 - 1e-9) {
      EXPECT_EQ(rows[r].back(), "1") << u << " " << v;
    }
    if (t > 1.0 + 1e-9) {
      EXPECT_EQ(rows[r].back(), "0") << u << " " << v;
    }
  }
  EXPECT_GE(inside, 36u);  // 9 * 8 / 2 strictly inside
  EXPECT_LE(inside, 66u);
}

TEST(AtomicFile, ReplacesOnlyOnSuccessAndLeavesNothingOnFailure) {
  const fs::path dir = scratch();
  const std::string path = (dir / "out.txt").string();
  writeStreamAtomically(path, [](std::ostream& o) { o << "first"; });
  EXPECT_EQ(slurp(path), "first");
  EXPECT_THROW(writeStreamAtomically(path,
                                     [](std::ostream& o) {
                                       o << "partial";
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(slurp(path), "first");
  writeFileAtomically(path, [](const std::string& temp) {
    EXPECT_TRUE(fs::exists(temp));
    std::ofstream(temp) << "second";
  });
  EXPECT_EQ(slurp(path), "second");
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1u);  // no temporary files left behind
  // Ordinary permissions (as any file the user creates), not the 0600 of a typical temporary file.
  const fs::path plain = dir / "plain.txt";
  std::ofstream(plain) << "x";
  EXPECT_EQ(fs::status(path).permissions(), fs::status(plain).permissions());

  EXPECT_THROW(writeStreamAtomically((dir / "missing" / "x.txt").string(), [](std::ostream&) {}), InputError);
  EXPECT_THROW(writeStreamAtomically(dir.string(), [](std::ostream&) {}), InputError);
  EXPECT_THROW(checkOutputLocation((dir / "missing" / "x.txt").string()), InputError);
  EXPECT_NO_THROW(checkOutputLocation(path));
}

TEST(ExportFormat, ByExtension) {
  EXPECT_EQ(exportFormatFromPath("a/b.PLY"), ExportFormat::Ply);
  EXPECT_EQ(exportFormatFromPath("b.vtu"), ExportFormat::Vtu);
  EXPECT_EQ(exportFormatFromPath("b.csv"), ExportFormat::Csv);
  EXPECT_THROW(exportFormatFromPath("b.stl"), InputError);
  EXPECT_THROW(exportFormatFromPath("b"), InputError);
}

}  // namespace
}  // namespace ab
