// Binary little-endian PLY export of a Tessellation (see export_formats.h for the layout).
#include "io/binary_writer.h"
#include "io/export_formats.h"

#include <cstdint>

namespace ab {

void writePly(const Tessellation& t, std::ostream& out) {
  out << "ply\nformat binary_little_endian 1.0\n"
      << "comment attrblocks tessellation: face, u, v are native surface parameters; normals are exact "
         "(nan where undefined)\n"
      << "element vertex " << t.vertexCount() << "\n";
  for (const char* name : {"x", "y", "z", "nx", "ny", "nz"}) out << "property float " << name << "\n";
  out << "property int face\nproperty double u\nproperty double v\n";
  for (Attribute a : t.attributes()) out << "property float " << attributeName(a) << "\n";
  for (const std::string& name : t.fieldNames()) out << "property float " << name << "\n";
  out << "element face " << t.triangleCount() << "\nproperty list uchar int vertex_indices\nend_header\n";

  BinaryWriter w(out);
  const auto& p = t.positions();
  const auto& n = t.normals();
  for (std::size_t k = 0; k < t.vertexCount(); ++k) {
    for (double x : {p[k].x, p[k].y, p[k].z, n[k].x, n[k].y, n[k].z}) w.put(static_cast<float>(x));
    w.put(static_cast<std::int32_t>(t.faceIds()[k]));
    w.put(t.u()[k]);
    w.put(t.v()[k]);
    for (std::size_t i = 0; i < t.attributes().size(); ++i) w.put(t.attributeValues(i)[k]);
    for (std::size_t i = 0; i < t.fieldNames().size(); ++i) w.put(t.fieldValues(i)[k]);
  }
  const auto& tri = t.triangles();
  for (std::size_t k = 0; k < tri.size(); k += 3) {
    w.put(static_cast<std::uint8_t>(3));
    for (int c = 0; c < 3; ++c) w.put(static_cast<std::int32_t>(tri[k + c]));
  }
}

}  // namespace ab
