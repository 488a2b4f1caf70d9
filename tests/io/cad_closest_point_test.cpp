// Point inversion on trimmed CAD faces read from the STEP files in tests/data: round trips inside the
// trimmed regions, and points over holes and outside the trims land on the trimmed face (inside it or on
// its loops), never in a hole, no farther than the nearest of dense samples of the trimmed region.
#include "geometry/analysis/closest_point.h"
#include "geometry/brep/trim_region.h"
#include "io/cad_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

namespace ab {
namespace {

const std::string kData = AB_TEST_DATA_DIR;

glm::dvec3 unitNormal(const SurfaceSample& s) { return glm::normalize(glm::cross(s.su, s.sv)); }

// Distance in (u,v) from a location to the face's loops (0 on a loop).
double loopDistance(const ModelFace& f, const SurfaceLocation& loc) {
  const glm::dvec2 uv(loc.u, loc.v);
  return glm::length(closestTrimPoint(f, uv, {1.0, 1.0}) - uv);
}

bool onTrimmedFace(const ModelFace& f, const SurfaceLocation& loc) {
  return insideTrimmedRegion(f, loc.u, loc.v) ||
         loopDistance(f, loc) <= 1e-9 * (f.domain.u1 - f.domain.u0 + f.domain.v1 - f.domain.v0);
}

// Nearest of a dense sample of the trimmed region (grid points inside, points along the loops).
double sampledDistance(const ModelFace& f, const glm::dvec3& x) {
  const ParamDomain b = trimBounds(f);
  double best = std::numeric_limits<double>::infinity();
  constexpr int n = 200;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double u = b.u0 + (b.u1 - b.u0) * i / n, v = b.v0 + (b.v1 - b.v0) * j / n;
      if (insideTrimmedRegion(f, u, v)) best = std::min(best, glm::length(f.surface->evaluate(u, v).p - x));
    }
  for (const TrimLoop& loop : f.trims)
    for (std::size_t k = 0; k < loop.uv.size(); ++k) {
      const glm::dvec2 a = loop.uv[k], c = loop.uv[(k + 1) % loop.uv.size()];
      for (int s = 0; s < 8; ++s) {
        const glm::dvec2 p = a + (c - a) * (s / 8.0);
        best = std::min(best, glm::length(f.surface
                                              ->evaluate(std::clamp(p.x, f.domain.u0, f.domain.u1),
                                                         std::clamp(p.y, f.domain.v0, f.domain.v1))
                                              .p -
                                          x));
      }
    }
  return best;
}

TEST(CadClosestPoint, TrimmedFacesRoundTripAndNeverProjectIntoHoles) {
  int trimmedFaces = 0, holePoints = 0;
  for (const char* name : {"cad_sample.step", "face_recognition_sample_part.stp"}) {
    SCOPED_TRACE(name);
    const SurfaceModel model = readCadFile((std::filesystem::path(kData) / name).string());
    std::mt19937_64 rng(4);
    for (int fi = 0; fi < static_cast<int>(model.faces.size()); ++fi) {
      const ModelFace& f = model.faces[static_cast<std::size_t>(fi)];
      if (f.trims.empty() || !f.surface) continue;
      SCOPED_TRACE(fi);
      ++trimmedFaces;
      const ClosestPointFinder finder(model, fi);
      const double size = finder.modelSize();
      const ParamDomain b = trimBounds(f);
      std::uniform_real_distribution<double> u(b.u0, b.u1), v(b.v0, b.v1), h(-2e-3 * size, 2e-3 * size);
      int inside = 0, outside = 0;
      for (int tries = 0; tries < 4000 && (inside < 6 || outside < 3); ++tries) {
        const double pu = u(rng), pv = v(rng);
        const SurfaceSample s = f.surface->evaluate(pu, pv);
        const glm::dvec3 n = unitNormal(s);
        if (!std::isfinite(n.x)) continue;
        const double offset = h(rng);
        const glm::dvec3 x = s.p + offset * n;
        if (insideTrimmedRegion(f, pu, pv) && inside < 6) {
          // Round trip, away from the loops (a point near a loop may be nearer to the loop's image).
          if (loopDistance(f, {fi, pu, pv}) < 0.05 * (b.u1 - b.u0 + b.v1 - b.v0)) continue;
          ++inside;
          const std::optional<ClosestPoint> c = finder.find(x);
          ASSERT_TRUE(c);
          EXPECT_NEAR(c->location.u, pu, 1e-10);
          EXPECT_NEAR(c->location.v, pv, 1e-10);
          EXPECT_NEAR(c->distance, std::abs(offset), 1e-10 * size);
        } else if (!insideTrimmedRegion(f, pu, pv) && outside < 3) {
          ++outside;
          ++holePoints;
          const std::optional<ClosestPoint> c = finder.find(x);
          ASSERT_TRUE(c);
          EXPECT_TRUE(onTrimmedFace(f, c->location)) << c->location.u << " " << c->location.v;
          EXPECT_NEAR(glm::length(f.surface->evaluate(c->location.u, c->location.v).p - x), c->distance, 1e-9 * size);
          EXPECT_LE(c->distance, sampledDistance(f, x) + 1e-9 * size);
        }
      }
    }
  }
  EXPECT_GT(trimmedFaces, 5);
  EXPECT_GT(holePoints, 10);
}

TEST(CadClosestPoint, WholeModelProjectionsLieOnTrimmedFaces) {
  const SurfaceModel model = readCadFile((std::filesystem::path(kData) / "cad_sample.step").string());
  const ClosestPointFinder finder(model);
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> face(0, static_cast<int>(model.faces.size()) - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0), offset(-0.05, 0.05);
  for (int i = 0; i < 200; ++i) {
    const ModelFace& f = model.faces[static_cast<std::size_t>(face(rng))];
    const ParamDomain& d = f.domain;
    const SurfaceSample s = f.surface->evaluate(d.u0 + unit(rng) * (d.u1 - d.u0), d.v0 + unit(rng) * (d.v1 - d.v0));
    const glm::dvec3 x = s.p + offset(rng) * finder.modelSize() * glm::dvec3(unit(rng), unit(rng), unit(rng));
    const std::optional<ClosestPoint> c = finder.find(x);
    ASSERT_TRUE(c);
    const ModelFace& g = model.faces[static_cast<std::size_t>(c->location.face)];
    EXPECT_TRUE(onTrimmedFace(g, c->location)) << "face " << c->location.face;
  }
}

}  // namespace
}  // namespace ab
