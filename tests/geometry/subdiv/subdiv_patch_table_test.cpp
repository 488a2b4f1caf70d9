// SubdivFace evaluates every point through the mesh's one Far::PatchTable and Far::PatchMap; the reference is
// Bfr (SubdivBfrReference: a Bfr::Surface and its patch points per face, what SubdivFace did before). At 1000
// seeded random (face, s, t) per face type the two agree to 1e-12 relative in P and all first and second
// derivatives: regular and boundary Catmull-Clark quads (a jittered open grid), irregular quads (a cube),
// semi-sharp and infinitely sharp creases and corners, n-gon sub-faces (triangles, pentagons, a hexagon),
// Loop triangles (icosahedron, an open fan with a boundary), holes and bilinear faces.
#include "geometry/model/gpu_encoding.h"
#include "geometry/subdiv/subdiv_bfr.h"
#include "geometry/subdiv/subdiv_surface.h"
#include "tests/geometry/subdiv/subdiv_test_meshes.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace ab {
namespace {

struct Worst {
  double relative = 0.0;
  int compared = 0;
};

// 1000 random points on the faces of `mesh` that have a limit surface (n-gon tiles and Loop triangles:
// covered parameters only); each quantity relative to its largest magnitude over the mesh's samples
// (second derivatives vanish on flat regions, so a pointwise relative error would divide by zero).
Worst compare(const ControlMesh& mesh, SubdivScheme scheme, std::uint64_t seed) {
  const SurfaceModel model = buildSubdivModel(mesh, scheme);
  const SubdivBfrReference bfr(mesh, scheme);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<SurfaceSample> ours, ref;
  while (ours.size() < 1000) {
    const int f = static_cast<int>(rng() % model.faces.size());
    const auto& face = static_cast<const SubdivFace&>(*model.faces[f].surface);
    EXPECT_EQ(face.hasLimitSurface(), bfr.hasLimitSurface(f)) << "face " << f;
    EXPECT_EQ(face.isRegular(), bfr.isRegular(f)) << "face " << f;
    const double s = unit(rng), t = unit(rng);
    if (!bfr.hasLimitSurface(f) || !face.coversParameter(s, t)) {
      EXPECT_TRUE(std::isnan(face.evaluate(s, t).p.x)) << "face " << f << " at " << s << "," << t;
      continue;
    }
    ours.push_back(face.evaluate(s, t));
    ref.push_back(bfr.evaluate(f, s, t));
  }
  double scale[6] = {0, 0, 0, 0, 0, 0};
  for (const SurfaceSample& r : ref) {
    const glm::dvec3 q[6] = {r.p, r.su, r.sv, r.suu, r.suv, r.svv};
    for (int k = 0; k < 6; ++k) scale[k] = std::max(scale[k], glm::length(q[k]));
  }
  Worst w;
  for (size_t i = 0; i < ours.size(); ++i) {
    const SurfaceSample &a = ours[i], &b = ref[i];
    const glm::dvec3 x[6] = {a.p, a.su, a.sv, a.suu, a.suv, a.svv}, y[6] = {b.p, b.su, b.sv, b.suu, b.suv, b.svv};
    for (int k = 0; k < 6; ++k) {
      const double e = glm::length(x[k] - y[k]) / std::max(scale[k], 1e-300);
      if (!(e <= w.relative)) w.relative = std::isnan(e) ? INFINITY : e;
    }
    ++w.compared;
  }
  return w;
}

TEST(SubdivPatchTable, EqualsBfrAtRandomPointsOfEveryFaceType) {
  const std::vector<test::FaceType> types = test::subdivFaceTypes();
  std::uint64_t seed = 1;
  for (const test::FaceType& type : types) {
    const Worst w = compare(type.mesh, type.scheme, seed++);
    EXPECT_EQ(w.compared, 1000) << type.name;
    EXPECT_LE(w.relative, type.tolerance) << type.name;
    char worst[32];
    std::snprintf(worst, sizeof worst, "%.3g", w.relative);
    RecordProperty("worst_relative_" + std::to_string(seed - 1), worst);
  }
}

// A regular Catmull-Clark face's GPU encoding is its B-spline patch converted to Bernstein form (boundary
// phantom points folded in): the Bezier patch equals SubdivFace::evaluate at random points to rounding, on
// every face type's regular faces (the jittered open grid has boundary and corner faces).
TEST(SubdivPatchTable, RegularFacesEncodeAsTheirBezierPatch) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int encoded = 0;
  for (const test::FaceType& type : test::subdivFaceTypes()) {
    if (type.scheme != SubdivScheme::Catmark) continue;
    const SurfaceModel model = buildSubdivModel(type.mesh, type.scheme);
    GpuEncodingCache cache;
    for (size_t f = 0; f < model.faces.size(); ++f) {
      const auto& face = static_cast<const SubdivFace&>(*model.faces[f].surface);
      std::vector<double> knots;
      std::vector<glm::dvec4> cps;
      std::vector<shared::SubPatch> subPatches;
      std::vector<int> patchPoints;
      shared::FaceParams fp{};
      shared::PatchFace pf{};
      GpuFaceEncoder out{knots, cps, subPatches, patchPoints, fp, pf, cache};
      const int kind = face.encodeForGpu(model.faces[f].domain, out);
      if (!face.isRegular()) {
        EXPECT_NE(kind, shared::kFaceNurbs) << type.name << " face " << f;
        continue;
      }
      ASSERT_EQ(kind, shared::kFaceNurbs) << type.name << " face " << f;
      ASSERT_EQ(cps.size(), 16u);
      ++encoded;
      double size = 0.0;
      for (const glm::dvec4& c : cps) size = std::max(size, glm::length(glm::dvec3(c) - glm::dvec3(cps[0])));
      for (int k = 0; k < 20; ++k) {
        const double s = unit(rng), t = unit(rng);
        const double bs[4] = {(1 - s) * (1 - s) * (1 - s), 3 * s * (1 - s) * (1 - s), 3 * s * s * (1 - s), s * s * s};
        const double bt[4] = {(1 - t) * (1 - t) * (1 - t), 3 * t * (1 - t) * (1 - t), 3 * t * t * (1 - t), t * t * t};
        glm::dvec3 p(0.0);
        for (int b = 0; b < 4; ++b)
          for (int a = 0; a < 4; ++a) p += bs[a] * bt[b] * glm::dvec3(cps[static_cast<size_t>(4 * b + a)]);
        EXPECT_LE(glm::length(p - face.evaluate(s, t).p), 1e-12 * size) << type.name << " face " << f;
      }
    }
  }
  EXPECT_GT(encoded, 100);
}

}  // namespace
}  // namespace ab
