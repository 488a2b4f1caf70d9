// measuredChordalError (geometry/analysis/chordal_error.h): zero on a plane, on the unit sphere at least the
// sagitta of every triangle (its centroid's depth below the sphere) and within the tolerance the mesher aimed
// at, the same for every thread count.
#include "geometry/analysis/chordal_error.h"
#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <memory>

namespace ab {
namespace {

SurfaceModel modelOf(const NurbsSurface& s) {
  SurfaceModel m;
  m.addFace(std::make_shared<NurbsSurface>(s));
  return m;
}

TEST(ChordalError, ZeroOnAPlane) {
  SurfaceModel plane;
  plane.addFace(std::make_shared<NurbsSurface>(1, 1, std::vector<double>{0, 0, 1, 1}, std::vector<double>{0, 0, 1, 1},
                                               2, 2,
                                               std::vector<glm::dvec3>{{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {2, 1, 0}}));
  const Tessellation t(plane, {});
  EXPECT_LT(measuredChordalError(plane, t), 1e-15);
}

TEST(ChordalError, SphereAtLeastTheSagittaAndWithinTheAimedTolerance) {
  const SurfaceModel sphere = modelOf(test::makeUnitSphere());
  for (double tol : {1e-2, 1e-3}) {
    TessellationOptions o;
    o.chordalTolerance = tol;
    const Tessellation t(sphere, {}, o);
    // A triangle with corners on the unit sphere: its centroid lies 1 - |c| below the surface, and the
    // surface point at the centroid's (u,v) is at least that far from it.
    double sagitta = 0.0;
    const auto& tri = t.triangles();
    for (std::size_t k = 0; k < tri.size(); k += 3) {
      const glm::dvec3 c = (t.positions()[tri[k]] + t.positions()[tri[k + 1]] + t.positions()[tri[k + 2]]) / 3.0;
      sagitta = std::max(sagitta, 1.0 - glm::length(c));
    }
    const double measured = measuredChordalError(sphere, t, 1);
    EXPECT_GE(measured, sagitta * (1 - 1e-12));
    EXPECT_LE(measured, t.effectiveTolerance());
    EXPECT_GT(measured, 0.05 * t.effectiveTolerance());
    EXPECT_EQ(measuredChordalError(sphere, t, 4), measured);
  }
}

}  // namespace
}  // namespace ab
