#include "tests/io/mesh_welding.h"

#include "io/cad_topology.h"

#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPControl_Reader.hxx>
#include <TopoDS_Compound.hxx>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace ab::test {

// Welds points closer than eps (grid hashing, 27 neighbour cells) and returns the total length of the
// edges that only one non-degenerate triangle uses.
double nakedEdgeLength(const Soup& soup, double eps) {
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return static_cast<std::uint64_t>(x * 73856093) ^ static_cast<std::uint64_t>(y * 19349663) ^
           static_cast<std::uint64_t>(z * 83492791);
  };
  std::vector<std::uint32_t> weld(soup.points.size());
  std::vector<std::uint32_t> representatives;
  for (std::uint32_t i = 0; i < soup.points.size(); ++i) {
    const glm::dvec3& p = soup.points[i];
    const std::int64_t cx = std::llround(std::floor(p.x / eps)), cy = std::llround(std::floor(p.y / eps)),
                       cz = std::llround(std::floor(p.z / eps));
    std::int64_t found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = cells.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells.end()) continue;
          for (std::uint32_t r : it->second)
            if (glm::length(soup.points[r] - p) <= eps) {
              found = r;
              break;
            }
        }
    if (found < 0) {
      cells[key(cx, cy, cz)].push_back(i);
      weld[i] = i;
    } else {
      weld[i] = static_cast<std::uint32_t>(found);
    }
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& t : soup.triangles) {
    const std::uint32_t a = weld[t[0]], b = weld[t[1]], c = weld[t[2]];
    if (a == b || b == c || a == c) continue;
    for (auto [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) ++uses[{std::min(p, q), std::max(p, q)}];
  }
  double length = 0.0;
  for (const auto& [e, n] : uses)
    if (n == 1) length += glm::length(soup.points[e.first] - soup.points[e.second]);
  return length;
}

// The file's faces as the reader sees them (IGES sewn), for BRepMesh.
std::vector<TopoDS_Face> readOcctFaces(const std::string& path) {
  const bool iges = path.find(".igs") != std::string::npos;
  TopoDS_Shape shape;
  double resolution = 0.0;
  if (iges) {
    IGESControl_Reader reader;
    Interface_Static::SetIVal("read.iges.bspline.continuity", 0);
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone) return {};
    reader.TransferRoots();
    shape = reader.OneShape();
    resolution = reader.IGESModel()->GlobalSection().Resolution();
  } else {
    STEPControl_Reader reader;
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone) return {};
    reader.TransferRoots();
    shape = reader.OneShape();
  }
  std::vector<TopoDS_Face> faces = cad::shapeFaces(shape);
  if (iges) faces = cad::sewFaces(faces, cad::sewingTolerance(shape, resolution).value);
  return faces;
}

Soup brepMeshSoup(const std::vector<TopoDS_Face>& faces, const std::vector<bool>& use, double deflection, bool mesh) {
  TopoDS_Compound compound;
  BRep_Builder builder;
  builder.MakeCompound(compound);
  for (std::size_t k = 0; k < faces.size(); ++k)
    if (use[k]) builder.Add(compound, faces[k]);
  if (mesh) BRepMesh_IncrementalMesh(compound, deflection, false, 0.5, false);
  Soup soup;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    if (!use[k]) continue;
    TopLoc_Location location;
    const Handle(Poly_Triangulation) t = BRep_Tool::Triangulation(faces[k], location);
    if (t.IsNull()) continue;
    const std::uint32_t first = static_cast<std::uint32_t>(soup.points.size());
    for (int i = 1; i <= t->NbNodes(); ++i) {
      const gp_Pnt p = t->Node(i).Transformed(location.Transformation());
      soup.points.emplace_back(p.X(), p.Y(), p.Z());
    }
    for (int i = 1; i <= t->NbTriangles(); ++i) {
      int a, b, c;
      t->Triangle(i).Get(a, b, c);
      soup.triangles.push_back({first + static_cast<std::uint32_t>(a - 1), first + static_cast<std::uint32_t>(b - 1),
                                first + static_cast<std::uint32_t>(c - 1)});
    }
  }
  return soup;
}

double facesDiagonal(const std::vector<TopoDS_Face>& faces) {
  Bnd_Box box;
  for (const TopoDS_Face& f : faces) BRepBndLib::Add(f, box);
  return box.IsVoid() ? 0.0 : std::sqrt(box.SquareExtent());
}

}  // namespace ab::test
