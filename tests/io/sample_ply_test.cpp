// PLY point sets as sample files (io/sample_file.h readPlySampleTable, OpenMesh's PLY reader): ASCII and
// binary files give the same table as the CSV of the same samples, value properties of any number type
// are columns, and bad files are InputErrors naming the file.
#include "base/input_error.h"
#include "io/obj_freeform.h"
#include "io/sample_file.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace ab {
namespace {

namespace fs = std::filesystem;

std::string writeTemp(const std::string& name, const std::string& bytes) {
  const fs::path dir = fs::temp_directory_path() / "attrblocks_sample_ply_test";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

const char* kCsv = "x,y,z,T,strain\n0.25,0.5,0,300.5,0.001\n1,0,2,-4.25,0.5\n0,1,0,7,0\n";

void expectSameTable(const SampleSet& a, const SampleSet& b, double strain0) {
  ASSERT_EQ(a.columns(), b.columns());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.coordinates(i), b.coordinates(i)) << i;
    for (std::size_t c = 0; c < a.columns().size(); ++c)
      EXPECT_EQ(a.values(c)[i], c == 1 && i == 0 ? strain0 : b.values(c)[i]) << a.columns()[c];
  }
}

// Spreadsheets write a UTF-8 byte order mark before the header: the table is the same as without it.
TEST(SampleCsv, ByteOrderMarkBeforeTheHeaderIsAccepted) {
  std::istringstream plain(kCsv), marked(std::string("\xEF\xBB\xBF") + kCsv);
  expectSameTable(readSampleTable(marked, "bom.csv"), readSampleTable(plain, "plain.csv"), 0.001);
}

TEST(SamplePly, AsciiAndBinaryReadLikeTheCsv) {
  std::istringstream csv(kCsv);
  const SampleSet want = readSampleTable(csv, "samples.csv");
  // Values exactly representable in float, so a float PLY holds them exactly.
  const std::string ascii = writeTemp(
      "a.ply",
      "ply\nformat ascii 1.0\ncomment scattered samples\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nproperty double T\nproperty float strain\nend_header\n"
      "0.25 0.5 0 300.5 0.001\n1 0 2 -4.25 0.5\n0 1 0 7 0\n");
  const SampleSet a = readSampleTable(ascii);
  // 0.001 in a float property is the float nearest to it.
  expectSameTable(a, want, static_cast<double>(0.001f));

  std::string bin =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nproperty double T\nproperty int strain\nend_header\n";
  const float xyz[3][3] = {{0.25f, 0.5f, 0.0f}, {1.0f, 0.0f, 2.0f}, {0.0f, 1.0f, 0.0f}};
  const double t[3] = {300.5, -4.25, 7.0};
  const std::int32_t s[3] = {3, -1, 0};
  for (int i = 0; i < 3; ++i) {
    bin.append(reinterpret_cast<const char*>(xyz[i]), 12);
    bin.append(reinterpret_cast<const char*>(&t[i]), 8);
    bin.append(reinterpret_cast<const char*>(&s[i]), 4);
  }
  const SampleSet b = readSampleTable(writeTemp("b.PLY", bin));
  ASSERT_EQ(b.columns(), (std::vector<std::string>{"T", "strain"}));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(b.coordinates(static_cast<std::size_t>(i)), want.coordinates(static_cast<std::size_t>(i)));
    EXPECT_EQ(b.values(0)[static_cast<std::size_t>(i)], t[i]);
    EXPECT_EQ(b.values(1)[static_cast<std::size_t>(i)], s[i]);
  }
}

void expectBad(const std::string& name, const std::string& bytes, const std::string& what) {
  const std::string path = writeTemp(name, bytes);
  try {
    readSampleTable(path);
    ADD_FAILURE() << name << ": no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(SamplePly, BadFilesAreInputErrors) {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n";
  expectBad("nan.ply", head + "property float T\nend_header\n0 0 0 1\n1 1 1 nan\n",
            "nan.ply:10: vertex 1: not a finite number: 'nan'");
  expectBad("word.ply", head + "property float T\nend_header\n0 0 0 warm\n1 1 1 1\n",
            "word.ply:9: vertex 0: not a finite number: 'warm'");
  expectBad("novalues.ply", head + "end_header\n0 0 0\n1 1 1\n", "no value properties");
  expectBad("noply.ply", "solid x\n", "");
  expectBad("beforeelement.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n", "");
  expectBad("toomany.ply",
            "ply\nformat binary_little_endian 1.0\nelement vertex 1000000\nproperty float x\nproperty float y\n"
            "property float z\nproperty float T\nend_header\n",
            "");
}

const SurfaceModel& bicubic() {
  static const SurfaceModel model = [] {
    std::ifstream in(std::string(AB_SOURCE_DIR) + "/examples/bicubic.obj");
    return readObjFreeform(in, "bicubic.obj");
  }();
  return model;
}

// Points near the patch (off it along z by up to 0.05) with values that need all 17 digits.
std::string scatteredCsv(int count) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> t(0.0, 1.0);
  const ParamDomain d = bicubic().faces[0].domain;
  std::ostringstream csv;
  csv.precision(17);
  csv << "x,y,z,T,strain\n";
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 p =
        bicubic().faces[0].surface->evaluate(d.u0 + (d.u1 - d.u0) * t(rng), d.v0 + (d.v1 - d.v0) * t(rng)).p;
    csv << p.x << "," << p.y << "," << p.z + 0.1 * (t(rng) - 0.5) << "," << 300.0 + t(rng) / 3.0 << "," << -t(rng) / 7.0
        << "\n";
  }
  return csv.str();
}

// CSV -> placed -> PLY (OpenMesh's writer) -> our reader: the same values and (face,u,v) to the bit, the
// points to float precision, and the read-back set placed again gives the same IDW input.
TEST(SamplePly, ProjectedSamplesRoundTripThroughPly) {
  std::istringstream in(scatteredCsv(200));
  SampleSet csv = readSampleTable(in, "scattered.csv");
  placeSamples(csv, bicubic());
  double farthest = 0.0;
  for (std::size_t i = 0; i < csv.size(); ++i) farthest = std::max(farthest, csv.distance(i));
  EXPECT_GT(farthest, 0.01);  // really projected
  for (const bool ascii : {false, true}) {
    const std::string path = writeTemp(ascii ? "projected_ascii.ply" : "projected.ply", "");
    writeSamplePly(csv, path, ascii);
    SampleSet back = readSampleTable(path);
    EXPECT_EQ(back.kind(), SampleSet::Kind::Parameters);
    ASSERT_EQ(back.columns(), csv.columns());
    ASSERT_EQ(back.size(), csv.size());
    placeSamples(back, bicubic());
    for (std::size_t i = 0; i < csv.size(); ++i) {
      EXPECT_EQ(back.location(i).face, csv.location(i).face) << i;
      EXPECT_EQ(back.location(i).u, csv.location(i).u) << i;
      EXPECT_EQ(back.location(i).v, csv.location(i).v) << i;
      for (std::size_t c = 0; c < csv.columns().size(); ++c) EXPECT_EQ(back.values(c)[i], csv.values(c)[i]) << i;
      EXPECT_EQ(back.surfacePoint(i), csv.surfacePoint(i)) << i;
      EXPECT_NEAR(glm::distance(back.point(i), csv.point(i)), 0.0, 1e-6) << i;  // x, y, z are float
      EXPECT_NEAR(back.distance(i), csv.distance(i), 1e-6) << i;
    }
    const std::vector<SurfaceDatum> a = sampleData(csv, "strain"), b = sampleData(back, "strain");
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].point, b[i].point);
  }
}

// The file we write is a PLY that OpenMesh reads on its own: the properties by name and type.
TEST(SamplePly, WrittenFileIsAnOpenMeshPointSet) {
  std::istringstream in("face,u,v,T\n0,0.5,1.5,1.25\n0,1.75,0.25,-3\n");
  SampleSet set = readSampleTable(in, "params.csv");
  placeSamples(set, bicubic());
  const std::string path = writeTemp("params.ply", "");
  writeSamplePly(set, path);
  OpenMesh::PolyMesh_ArrayKernelT<> mesh;
  OpenMesh::IO::Options options = OpenMesh::IO::Options::Custom;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(mesh, path, options));
  ASSERT_EQ(mesh.n_vertices(), 2u);
  OpenMesh::VPropHandleT<int> face;
  OpenMesh::VPropHandleT<double> t, u, v, distance;
  ASSERT_TRUE(mesh.get_property_handle(face, "face"));
  ASSERT_TRUE(mesh.get_property_handle(t, "T"));
  ASSERT_TRUE(mesh.get_property_handle(u, "face_u"));
  ASSERT_TRUE(mesh.get_property_handle(v, "face_v"));
  ASSERT_TRUE(mesh.get_property_handle(distance, "distance"));
  const OpenMesh::VertexHandle v1(1);
  EXPECT_EQ(mesh.property(face, v1), 0);
  EXPECT_EQ(mesh.property(u, v1), 1.75);
  EXPECT_EQ(mesh.property(v, v1), 0.25);
  EXPECT_EQ(mesh.property(t, v1), -3.0);
  EXPECT_EQ(mesh.property(distance, v1), 0.0);  // parameter rows lie on the surface
  const glm::dvec3 s = bicubic().faces[0].surface->evaluate(1.75, 0.25).p;
  for (int k = 0; k < 3; ++k) EXPECT_EQ(mesh.point(v1)[k], static_cast<float>(s[k]));

  for (const char* column : {"distance", "my temp", "v:points"}) {
    std::istringstream clash(std::string("x,y,z,") + column + "\n0,0,0,1\n");
    SampleSet bad = readSampleTable(clash, "clash.csv");
    placeSamples(bad, bicubic());
    const std::string out = writeTemp("clash.ply", "");
    fs::remove(out);
    try {
      writeSamplePly(bad, out);
      ADD_FAILURE() << column << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("clash.csv:1: value column '") + column + "'"),
                std::string::npos)
          << e.what();
    }
    EXPECT_FALSE(fs::exists(out)) << column;
  }
}

}  // namespace
}  // namespace ab
