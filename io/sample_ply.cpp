// PLY point sets as sample files, read with OpenMesh's PLY reader (see sample_file.h).
#include "base/input_error.h"
#include "io/mesh_header_check.h"
#include "io/sample_file.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ab {
namespace {

// Double points (OpenMesh's PLY reader still converts coordinates through float).
struct PointSetTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
};
using PointSet = OpenMesh::PolyMesh_ArrayKernelT<PointSetTraits>;

// The values of a scalar vertex property of any PLY number type, or false for other properties.
template <class T>
bool appendAs(OpenMesh::BaseProperty* p, std::vector<double>& out) {
  auto* typed = dynamic_cast<OpenMesh::PropertyT<T>*>(p);
  if (!typed) return false;
  for (const T& x : typed->data_vector()) out.push_back(static_cast<double>(x));
  return true;
}

bool scalarValues(OpenMesh::BaseProperty* p, std::vector<double>& out) {
  return appendAs<float>(p, out) || appendAs<double>(p, out) || appendAs<int>(p, out) || appendAs<unsigned>(p, out) ||
         appendAs<short>(p, out) || appendAs<unsigned short>(p, out) || appendAs<signed char>(p, out) ||
         appendAs<unsigned char>(p, out) || appendAs<char>(p, out);
}

// OpenMesh's ASCII reader takes a bad number ("nan", "warm") silently: check the vertex lines of an ASCII
// file (when `vertex` is the first element) token by token, with their line numbers.
void checkAsciiVertexLines(const std::string& path, long vertices) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int lineNo = 0;
  bool ascii = false, vertexFirst = false, seenElement = false;
  while (std::getline(in, line)) {
    ++lineNo;
    std::istringstream words(line);
    std::string key, a;
    words >> key >> a;
    if (key == "format") ascii = a == "ascii";
    if (key == "element" && !seenElement) {
      seenElement = true;
      vertexFirst = a == "vertex";
    }
    if (key == "end_header") break;
  }
  if (!ascii || !vertexFirst) return;
  for (long i = 0; i < vertices && std::getline(in, line); ++i) {
    ++lineNo;
    std::istringstream words(line);
    for (std::string token; words >> token;) {
      double x = 0.0;
      const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), x);
      if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(x))
        throw InputError(path, lineNo, "vertex " + std::to_string(i) + ": not a finite number: '" + token + "'");
    }
  }
}

}  // namespace

SampleTable readPlySampleTable(const std::string& path) {
  {
    // OpenMesh trusts the header (counts, formats): check it first, with its line numbers.
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open sample file");
    const mesh_check::PlyShape shape = mesh_check::checkPlyHeader(in, path, std::filesystem::file_size(path));
    if (shape.vertices <= 0) throw InputError(path, 0, "no sample vertices (element vertex)");
    checkAsciiVertexLines(path, shape.vertices);
  }
  PointSet mesh;
  OpenMesh::IO::Options options = OpenMesh::IO::Options::Custom;
  if (!OpenMesh::IO::read_mesh(mesh, path, options))
    throw InputError(path, 0, "OpenMesh cannot read this PLY file (truncated or malformed data)");
  SampleTable t;
  t.file = path;
  t.kind = SampleTable::Kind::Points;
  t.headerLine = 0;
  for (const PointSet::VertexHandle v : mesh.vertices()) {
    const PointSet::Point& p = mesh.point(v);
    t.coords.emplace_back(p[0], p[1], p[2]);
    t.lines.push_back(0);
  }
  for (auto it = mesh.vprops_begin(); it != mesh.vprops_end(); ++it) {
    OpenMesh::BaseProperty* p = *it;
    if (!p || p->name().rfind("v:", 0) == 0 || p->name().rfind("<", 0) == 0) continue;  // OpenMesh's own
    std::vector<double> values;
    if (!scalarValues(p, values)) continue;
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!std::isfinite(values[i]))
        throw InputError(path, 0, "vertex " + std::to_string(i) + ": property '" + p->name() + "' is not finite");
    t.columns.push_back(p->name());
    t.values.push_back(std::move(values));
  }
  for (std::size_t i = 0; i < t.coords.size(); ++i)
    if (!std::isfinite(t.coords[i].x) || !std::isfinite(t.coords[i].y) || !std::isfinite(t.coords[i].z))
      throw InputError(path, 0, "vertex " + std::to_string(i) + ": x, y, z not finite");
  if (t.columns.empty()) throw InputError(path, 0, "no value properties besides x, y, z in the vertex element");
  return t;
}

}  // namespace ab
