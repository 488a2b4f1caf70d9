// Point inversion (ClosestPointFinder: Embree point query seeds + exact Newton) against independent
// references: round trips (a surface point pushed along its normal comes back to its (u,v), at the offset
// as distance) on the torus, the sphere, random rational NURBS and a Catmull-Clark surface; the torus's
// closed-form distance near its axis, where every point of a circle is nearly as near; dense sampling plus
// local refinement (brute force) and OpenCASCADE's GeomAPI_ProjectPointOnSurf on a strongly curved bowl.
#include "geometry/analysis/closest_point.h"
#include "geometry/analysis/triangle_index.h"
#include "geometry/subdiv/subdiv_surface.h"
#include "tests/geometry/occt_peer.h"
#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>
#include <GeomAPI_ProjectPointOnSurf.hxx>

#include <cmath>
#include <random>

namespace ab {
namespace {

SurfaceModel modelOf(std::shared_ptr<const Surface> s) {
  SurfaceModel m;
  m.addFace(std::move(s));
  return m;
}

glm::dvec3 unitNormal(const SurfaceSample& s) { return glm::normalize(glm::cross(s.su, s.sv)); }

// Pushes `count` random points of `face` (parameters in the inner `margin`-shrunk domain) along the normal
// by up to `maxOffset` and checks that they come back.
void expectRoundTrips(const SurfaceModel& model, int face, int count, double margin, double maxOffset,
                      std::uint64_t seed) {
  const ClosestPointFinder finder(model);
  const ModelFace& f = model.faces[static_cast<std::size_t>(face)];
  const ParamDomain& d = f.domain;
  ParamDomain inner{d.u0 + margin * (d.u1 - d.u0), d.u1 - margin * (d.u1 - d.u0), d.v0 + margin * (d.v1 - d.v0),
                    d.v1 - margin * (d.v1 - d.v0)};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> offset(-maxOffset, maxOffset);
  int done = 0;
  for (const auto& [u, v] : test::randomParameters(inner, count, seed)) {
    const SurfaceSample s = f.surface->evaluate(u, v);
    const double h = offset(rng);
    const glm::dvec3 x = s.p + h * unitNormal(s);
    const std::optional<ClosestPoint> c = finder.find(x);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->location.face, face);
    EXPECT_NEAR(c->location.u, u, 1e-10) << "v " << v << " offset " << h;
    EXPECT_NEAR(c->location.v, v, 1e-10) << "u " << u << " offset " << h;
    EXPECT_NEAR(c->distance, std::abs(h), 1e-10);
    EXPECT_TRUE(c->converged);
    ++done;
  }
  EXPECT_EQ(done, count);
}

TEST(ClosestPoint, TorusRoundTrips) {
  expectRoundTrips(modelOf(std::make_shared<NurbsSurface>(test::makeTorus())), 0, 300, 0.001, 0.5, 1);
}

TEST(ClosestPoint, SphereRoundTrips) {
  // Away from the poles, where u is undefined.
  expectRoundTrips(modelOf(std::make_shared<NurbsSurface>(test::makeUnitSphere())), 0, 300, 0.03, 0.4, 2);
}

TEST(ClosestPoint, RandomRationalNurbsRoundTrips) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE(seed);
    test::RandomSurfaceSpec spec;
    spec.degreeU = 1 + static_cast<int>(seed % 4);
    spec.degreeV = 1 + static_cast<int>((seed / 2) % 4);
    spec.clamped = seed % 3 != 0;
    spec.domainStart = -0.5 * static_cast<double>(seed);
    spec.domainLength = 0.25 + 0.5 * static_cast<double>(seed % 5);
    spec.maxMultiplicity = 1;  // C1 or better: the normal is continuous, so S + h N projects back onto S
    if (spec.degreeU < 2 || spec.degreeV < 2) continue;
    expectRoundTrips(modelOf(std::make_shared<NurbsSurface>(test::makeRandomSurface(seed, spec))), 0, 60, 0.02, 0.01,
                     seed);
  }
}

TEST(ClosestPoint, CatmullClarkRoundTrips) {
  // A cube control mesh: six faces around extraordinary vertices of valence 3.
  ControlMesh m;
  for (int v = 0; v < 8; ++v) m.points.push_back({v & 1 ? 1.0 : -1.0, v & 2 ? 1.0 : -1.0, v & 4 ? 1.0 : -1.0});
  for (auto f : {std::vector<int>{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}) {
    m.faceSizes.push_back(4);
    m.faceVertices.insert(m.faceVertices.end(), f.begin(), f.end());
  }
  const SurfaceModel model = buildSubdivModel(m, SubdivScheme::Catmark);
  for (int face = 0; face < 6; ++face) expectRoundTrips(model, face, 40, 0.05, 0.1, 10 + face);
}

// Distance from x to the torus (R, r) about z in closed form.
double torusDistance(const glm::dvec3& x, double R = 3.0, double r = 1.0) {
  return std::abs(std::hypot(std::hypot(x.x, x.y) - R, x.z) - r);
}

double occtDistance(const NurbsSurface& s, const glm::dvec3& x) {
  const ParamDomain d = s.domain();
  GeomAPI_ProjectPointOnSurf p(gp_Pnt(x.x, x.y, x.z), test::toOcctSurface(s), d.u0, d.u1, d.v0, d.v1);
  return p.NbPoints() > 0 ? p.LowerDistance() : std::nan("");
}

TEST(ClosestPoint, NearTheTorusAxisIsGlobal) {
  const auto torus = std::make_shared<NurbsSurface>(test::makeTorus());
  const SurfaceModel model = modelOf(torus);
  const ClosestPointFinder finder(model);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> axis(-1e-3, 1e-3), height(-0.8, 0.8);
  for (int i = 0; i < 100; ++i) {
    const glm::dvec3 x(axis(rng), axis(rng), height(rng));
    const std::optional<ClosestPoint> c = finder.find(x);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->distance, torusDistance(x), 1e-10) << x.x << " " << x.y << " " << x.z;
    EXPECT_NEAR(glm::length(c->point - x), c->distance, 1e-12);
    EXPECT_LE(c->distance, occtDistance(*torus, x) + 1e-10);
  }
}

// A bowl z = 2 (x^2 + y^2) (bicubic, 6 x 6): from points near its axis many surface points are almost
// equally near, with several local minima on rings.
std::shared_ptr<NurbsSurface> bowl() {
  std::vector<glm::dvec3> pts;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) {
      const double x = -1 + 0.4 * i, y = -1 + 0.4 * j;
      pts.push_back({x, y, 2 * (x * x + y * y) + 0.05 * std::sin(3 * i + j)});
    }
  const std::vector<double> knots = {0, 0, 0, 0, 1, 2, 3, 3, 3, 3};
  return std::make_shared<NurbsSurface>(3, 3, knots, knots, 6, 6, pts);
}

// Dense sampling of the face plus local refinement from the best samples.
double bruteForceDistance(const ModelFace& face, const glm::dvec3& x, double size) {
  const ParamDomain& d = face.domain;
  constexpr int n = 160;
  std::vector<std::pair<double, glm::dvec2>> samples;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double u = d.u0 + (d.u1 - d.u0) * i / n, v = d.v0 + (d.v1 - d.v0) * j / n;
      samples.push_back({glm::length(face.surface->evaluate(u, v).p - x), {u, v}});
    }
  std::partial_sort(samples.begin(), samples.begin() + 40, samples.end(),
                    [](const auto& a, const auto& b) { return a.first < b.first; });
  double best = samples.front().first;
  for (int k = 0; k < 40; ++k)
    best = std::min(best, refineClosestPoint(face, 0, samples[k].second.x, samples[k].second.y, x, size).distance);
  return best;
}

TEST(ClosestPoint, StronglyCurvedBowlMatchesBruteForceAndOcct) {
  const auto surface = bowl();
  const SurfaceModel model = modelOf(surface);
  const ClosestPointFinder finder(model);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> side(-0.05, 0.05), height(0.1, 1.5);
  int occtWorse = 0;
  for (int i = 0; i < 30; ++i) {
    const glm::dvec3 x(side(rng), side(rng), height(rng));
    const std::optional<ClosestPoint> c = finder.find(x);
    ASSERT_TRUE(c);
    const double brute = bruteForceDistance(model.faces[0], x, finder.modelSize());
    EXPECT_NEAR(c->distance, brute, 1e-10) << x.x << " " << x.y << " " << x.z;
    const double occt = occtDistance(*surface, x);
    EXPECT_LE(c->distance, occt + 1e-10);
    if (occt > c->distance + 1e-9) ++occtWorse;
  }
  RecordProperty("occt_local_minima", occtWorse);
}

TEST(ClosestPoint, CoarseSeedMeshStillFindsTheGlobalMinimum) {
  // A ridge z = -2 x^2 (quadratic in x, linear in y) seen from below, beyond its focal distance: two
  // flank points are almost equally near. With a seed mesh 50x coarser than the default the nearest
  // triangle is often on the worse flank, and only refining every patch within d + 4 tau finds the better.
  // A knot inserted at u = 0.3 keeps the surface and makes the seed mesh asymmetric (grid lines include it).
  const glm::dvec2 b0(-1, -2), b1(0, 2), b2(1, -2);
  std::vector<glm::dvec3> pts;
  for (double y : {-1.0, 1.0})
    for (const glm::dvec2 xz : {b0, 0.7 * b0 + 0.3 * b1, 0.7 * b1 + 0.3 * b2, b2}) pts.push_back({xz.x, y, xz.y});
  const SurfaceModel model = modelOf(std::make_shared<NurbsSurface>(2, 1, std::vector<double>{0, 0, 0, 0.3, 1, 1, 1},
                                                                    std::vector<double>{0, 0, 1, 1}, 4, 2, pts));
  ClosestPointOptions coarse;
  coarse.tolerance = 0.05;
  const ClosestPointFinder finder(model, -1, coarse);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> side(-1e-3, 1e-3), depth(-1.5, -1.0), along(-0.5, 0.5);
  for (int i = 0; i < 40; ++i) {
    const glm::dvec3 x(side(rng), along(rng), depth(rng));
    const std::optional<ClosestPoint> c = finder.find(x);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->distance, bruteForceDistance(model.faces[0], x, finder.modelSize()), 1e-10)
        << x.x << " " << x.y << " " << x.z;
  }
}

TEST(ClosestPoint, OneFaceOnlyAndBoundaryMinima) {
  // Points beyond the bowl's rim project onto the rim (a domain edge), with the gradient pointing out.
  const SurfaceModel model = modelOf(bowl());
  const ClosestPointFinder finder(model, 0);
  const ModelFace& f = model.faces[0];
  for (double u : {0.3, 1.5, 2.7}) {
    const SurfaceSample s = f.surface->evaluate(u, 0.0);
    const glm::dvec3 out = s.p - 0.2 * glm::normalize(s.sv) + 0.01 * unitNormal(s);
    const std::optional<ClosestPoint> c = finder.find(out);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->location.v, 0.0);
    EXPECT_NEAR(c->distance, bruteForceDistance(f, out, finder.modelSize()), 1e-10);
    EXPECT_TRUE(c->converged);
  }
}

// `count` separate triangles of about `size` around random centres in [-1,1]^3 (positions p, indices t).
void randomTriangles(std::mt19937_64& rng, std::uint32_t count, double size, std::vector<glm::dvec3>& p,
                     std::vector<std::uint32_t>& t) {
  std::uniform_real_distribution<double> coord(-1, 1);
  for (std::uint32_t i = 0; i < count; ++i) {
    const glm::dvec3 c(coord(rng), coord(rng), coord(rng));
    for (int k = 0; k < 3; ++k) p.push_back(c + size * glm::dvec3(coord(rng), coord(rng), coord(rng)));
    t.insert(t.end(), {3 * i, 3 * i + 1, 3 * i + 2});
  }
}

TEST(TriangleIndex, NearestIsTheClosestTriangleOfAllAndRaysHit) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coord(-1, 1);
  std::vector<glm::dvec3> p;
  std::vector<std::uint32_t> t;
  randomTriangles(rng, 200, 0.1, p, t);
  const TriangleIndex index(p, t);
  for (int q = 0; q < 100; ++q) {
    const glm::dvec3 x(2 * coord(rng), 2 * coord(rng), 2 * coord(rng));
    double best = 1e300;
    for (std::uint32_t i = 0; i < 200; ++i) {
      const glm::dvec3 w = closestPointBarycentric(x, p[3 * i], p[3 * i + 1], p[3 * i + 2]);
      best = std::min(best, glm::length(w.x * p[3 * i] + w.y * p[3 * i + 1] + w.z * p[3 * i + 2] - x));
    }
    const std::vector<TriangleNear> near = index.nearest(x, 0.0);
    ASSERT_FALSE(near.empty());
    EXPECT_DOUBLE_EQ(near.front().distance, best);
    // A ray towards the centroid of the nearest triangle hits a triangle no farther than that centroid, at
    // the point its barycentric coordinates give.
    const std::uint32_t* tri = index.triangle(near.front().triangle);
    const glm::dvec3 target = (p[tri[0]] + p[tri[1]] + p[tri[2]]) / 3.0;
    const glm::dvec3 dir = glm::normalize(target - x);
    const std::optional<TriangleRayHit> hit = index.intersect(x, dir);
    ASSERT_TRUE(hit);
    EXPECT_LE(hit->t, glm::length(target - x) * (1 + 1e-5) + 1e-6);
    const std::uint32_t* h = index.triangle(hit->triangle);
    const glm::dvec3 at = hit->bary.x * p[h[0]] + hit->bary.y * p[h[1]] + hit->bary.z * p[h[2]];
    EXPECT_LT(glm::length(at - (x + hit->t * dir)), 1e-5);
  }
}

// A ray Embree cannot trace (NaN or beyond float range, a zero direction, a negative tnear) hits nothing
// instead of tripping Embree's ray.valid() assertion.
TEST(TriangleIndex, RaysThatCannotBeTracedHitNothing) {
  const TriangleIndex index({{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}, {0, 1, 2});
  const glm::dvec3 up(0, 0, 1), from(0, 0, -1);
  ASSERT_TRUE(index.intersect(from, up));
  const double nan = std::nan(""), huge = 1e300;
  EXPECT_FALSE(index.intersect({nan, 0, -1}, up));
  EXPECT_FALSE(index.intersect(from, {0, nan, 1}));
  EXPECT_FALSE(index.intersect({0, 0, -huge}, up));
  EXPECT_FALSE(index.intersect(from, {0, 0, 0}));
  EXPECT_FALSE(index.intersect(from, up, nan));
  EXPECT_FALSE(index.intersect(from, up, -1.0));
}

// The rays-only index (compact BVH, medium quality, no copies) finds the same nearest hit as the full one:
// random rays through a cloud of overlapping triangles, each hit checked against a brute-force ray cast.
TEST(TriangleIndex, RaysOnlyHitsWhatTheFullIndexAndBruteForceHit) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-1, 1);
  std::vector<glm::dvec3> p;
  std::vector<std::uint32_t> t;
  randomTriangles(rng, 300, 0.2, p, t);
  const TriangleIndex full(p, t);
  const TriangleIndex rays(p, t, TriangleIndex::RaysOnly{});
  EXPECT_EQ(rays.triangleCount(), 300u);
  int hits = 0;
  for (int q = 0; q < 500; ++q) {
    const glm::dvec3 from(3 * coord(rng), 3 * coord(rng), 3 * coord(rng));
    const glm::dvec3 dir = glm::normalize(glm::dvec3(coord(rng), coord(rng), coord(rng)) * 0.5 - from);
    const std::optional<TriangleRayHit> a = full.intersect(from, dir), b = rays.intersect(from, dir);
    ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << q;
    if (!a) continue;
    ++hits;
    EXPECT_EQ(a->triangle, b->triangle) << "ray " << q;
    EXPECT_NEAR(a->t, b->t, 1e-5 * (1 + a->t));
    // Brute force (Moller-Trumbore in double): no triangle is hit nearer than b.
    double nearest = 1e300;
    for (std::uint32_t i = 0; i < 300; ++i) {
      const glm::dvec3 e1 = p[3 * i + 1] - p[3 * i], e2 = p[3 * i + 2] - p[3 * i], h = glm::cross(dir, e2);
      const double det = glm::dot(e1, h);
      if (std::abs(det) < 1e-14) continue;
      const glm::dvec3 s = from - p[3 * i];
      const double u = glm::dot(s, h) / det;
      const glm::dvec3 qv = glm::cross(s, e1);
      const double v = glm::dot(dir, qv) / det, d = glm::dot(e2, qv) / det;
      if (u >= 0 && v >= 0 && u + v <= 1 && d > 0) nearest = std::min(nearest, d);
    }
    EXPECT_NEAR(b->t, nearest, 1e-4 * (1 + nearest)) << "ray " << q;
  }
  EXPECT_GT(hits, 100);
}

}  // namespace
}  // namespace ab
