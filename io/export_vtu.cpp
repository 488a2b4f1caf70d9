// VTK XML UnstructuredGrid export of a Tessellation, raw appended binary (see export_formats.h).
#include "io/binary_writer.h"
#include "io/export_formats.h"

#include <cstdint>
#include <functional>
#include <string>

namespace ab {
namespace {

// One DataArray: its XML attributes, its size in bytes, and how to write its values.
struct VtuArray {
  std::string type, name;
  int components = 1;
  std::uint64_t bytes = 0;
  std::function<void(BinaryWriter&)> write;
};

void writeArrayXml(std::ostream& out, const VtuArray& a, std::uint64_t offset) {
  out << "        <DataArray type=\"" << a.type << "\"";
  if (!a.name.empty()) out << " Name=\"" << a.name << "\"";
  if (a.components != 1) out << " NumberOfComponents=\"" << a.components << "\"";
  out << " format=\"appended\" offset=\"" << offset << "\"/>\n";
}

}  // namespace

void writeVtu(const Tessellation& t, std::ostream& out) {
  const std::uint64_t nv = t.vertexCount(), nt = t.triangleCount();
  const auto vec3 = [](const std::vector<glm::dvec3>& v) {
    return [values = &v](BinaryWriter& w) {
      for (const glm::dvec3& x : *values) w.put(x.x), w.put(x.y), w.put(x.z);
    };
  };
  std::vector<VtuArray> pointData;
  pointData.push_back({"Float64", "Normals", 3, nv * 24, vec3(t.normals())});
  pointData.push_back({"Int32", "face", 1, nv * 4, [&](BinaryWriter& w) {
                         for (std::int32_t f : t.faceIds()) w.put(f);
                       }});
  for (const auto* param : {&t.u(), &t.v()})
    pointData.push_back({"Float64", param == &t.u() ? "u" : "v", 1, nv * 8, [param](BinaryWriter& w) {
                           for (double x : *param) w.put(x);
                         }});
  for (std::size_t i = 0; i < t.attributes().size(); ++i)
    pointData.push_back({"Float32", std::string(attributeName(t.attributes()[i])), 1, nv * 4, [&t, i](BinaryWriter& w) {
                           for (float x : t.attributeValues(i)) w.put(x);
                         }});
  for (std::size_t i = 0; i < t.fieldNames().size(); ++i)
    pointData.push_back({"Float32", t.fieldNames()[i], 1, nv * 4, [&t, i](BinaryWriter& w) {
                           for (float x : t.fieldValues(i)) w.put(x);
                         }});
  const VtuArray points{"Float64", "Points", 3, nv * 24, vec3(t.positions())};
  std::vector<VtuArray> cells;
  cells.push_back({"Int64", "connectivity", 1, nt * 24, [&](BinaryWriter& w) {
                     for (std::uint32_t k : t.triangles()) w.put(static_cast<std::int64_t>(k));
                   }});
  cells.push_back({"Int64", "offsets", 1, nt * 8, [nt](BinaryWriter& w) {
                     for (std::uint64_t c = 1; c <= nt; ++c) w.put(static_cast<std::int64_t>(3 * c));
                   }});
  cells.push_back({"UInt8", "types", 1, nt, [nt](BinaryWriter& w) {
                     for (std::uint64_t c = 0; c < nt; ++c) w.put(static_cast<std::uint8_t>(5));  // VTK_TRIANGLE
                   }});

  // Appended data: each array is its byte count (UInt64) followed by the values, in XML order.
  std::uint64_t offset = 0;
  auto place = [&](const VtuArray& a) {
    writeArrayXml(out, a, offset);
    offset += 8 + a.bytes;
  };
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << nv << "\" NumberOfCells=\"" << nt << "\">\n"
      << "      <PointData Normals=\"Normals\"";
  if (!t.attributes().empty())
    out << " Scalars=\"" << attributeName(t.attributes()[0]) << "\"";
  else if (!t.fieldNames().empty())
    out << " Scalars=\"" << t.fieldNames()[0] << "\"";
  out << ">\n";
  for (const VtuArray& a : pointData) place(a);
  out << "      </PointData>\n      <Points>\n";
  place(points);
  out << "      </Points>\n      <Cells>\n";
  for (const VtuArray& a : cells) place(a);
  out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  {
    BinaryWriter w(out);
    auto emit = [&](const VtuArray& a) {
      w.put(a.bytes);
      a.write(w);
    };
    for (const VtuArray& a : pointData) emit(a);
    emit(points);
    for (const VtuArray& a : cells) emit(a);
  }
  out << "\n  </AppendedData>\n</VTKFile>\n";
}

}  // namespace ab
