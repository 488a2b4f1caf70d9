// Watertight B-rep tessellation (issue 12): on real CAD files, our mesh, welded by position at 1e-7 of the
// model size, must have no more naked (one-triangle) edge length than OpenCASCADE's BRepMesh_IncrementalMesh
// gives at the same deflection on the same faces (IGES sewn as the reader sews), and its chordal error
// at every triangle's edge midpoints and centroid, measured against the exact surface at the (u,v)
// midpoint, must stay below the tolerance (beyond the file's own gap between edge curve and surface).
#include "geometry/tessellation/tessellation.h"
#include "io/cad_reader.h"
#include "tests/io/mesh_welding.h"

#include <gtest/gtest.h>

#include <algorithm>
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

// Issue 12: every interior knot line of a face is a chain of mesh edges over the whole stretch that lies
// inside the face's boundary, up to the trim itself. The stretches come from the reader's edge samples
// (the face's loops through their pcurves, even-odd along the line), not from the tessellation.
struct KnotCoverage {
  int lines = 0;          // knot-line stretches inside a face
  double worstGap = 0.0;  // largest length of a stretch without mesh edges, relative to the face's range
  int worstFace = -1;
};

KnotCoverage knotCoverage(const SurfaceModel& model, const Tessellation& t) {
  KnotCoverage out;
  std::vector<std::vector<std::size_t>> faceEdges(model.faces.size());
  for (std::size_t e = 0; e < t.edges().size(); ++e) {
    const TessellationEdge& edge = t.edges()[e];
    if (t.faceIds()[edge.a] == t.faceIds()[edge.b])
      faceEdges[static_cast<std::size_t>(t.faceIds()[edge.a])].push_back(e);
  }
  for (std::size_t f = 0; f < model.faces.size(); ++f) {
    const ModelFace& face = model.faces[f];
    if (face.boundary.empty() || face.surface->kind() == "unconverted") continue;
    // The face's loops from the reader's edge samples; per segment the edge it belongs to.
    struct LoopPoint {
      glm::dvec2 uv;
      const ModelEdge* edge;
    };
    std::vector<std::vector<LoopPoint>> loops;
    for (const std::vector<LoopEdge>& loop : face.boundary) {
      std::vector<LoopPoint> pts;
      for (const LoopEdge& le : loop) {
        const ModelEdge& edge = model.edges[static_cast<std::size_t>(le.edge)];
        const std::vector<glm::dvec2>& uv = edge.uses[static_cast<std::size_t>(le.use)].uv;
        for (std::size_t q = 0; q + 1 < uv.size(); ++q) pts.push_back({uv[le.reversed ? uv.size() - 1 - q : q], &edge});
      }
      loops.push_back(std::move(pts));
    }
    const FaceGrid& g = t.faceGrid(static_cast<int>(f));
    for (int axis = 0; axis < 2; ++axis) {
      const std::vector<double>& lines = axis == 0 ? g.u : g.v;
      const std::vector<bool>& isBreak = axis == 0 ? g.uIsBreak : g.vIsBreak;
      for (std::size_t c = 1; c + 1 < lines.size(); ++c) {
        if (!isBreak[c]) continue;
        const double x = lines[c];
        struct Crossing {
          double at;
          const ModelEdge* edge;
        };
        std::vector<Crossing> cross;
        for (const std::vector<LoopPoint>& loop : loops)
          for (std::size_t i = 0; i < loop.size(); ++i) {
            const glm::dvec2 a = loop[i].uv, b = loop[(i + 1) % loop.size()].uv;
            if ((a[axis] > x) != (b[axis] > x))
              cross.push_back(
                  {a[1 - axis] + (x - a[axis]) / (b[axis] - a[axis]) * (b[1 - axis] - a[1 - axis]), loop[i].edge});
          }
        std::sort(cross.begin(), cross.end(), [](const Crossing& p, const Crossing& q) { return p.at < q.at; });
        // Mesh edges along the line; at a degenerate edge (a pole: one point, many (u,v)) the line's last
        // mesh edge may end at a pole vertex of another u, since the triangles at the pole's own (u,v)
        // collapse: it covers the line up to the pole.
        std::vector<std::pair<double, double>> covered;
        for (std::size_t e : faceEdges[f]) {
          const TessellationEdge& edge = t.edges()[e];
          auto on = [&](std::uint32_t k) { return (axis == 0 ? t.u()[k] : t.v()[k]) == x; };
          auto along = [&](std::uint32_t k) { return axis == 0 ? t.v()[k] : t.u()[k]; };
          if (on(edge.a) && on(edge.b)) {
            covered.emplace_back(std::min(along(edge.a), along(edge.b)), std::max(along(edge.a), along(edge.b)));
            continue;
          }
          for (int side = 0; side < 2; ++side) {
            const std::uint32_t k = side == 0 ? edge.a : edge.b, other = side == 0 ? edge.b : edge.a;
            if (!on(k)) continue;
            for (const Crossing& cr : cross)
              if (cr.edge->degenerate && glm::length(t.positions()[other] - cr.edge->points.front()) <= 1e-12)
                covered.emplace_back(std::min(along(k), cr.at), std::max(along(k), cr.at));
          }
        }
        std::sort(covered.begin(), covered.end());
        for (std::size_t s = 0; s + 1 < cross.size(); s += 2) {
          const double lo = cross[s].at, hi = cross[s + 1].at;
          if (!(hi > lo)) continue;
          ++out.lines;
          // Walk the stretch: the uncovered length (gaps between the sorted covered intervals).
          double reach = lo, gap = 0.0;
          for (const auto& [a, b] : covered) {
            if (b <= reach || a >= hi) continue;
            if (a > reach) gap += a - reach;
            reach = std::max(reach, b);
          }
          if (reach < hi) gap += hi - reach;
          // Relative to the face's parameter range along the line: a stretch of round-off length (a knot
          // line through a loop corner) has no mesh edge and needs none.
          const double extent = axis == 0 ? face.domain.v1 - face.domain.v0 : face.domain.u1 - face.domain.u0;
          if (gap / extent > out.worstGap) {
            out.worstGap = gap / extent;
            out.worstFace = static_cast<int>(f);
          }
        }
      }
    }
  }
  return out;
}

TEST_P(Watertight, EveryKnotLineIsMeshEdgesUpToTheTrim) {
  const SurfaceModel model = readCadFileInProcess(kData + "/" + GetParam());
  const Tessellation t(model, {});
  const KnotCoverage k = knotCoverage(model, t);
  std::printf("%s: %d knot-line stretches inside faces, largest uncovered part %.3g (face %d)\n", GetParam(), k.lines,
              k.worstGap, k.worstFace);
  EXPECT_LE(k.worstGap, 1e-9);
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
