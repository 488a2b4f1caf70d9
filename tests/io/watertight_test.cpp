// Watertight B-rep tessellation (issue 12): on real CAD files, our mesh, welded by position at 1e-7 of the
// model size, must have no more naked (one-triangle) edge length than OpenCASCADE's BRepMesh_IncrementalMesh
// gives at the same deflection on the same faces (IGES sewn as the reader sews), and its chordal error
// at every triangle's edge midpoints and centroid, measured against the exact surface at the (u,v)
// midpoint, must stay below the tolerance (beyond the file's own gap between edge curve and surface).
#include "geometry/tessellation.h"
#include "io/cad_reader.h"
#include "io/cad_topology.h"
#include "io/unconverted_surface.h"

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

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace ab {
namespace {

const std::string kData = AB_TEST_DATA_DIR;

struct Soup {
  std::vector<glm::dvec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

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
std::vector<TopoDS_Face> occtFaces(const std::string& path) {
  const bool iges = path.find(".igs") != std::string::npos;
  TopoDS_Shape shape;
  double resolution = 0.0;
  if (iges) {
    IGESControl_Reader reader;
    Interface_Static::SetIVal("read.iges.bspline.continuity", 0);
    EXPECT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
    reader.TransferRoots();
    shape = reader.OneShape();
    resolution = reader.IGESModel()->GlobalSection().Resolution();
  } else {
    STEPControl_Reader reader;
    EXPECT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
    reader.TransferRoots();
    shape = reader.OneShape();
  }
  std::vector<TopoDS_Face> faces = cad::shapeFaces(shape);
  if (iges) faces = cad::sewFaces(faces, cad::sewingTolerance(shape, resolution).value);
  return faces;
}

Soup brepMeshSoup(const std::vector<TopoDS_Face>& faces, const std::vector<bool>& use, double deflection) {
  TopoDS_Compound compound;
  BRep_Builder builder;
  builder.MakeCompound(compound);
  for (std::size_t k = 0; k < faces.size(); ++k)
    if (use[k]) builder.Add(compound, faces[k]);
  BRepMesh_IncrementalMesh mesh(compound, deflection, false, 0.5, false);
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

struct Chordal {
  double worst = 0.0;  // beyond the corners' own gap to the surface
  int worstFace = -1;
  double gap = 0.0;  // largest distance of a vertex to the surface at its (u,v)
};

Chordal chordalError(const SurfaceModel& model, const Tessellation& t) {
  Chordal c;
  const auto& p = t.positions();
  const auto& tri = t.triangles();
  auto surfaceAt = [&](std::int32_t face, double u, double v) {
    return model.faces[static_cast<std::size_t>(face)].surface->evaluate(u, v).p;
  };
  std::vector<double> gap(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const glm::dvec3 s = surfaceAt(t.faceIds()[i], t.u()[i], t.v()[i]);
    if (std::isfinite(s.x)) gap[i] = glm::length(s - p[i]);
    c.gap = std::max(c.gap, gap[i]);
  }
  for (std::size_t k = 0; k < tri.size(); k += 3) {
    const std::uint32_t i[3] = {tri[k], tri[k + 1], tri[k + 2]};
    const std::int32_t face = t.faceIds()[i[0]];
    const double inherent = std::max({gap[i[0]], gap[i[1]], gap[i[2]]});
    auto at = [&](double a, double b, double d) {
      const double u = a * t.u()[i[0]] + b * t.u()[i[1]] + d * t.u()[i[2]];
      const double v = a * t.v()[i[0]] + b * t.v()[i[1]] + d * t.v()[i[2]];
      const glm::dvec3 s = surfaceAt(face, u, v), m = a * p[i[0]] + b * p[i[1]] + d * p[i[2]];
      if (std::isfinite(s.x + s.y + s.z) && glm::length(s - m) - inherent > c.worst) {
        c.worst = glm::length(s - m) - inherent;
        c.worstFace = face;
        if (std::getenv("AB_DEBUG_WT"))
          for (std::uint32_t q : i)
            std::printf("  corner uv %.6g %.6g p %.6g %.6g %.6g\n", t.u()[q], t.v()[q], p[q].x, p[q].y, p[q].z);
      }
    };
    at(1.0 / 3, 1.0 / 3, 1.0 / 3);
    at(0.5, 0.5, 0.0);
    at(0.0, 0.5, 0.5);
    at(0.5, 0.0, 0.5);
  }
  return c;
}

double modelDiagonal(const std::vector<TopoDS_Face>& faces) {
  Bnd_Box box;
  for (const TopoDS_Face& f : faces) BRepBndLib::Add(f, box);
  return std::sqrt(box.SquareExtent());
}

class Watertight : public ::testing::TestWithParam<const char*> {};

TEST_P(Watertight, NoMoreNakedEdgeThanBRepMeshAndChordalErrorWithinTolerance) {
  const std::string path = kData + "/" + GetParam();
  const SurfaceModel model = readCadFileInProcess(path);
  const std::vector<TopoDS_Face> faces = occtFaces(path);
  ASSERT_EQ(faces.size(), model.faces.size());
  std::vector<bool> converted;
  for (const ModelFace& f : model.faces) converted.push_back(f.surface->kind() != "unconverted");
  const Tessellation t(model, {});
  const double tolerance = t.effectiveTolerance(), eps = 1e-7 * modelDiagonal(faces);
  Soup ours{t.positions(), {}};
  for (std::size_t k = 0; k < t.triangles().size(); k += 3)
    ours.triangles.push_back({t.triangles()[k], t.triangles()[k + 1], t.triangles()[k + 2]});
  const Soup occt = brepMeshSoup(faces, converted, tolerance);
  const double nakedOurs = nakedEdgeLength(ours, eps), nakedOcct = nakedEdgeLength(occt, eps);
  const Chordal chordal = chordalError(model, t);
  std::printf(
      "%s: tolerance %.4g; triangles ours %zu, BRepMesh %zu; naked edge length ours %.6g, BRepMesh %.6g; "
      "chordal error %.4g (face %d) beyond a vertex gap of %.3g\n",
      GetParam(), tolerance, t.triangleCount(), occt.triangles.size(), nakedOurs, nakedOcct, chordal.worst,
      chordal.worstFace, chordal.gap);
  EXPECT_LE(nakedOurs, nakedOcct + eps);
  EXPECT_LE(chordal.worst, tolerance);
}

INSTANTIATE_TEST_SUITE_P(CadFiles, Watertight,
                         ::testing::Values("cad_sample.step", "cad_sample.igs", "screw.step",
                                           "face_recognition_sample_part.stp", "cad_skipped_face.step"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace ab
