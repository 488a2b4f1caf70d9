// Watertight B-rep tessellation (issue 12): on real CAD files, our mesh, welded by position at 1e-7 of the
// model size, must have no more naked (one-triangle) edge length than OpenCASCADE's BRepMesh_IncrementalMesh
// gives at the same deflection on the same faces (IGES sewn as the reader sews), and its chordal error
// at every triangle's edge midpoints and centroid, measured against the exact surface at the (u,v)
// midpoint, must stay below the tolerance (beyond the file's own gap between edge curve and surface).
#include "geometry/tessellation.h"
#include "io/cad_reader.h"
#include "tests/io/mesh_welding.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace ab {
namespace {

const std::string kData = AB_TEST_DATA_DIR;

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
      }
    };
    at(1.0 / 3, 1.0 / 3, 1.0 / 3);
    at(0.5, 0.5, 0.0);
    at(0.0, 0.5, 0.5);
    at(0.5, 0.0, 0.5);
  }
  return c;
}

class Watertight : public ::testing::TestWithParam<const char*> {};

TEST_P(Watertight, NoMoreNakedEdgeThanBRepMeshAndChordalErrorWithinTolerance) {
  const std::string path = kData + "/" + GetParam();
  const SurfaceModel model = readCadFileInProcess(path);
  const std::vector<TopoDS_Face> faces = test::readOcctFaces(path);
  ASSERT_EQ(faces.size(), model.faces.size());
  std::vector<bool> converted;
  for (const ModelFace& f : model.faces) converted.push_back(f.surface->kind() != "unconverted");
  const Tessellation t(model, {});
  const double tolerance = t.effectiveTolerance(), eps = 1e-7 * test::facesDiagonal(faces);
  test::Soup ours{t.positions(), {}};
  for (std::size_t k = 0; k < t.triangles().size(); k += 3)
    ours.triangles.push_back({t.triangles()[k], t.triangles()[k + 1], t.triangles()[k + 2]});
  const test::Soup occt = test::brepMeshSoup(faces, converted, tolerance);
  const double nakedOurs = test::nakedEdgeLength(ours, eps), nakedOcct = test::nakedEdgeLength(occt, eps);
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
                                           "face_recognition_sample_part.stp", "cad_skipped_face.step",
                                           "as1_pe_203.stp"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace ab
