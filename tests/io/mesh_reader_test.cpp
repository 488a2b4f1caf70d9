// Polygon mesh reader (OpenMesh underneath): the same small solids written as OBJ, OFF, PLY and STL
// (ASCII and binary) must come back with the same counts and face order, and every kind of bad file must
// give an InputError naming the file (and, for OBJ, the line).
#include "io/mesh_reader.h"
#include "base/input_error.h"
#include "io/model_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace ab {
namespace {

std::string writeFile(const std::string& name, const std::string& content) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "ab_mesh_reader_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

// Unit cube as quads, counter-clockwise from outside; first vertex coordinate needs full double precision.
const char* kCubeObj = R"(# cube
v 0.12345678901234567 0 0
v 1 0 0
v 0 1 0
v 1 1 0
v 0 0 1
v 1 0 1
v 0 1 1
v 1 1 1
vt 0 0
vn 0 0 1
f 1/1/1 3/1/1 4/1/1 2/1/1
f 5 6 8 7
f 1 2 6 5
f 3 7 8 4
f -8 -4 -2 -6
f 2 4 8 6
)";

const char* kOctahedronOff = R"(OFF
6 8 0
1 0 0
-1 0 0
0 1 0
0 -1 0
0 0 1
0 0 -1
3 0 2 4
3 2 1 4
3 1 3 4
3 3 0 4
3 2 0 5
3 1 2 5
3 3 1 5
3 0 3 5
)";

// Square pyramid: one quad base and four triangles.
const char* kPyramidPly = R"(ply
format ascii 1.0
element vertex 5
property float x
property float y
property float z
element face 5
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
1 1 0
0 1 0
0.5 0.5 1
4 0 3 2 1
3 0 1 4
3 1 2 4
3 2 3 4
3 3 0 4
)";

// Tetrahedron facets, counter-clockwise from outside.
const float kTet[4][3][3] = {{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}},
                             {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}},
                             {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                             {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

std::string tetrahedronAsciiStl() {
  std::string s = "solid tet\n";
  for (const auto& f : kTet) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (const auto& v : f)
      s += "   vertex " + std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid tet\n";
}

std::string tetrahedronBinaryStl() {
  std::string s(80, ' ');
  const std::uint32_t n = 4;
  s.append(reinterpret_cast<const char*>(&n), 4);  // little endian, as on the machines we run on
  for (const auto& f : kTet) {
    const float normal[3] = {0, 0, 0};
    s.append(reinterpret_cast<const char*>(normal), 12);
    s.append(reinterpret_cast<const char*>(f), 36);
    s.append(2, '\0');
  }
  return s;
}

// Expects load() to throw an InputError naming `path`, whose message contains `part`, at `line` (0: none).
template <class Load>
void expectInputErrorFrom(Load load, const std::string& path, const std::string& part, int line = 0) {
  try {
    load();
    ADD_FAILURE() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
  }
}

void expectInputError(const std::string& path, const std::string& part, int line = 0) {
  expectInputErrorFrom([&] { readControlMesh(path); }, path, part, line);
}

TEST(MeshReader, ObjQuadsKeepOrderIndicesAndDoublePrecision) {
  const ControlMesh m = readControlMesh(writeFile("cube.obj", kCubeObj));
  ASSERT_EQ(m.points.size(), 8u);
  ASSERT_EQ(m.faceSizes, std::vector<int>(6, 4));
  EXPECT_EQ(m.points[0].x, 0.12345678901234567);  // not rounded through float
  EXPECT_EQ(std::vector<int>(m.faceVertices.begin(), m.faceVertices.begin() + 4), (std::vector<int>{0, 2, 3, 1}));
  // Relative indices: -8 -4 -2 -6 after 8 vertices are 1 5 7 3.
  EXPECT_EQ(std::vector<int>(m.faceVertices.begin() + 16, m.faceVertices.begin() + 20), (std::vector<int>{0, 4, 6, 2}));
}

// OBJ meshes whose faces OpenMesh would connect as given (oriented 2-manifolds, with or without boundary) are
// taken from the pre-scan without OpenMesh's halfedge build; the others (a pinched vertex, a face repeating a
// vertex) through OpenMesh as before. Either way the control mesh is the one OpenMesh reads from the same
// polygons as OFF (coordinates exact in float, so both readers give the same doubles).
TEST(MeshReader, ObjWithoutOpenMeshEqualsOpenMeshsRead) {
  struct Mesh {
    std::string name;
    std::vector<glm::dvec3> points;
    std::vector<std::vector<int>> faces;
  };
  std::vector<Mesh> meshes;
  auto torus = [](int nu, int nv, bool triangles, int openRows) {
    Mesh m{triangles ? "triangles" : "quads", {}, {}};
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) m.points.emplace_back(i / 8.0, j / 8.0, ((i * 7 + j * 3) % 5) / 8.0);
    auto at = [&](int i, int j) { return i % nu + (j % nv) * nu; };
    for (int j = 0; j + openRows < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const int q[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
        if (triangles) {
          m.faces.push_back({q[0], q[1], q[2]});
          m.faces.push_back({q[0], q[2], q[3]});
        } else {
          m.faces.push_back({q[0], q[1], q[2], q[3]});
        }
      }
    return m;
  };
  meshes.push_back(torus(9, 7, false, 0));  // closed
  meshes.push_back(torus(9, 7, true, 0));
  meshes.push_back(torus(9, 7, false, 2));  // a tube with two boundary loops
  Mesh mixed{"mixed", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0.5}, {2, 1, 0}, {1, 2, 0}}, {}};
  mixed.faces = {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 6}, {4, 5, 6}};
  meshes.push_back(mixed);
  Mesh bowtie{"bowtie", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}}, {{0, 1, 2}, {0, 3, 4}}};
  meshes.push_back(bowtie);  // two fans pinched at vertex 0: OpenMesh's read
  for (const Mesh& m : meshes) {
    std::string obj, off = "OFF\n" + std::to_string(m.points.size()) + " " + std::to_string(m.faces.size()) + " 0\n";
    for (const glm::dvec3& p : m.points) {
      const std::string xyz = std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
      obj += "v " + xyz;
      off += xyz;
    }
    for (const std::vector<int>& f : m.faces) {
      obj += "f";
      off += std::to_string(f.size());
      for (int v : f) obj += " " + std::to_string(v + 1), off += " " + std::to_string(v);
      obj += "\n";
      off += "\n";
    }
    const ControlMesh a = readControlMesh(writeFile(m.name + ".obj", obj));
    const ControlMesh b = readControlMesh(writeFile(m.name + ".off", off));
    EXPECT_EQ(a.faceSizes, b.faceSizes) << m.name;
    EXPECT_EQ(a.faceVertices, b.faceVertices) << m.name;
    ASSERT_EQ(a.points.size(), b.points.size()) << m.name;
    for (size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]) << m.name << " vertex " << i;
  }
  // The pre-scan's faces repeat no check of OpenMesh's: flipped neighbours and an edge of three faces are
  // still refused with the face's line.
  expectInputError(writeFile("three.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n"),
                   "non-manifold", 8);
}

TEST(MeshReader, OffPlyAndStlCounts) {
  const ControlMesh off = readControlMesh(writeFile("octahedron.off", kOctahedronOff));
  EXPECT_EQ(off.points.size(), 6u);
  EXPECT_EQ(off.faceSizes, std::vector<int>(8, 3));
  EXPECT_EQ(std::vector<int>(off.faceVertices.begin(), off.faceVertices.begin() + 3), (std::vector<int>{0, 2, 4}));

  // '#' comments (whole lines and trailing) are common in OFF files; OpenMesh alone stops at them.
  std::string commented = kOctahedronOff;
  commented.insert(commented.find('\n') + 1, "# written by hand\n\n");
  commented.insert(commented.rfind('\n', commented.size() - 2) + 1, "# the last face follows\n");
  const ControlMesh offWithComments = readControlMesh(writeFile("commented.off", commented));
  EXPECT_EQ(offWithComments.points, off.points);
  EXPECT_EQ(offWithComments.faceVertices, off.faceVertices);

  const ControlMesh ply = readControlMesh(writeFile("pyramid.ply", kPyramidPly));
  EXPECT_EQ(ply.points.size(), 5u);
  EXPECT_EQ(ply.faceSizes, (std::vector<int>{4, 3, 3, 3, 3}));
  EXPECT_EQ(ply.points[4], glm::dvec3(0.5, 0.5, 1));

  // STL stores every facet's corners; OpenMesh merges equal positions back into 4 shared vertices.
  for (const auto& [name, content] : std::map<std::string, std::string>{{"tet_ascii.stl", tetrahedronAsciiStl()},
                                                                        {"tet_binary.stl", tetrahedronBinaryStl()}}) {
    const ControlMesh stl = readControlMesh(writeFile(name, content));
    EXPECT_EQ(stl.points.size(), 4u) << name;
    EXPECT_EQ(stl.faceSizes, std::vector<int>(4, 3)) << name;
  }
}

TEST(MeshReader, BadFilesAreInputErrorsNamingTheFile) {
  expectInputError("/no/such/dir/mesh.off", "no such file");
  expectInputError(writeFile("empty.obj", ""), "empty file");
  expectInputError(writeFile("garbage.off", "hello world\n1 2 3\n"), "cannot parse as OFF", 1);
  expectInputError(writeFile("garbage.ply", "not a ply\n"), "cannot parse as PLY", 1);
  expectInputError(writeFile("garbage.stl", "this is not an STL file at all\n"), "cannot parse as STL");
  expectInputError(writeFile("badindex.obj", "v 0 0 0\nv 1 0 0\n# comment\nv 0 1 0\nf 1 2 9\n"), "out of range", 5);
  expectInputError(writeFile("badrel.obj", "v 0 0 0\nf -1 -2 -3\nv 1 0 0\nv 0 1 0\n"), "out of range", 2);
  expectInputError(writeFile("badtoken.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n"), "not an index", 4);
  expectInputError(writeFile("badv.obj", "v 0 zero 0\n"), "three numbers", 1);
  expectInputError(writeFile("twocorners.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n"), "needs 3", 3);
  expectInputError(writeFile("nofaces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no faces");
  // The second triangle runs along edge 2-3 in the same direction as the first: OpenMesh would detach it.
  expectInputError(writeFile("flipped.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 3 4\n"), "oriented", 6);
  expectInputError(writeFile("offcounts.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n"), "cannot parse as OFF", 5);
  // Checked before OpenMesh reads (it allocates without end, loops or crashes on these).
  expectInputError(writeFile("minus.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n"), "face 0 has -1 vertices", 6);
  expectInputError(writeFile("many.off", "OFF\n3 10000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                   "declares 10000000 faces, more than a file of", 2);
  expectInputError(writeFile("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
                   "vertex 1: coordinate 'nan' is not finite", 4);
  // OpenMesh reads floats, and a face colour past INT_MAX made it allocate without bound (fuzz finding).
  const std::string stl =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\n"
      "endfacet\nendsolid t\n";
  EXPECT_EQ(readControlMesh(writeFile("good.stl", stl)).faceSizes.size(), 1u);
  expectInputError(writeFile("big.stl", std::string(stl).replace(stl.find("0 1 0"), 5, "0 1e300 0")),
                   "vertex '1e300' is not one of three finite numbers that fit a float", 6);
  expectInputError(writeFile("short.stl", std::string(stl).replace(stl.find("0 1 0"), 5, "0 1")),
                   "a vertex line with fewer than three numbers", 6);
  // A binary STL corner that is NaN: OpenMesh took it, and its vertex merging made the mesh "no faces".
  std::string binary = tetrahedronBinaryStl();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  binary.replace(84 + 2 * 50 + 12 + 4 * 4, 4, reinterpret_cast<const char*>(&nan), 4);  // triangle 2, vertex 1, y
  expectInputError(writeFile("nan_binary.stl", binary), "triangle 2 vertex 1 has a coordinate that is not finite");
  EXPECT_EQ(readControlMesh(writeFile("finite_binary.stl", tetrahedronBinaryStl())).faceSizes.size(), 4u);
  expectInputError(writeFile("big.off", "OFF\n3 1 0\n0 0 0\n1e300 0 0\n0 1 0\n3 0 1 2\n"),
                   "vertex 1: coordinate '1e300' does not fit a float", 4);
  expectInputError(writeFile("colour.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 45555555555555555555555\n"),
                   "face 0: '45555555555555555555555' after the vertex indices is no colour value", 6);
  expectInputError(writeFile("colour256.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 256 0 0\n"),
                   "face 0: '256' after the vertex indices is no colour value", 6);
  EXPECT_EQ(readControlMesh(writeFile("colour_ok.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0.5\n"))
                .faceSizes.size(),
            1u);
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_EQ(readControlMesh(writeFile("good.ply", ply)).faceSizes.size(), 1u);
  expectInputError(writeFile("format.ply", std::string(ply).replace(ply.find("1.0"), 3, "11e308")), "format line", 2);
  expectInputError(writeFile("early.ply", "ply\nformat ascii 1.0\nproperty float x\n" + ply.substr(21)),
                   "'property' before any 'element'", 3);
  expectInputError(writeFile("huge.ply", std::string(ply).replace(ply.find("vertex 3"), 8, "vertex 2000000000")),
                   "element 'vertex' declares 2000000000 items", 3);
  expectInputError(writeFile("type.ply", std::string(ply).replace(ply.find("float z"), 7, "quad z")),
                   "unknown property type 'quad'", 6);
}

// The body too, as the header declares it: OpenMesh read a face index past INT_MAX in an ASCII file as a
// stream error and then allocated gigabytes (found by fuzz_mesh_reader).
TEST(MeshReader, PlyBodiesAreCheckedBeforeOpenMeshReadsThem) {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(readControlMesh(writeFile("body_good.ply", head + "\n3 0 1 2\r\n")).faceSizes, std::vector<int>{3});
  expectInputError(writeFile("body_overflow.ply", head + "3 0 1 8888888888888888888888888\n"),
                   "face 0: 8888888888888888888888888 does not fit the int of vertex_indices", 13);
  expectInputError(writeFile("body_index.ply", head + "3 0 1 3\n"), "face 0: vertex index 3 out of range (3 vertices)",
                   13);
  expectInputError(writeFile("body_two.ply", head + "2 0 1\n"), "face 0 has 2 vertices (a face needs at least 3)", 13);
  expectInputError(writeFile("body_count.ply", head + "300 0 1 2\n"), "300 does not fit the uchar", 13);
  expectInputError(writeFile("body_short.ply", head + "4 0 1 2\n"), "face 0: the line ends before vertex_indices", 13);
  expectInputError(writeFile("body_extra.ply", head + "3 0 1 2 7\n"), "'7' after the values the header declares", 13);
  expectInputError(writeFile("body_fraction.ply", head + "3 0 1.5 2\n"), "'1.5' is not an integer", 13);
  expectInputError(writeFile("body_big.ply", std::string(head).replace(head.find("1 0 0\n"), 5, "1e300 0 0")),
                   "vertex 1: 1e300 does not fit the float of x", 11);
  expectInputError(writeFile("body_nan.ply", std::string(head).replace(head.find("1 0 0\n"), 5, "1 nan 0")),
                   "vertex 1: not a finite number: 'nan'", 11);
  expectInputError(writeFile("body_ends.ply", head.substr(0, head.size() - 6)), "the file ends before vertex 2 of 3",
                   12);

  // Binary, little endian: uint list lengths and indices.
  std::string bin =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n";
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bin.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
  auto face = [&bin](std::int32_t n, std::vector<std::int32_t> indices) {
    std::string b = bin;
    b.append(reinterpret_cast<const char*>(&n), 4);
    b.append(reinterpret_cast<const char*>(indices.data()), 4 * indices.size());
    return b;
  };
  EXPECT_EQ(readControlMesh(writeFile("bin_good.ply", face(3, {0, 2, 1}))).faceSizes, std::vector<int>{3});
  expectInputError(writeFile("bin_huge.ply", face(2000000000, {0, 2, 1})), "the binary file ends in face 0 of 1");
  expectInputError(writeFile("bin_index.ply", face(3, {0, 2, -7})), "face 0: vertex index -7 out of range");
  expectInputError(writeFile("bin_two.ply", face(2, {0, 2})), "face 0 has a list of 2 vertex_indices");
  // OpenMesh refuses other count types without saying why: we say it.
  std::string ushort = face(3, {0, 2, 1});
  ushort.replace(ushort.find("list int"), 8, "list ushort");
  expectInputError(writeFile("bin_ushort.ply", ushort), "face index count type 'ushort' is not supported", 8);
}

// BINARY OFF as OpenMesh reads it: little-endian int32 counts, float32 vertices, int32 face sizes and indices.
std::string binaryOff(std::int32_t nv, std::int32_t nf, const std::vector<float>& xyz,
                      const std::vector<std::int32_t>& faces) {
  std::string b = "OFF BINARY\n";
  auto put = [&b](const void* p) { b.append(static_cast<const char*>(p), 4); };
  const std::int32_t counts[3] = {nv, nf, 0};
  for (const std::int32_t& c : counts) put(&c);
  for (const float& x : xyz) put(&x);
  for (const std::int32_t& i : faces) put(&i);
  return b;
}

TEST(MeshReader, BinaryOffIsReadAndItsCountsChecked) {
  const std::vector<float> tet = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const std::vector<std::int32_t> faces = {3, 0, 2, 1, 3, 0, 1, 3, 3, 0, 3, 2, 3, 1, 2, 3};
  const ControlMesh m = readControlMesh(writeFile("tet_binary.off", binaryOff(4, 4, tet, faces)));
  ASSERT_EQ(m.points.size(), 4u);
  EXPECT_EQ(m.points[3], glm::dvec3(0, 0, 1));
  EXPECT_EQ(m.faceSizes, std::vector<int>(4, 3));
  // OpenMesh's OFF reader kept the BINARY flag of the last file for the next one it read from a stream.
  EXPECT_EQ(readControlMesh(writeFile("octahedron_after_binary.off", kOctahedronOff)).points.size(), 6u);
  expectInputError(writeFile("b_many.off", binaryOff(4, 2000000000, tet, faces)), "declares 2000000000 faces");
  expectInputError(writeFile("b_neg.off", binaryOff(-4, 4, tet, faces)), "negative binary vertex or face count");
  std::vector<std::int32_t> bad = faces;
  bad[4] = -1;
  expectInputError(writeFile("b_minus.off", binaryOff(4, 4, tet, bad)), "face 1 has -1 vertices");
  bad = faces;
  bad[15] = 4;
  expectInputError(writeFile("b_index.off", binaryOff(4, 4, tet, bad)), "face 3: vertex index 4 out of range");
  std::vector<float> nan = tet;
  nan[4] = std::nanf("");
  expectInputError(writeFile("b_nan.off", binaryOff(4, 4, nan, faces)), "vertex 1 has a value that is not finite");
  expectInputError(writeFile("b_short.off", binaryOff(4, 4, tet, faces).substr(0, 111)),
                   "the binary file ends in face 2 of 4");
}

TEST(MeshReader, LoadModelBuildsTheSubdivisionSurfaceWithProperties) {
  const std::string cube = writeFile("cube_model.obj", kCubeObj);
  const SurfaceModel quads = loadModel(cube);
  ASSERT_EQ(quads.faces.size(), 6u);
  EXPECT_EQ(quads.faces[0].surface->kind(), "catmark");
  EXPECT_EQ(quads.source, cube);
  const auto props = std::map<std::string, std::string>(quads.properties.begin(), quads.properties.end());
  EXPECT_EQ(props.at("scheme"), "catmark");
  EXPECT_EQ(props.at("control vertices"), "8");
  EXPECT_EQ(props.at("control faces"), "6");

  const SurfaceModel tris = loadModel(writeFile("octahedron_model.off", kOctahedronOff));
  EXPECT_EQ(tris.faces[0].surface->kind(), "loop");
  LoadOptions catmark;
  catmark.scheme = SubdivScheme::Catmark;
  EXPECT_EQ(loadModel(writeFile("octahedron_model2.off", kOctahedronOff), catmark).faces[0].surface->kind(), "catmark");
  LoadOptions loop;
  loop.scheme = SubdivScheme::Loop;
  expectInputErrorFrom([&] { loadModel(cube, loop); }, cube, "the Loop scheme needs an all-triangle mesh");
}

}  // namespace
}  // namespace ab
