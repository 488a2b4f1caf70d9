// PLY point sets as sample files, read and written with OpenMesh's PLY reader and writer (see sample_file.h).
#include "base/input_error.h"
#include "io/atomic_file.h"
#include "io/mesh_header_check.h"
#include "io/quiet_openmesh.h"
#include "io/sample_file.h"
#include "io/sample_mesh.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ab {
namespace {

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

// A property of the file's vertices by name, or null.
OpenMesh::BaseProperty* findProperty(SamplePointMesh& mesh, const std::string& name) {
  for (auto it = mesh.vprops_begin(); it != mesh.vprops_end(); ++it)
    if (*it && (*it)->name() == name) return *it;
  return nullptr;
}

}  // namespace

SampleSet readPlySampleTable(const std::string& path) {
  {
    // OpenMesh trusts the file (counts, formats, numbers; its ASCII reader takes "nan" or "warm"
    // silently): check all of it first, with its line numbers.
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open sample file");
    const mesh_check::PlyShape shape = mesh_check::checkPly(in, path, std::filesystem::file_size(path));
    if (shape.vertices <= 0) throw InputError(path, 0, "no sample vertices (element vertex)");
    // OpenMesh adds a property by a linear search of those it has: quadratic in their count.
    if (shape.vertexProperties > static_cast<long>(kMaxSampleColumns) + 3)
      throw InputError(path, 0,
                       "the vertex element has " + std::to_string(shape.vertexProperties) + " properties; at most " +
                           std::to_string(kMaxSampleColumns) + " value properties besides x, y, z are read");
  }
  SamplePointMesh mesh;
  OpenMesh::IO::Options options = OpenMesh::IO::Options::Custom;
  bool read = false;
  {
    QuietOpenMesh quiet;  // its messages ("PLY header: ...") are not ours: the line below says it
    read = OpenMesh::IO::read_mesh(mesh, path, options);
  }
  if (!read) throw InputError(path, 0, "OpenMesh cannot read this PLY file (truncated or malformed data)");
  const std::size_t n = mesh.n_vertices();
  auto* face = dynamic_cast<OpenMesh::PropertyT<int>*>(findProperty(mesh, kSampleFaceProperty));
  auto* u = dynamic_cast<OpenMesh::PropertyT<double>*>(findProperty(mesh, kSampleUProperty));
  auto* v = dynamic_cast<OpenMesh::PropertyT<double>*>(findProperty(mesh, kSampleVProperty));
  const bool placedFile = face && u && v;  // written by writeSamplePly: the rows are parameter rows
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;
  for (auto it = mesh.vprops_begin(); it != mesh.vprops_end(); ++it) {
    OpenMesh::BaseProperty* p = *it;
    if (!p || p->name().rfind("v:", 0) == 0 || p->name().rfind("<", 0) == 0) continue;  // OpenMesh's own
    if (placedFile && (p == face || p == u || p == v || p->name() == kSampleDistanceProperty)) continue;
    std::vector<double> column;
    if (!scalarValues(p, column)) continue;
    for (std::size_t i = 0; i < column.size(); ++i)
      if (!std::isfinite(column[i]))
        throw InputError(path, 0, "vertex " + std::to_string(i) + ": property '" + p->name() + "' is not finite");
    columns.push_back(p->name());
    values.push_back(std::move(column));
  }
  if (columns.empty()) throw InputError(path, 0, "no value properties besides x, y, z in the vertex element");
  SampleSet t(path, placedFile ? SampleSet::Kind::Parameters : SampleSet::Kind::Points, 0, columns);
  t.mesh().hasPoints = true;  // x, y, z are the samples' points, also when (face,u,v) place them
  std::vector<double> row(columns.size());
  for (std::size_t i = 0; i < n; ++i) {
    const SamplePointMesh::Point& p = mesh.point(OpenMesh::VertexHandle(static_cast<int>(i)));
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError(path, 0, "vertex " + std::to_string(i) + ": x, y, z not finite");
    for (std::size_t c = 0; c < columns.size(); ++c) row[c] = values[c][i];
    t.addRow({p[0], p[1], p[2]}, row, 0);
    if (placedFile) {
      SampleSet::Mesh& m = t.mesh();
      const OpenMesh::VertexHandle vh(static_cast<int>(i));
      m.points.property(m.face, vh) = face->data_vector()[i];
      m.points.property(m.u, vh) = u->data_vector()[i];
      m.points.property(m.v, vh) = v->data_vector()[i];
      if (!std::isfinite(m.points.property(m.u, vh)) || !std::isfinite(m.points.property(m.v, vh)))
        throw InputError(path, 0, "vertex " + std::to_string(i) + ": face_u, face_v not finite");
    }
  }
  return t;
}

void writeSamplePly(const SampleSet& samples, const std::string& path, bool ascii) {
  if (!samples.placed()) throw std::logic_error("writeSamplePly: the samples are not placed");
  for (const std::string& c : samples.columns()) {
    for (const char* reserved : {kSampleFaceProperty, kSampleUProperty, kSampleVProperty, kSampleDistanceProperty})
      if (c == reserved)
        throw InputError(samples.file(), samples.headerLine(),
                         "value column '" + c + "' has the name of a placement property of the sample PLY; rename it");
    // A PLY header line is words separated by spaces, and OpenMesh keeps "v:..." and "<...>" names for itself.
    const bool word = std::none_of(c.begin(), c.end(), [](unsigned char ch) { return ch <= ' ' || ch == 0x7f; });
    if (!word || c.rfind("v:", 0) == 0 || c.rfind("<", 0) == 0)
      throw InputError(samples.file(), samples.headerLine(),
                       "value column '" + c + "' cannot be a PLY property name (no spaces, not v:... or <...)");
  }
  OpenMesh::IO::Options options = OpenMesh::IO::Options::Custom;
  if (!ascii) options += OpenMesh::IO::Options::Binary;
  writeStreamAtomically(path, [&](std::ostream& out) {
    if (!OpenMesh::IO::write_mesh(samples.mesh().points, out, ".ply", options, 17))
      throw InputError(path, 0, "OpenMesh could not write the sample PLY");
  });
}

}  // namespace ab
