// SubdivSurface against independent references: on a regular grid the Catmull-Clark limit is the uniform
// bicubic B-spline of the same control net (evaluated by our NurbsSurface); elsewhere (Loop on the
// octahedron and icosahedron, Catmark on the cube and on n-gons) derivatives are checked against central
// differences of P, and positions against the convex hull, symmetry and sharp-crease planarity.
#include "geometry/subdiv/subdiv_surface.h"
#include "geometry/nurbs/nurbs_surface.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace ab {
namespace {

// Largest deviation of Su, Sv (central differences of P) and Suu, Suv, Svv (central differences of Su
// and Sv) from the evaluated derivatives at (s,t), relative to max(1, |derivative|).
double finiteDifferenceError(const Surface& surf, double s, double t, double h = 1e-5) {
  const SurfaceSample e = surf.evaluate(s, t);
  const SurfaceSample up = surf.evaluate(s + h, t), um = surf.evaluate(s - h, t);
  const SurfaceSample vp = surf.evaluate(s, t + h), vm = surf.evaluate(s, t - h);
  const glm::dvec3 pairs[][2] = {{e.su, (up.p - um.p) / (2 * h)},    {e.sv, (vp.p - vm.p) / (2 * h)},
                                 {e.suu, (up.su - um.su) / (2 * h)}, {e.suv, (vp.su - vm.su) / (2 * h)},
                                 {e.suv, (up.sv - um.sv) / (2 * h)}, {e.svv, (vp.sv - vm.sv) / (2 * h)}};
  double worst = 0;
  for (const auto& [exact, fd] : pairs)
    worst = std::max(worst, glm::length(exact - fd) / std::max(1.0, glm::length(exact)));
  return worst;
}

bool finite(const SurfaceSample& x) {
  for (const glm::dvec3& v : {x.p, x.su, x.sv, x.suu, x.suv, x.svv})
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;
  return true;
}

void addFace(ControlMesh& m, std::initializer_list<int> vs) {
  m.faceSizes.push_back(static_cast<int>(vs.size()));
  m.faceVertices.insert(m.faceVertices.end(), vs);
}

// Cube [-1,1]^3, vertex index = x + 2y + 4z bits, faces counter-clockwise seen from outside.
ControlMesh cube() {
  ControlMesh m;
  for (int v = 0; v < 8; ++v) m.points.push_back({v & 1 ? 1.0 : -1.0, v & 2 ? 1.0 : -1.0, v & 4 ? 1.0 : -1.0});
  for (auto f :
       {std::initializer_list<int>{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}})
    addFace(m, f);
  return m;
}

// Convex polyhedron about the origin from its vertices: every triple at mutual distance `edge` is a face,
// oriented so that its normal points away from the origin.
ControlMesh triangulatedHull(const std::vector<glm::dvec3>& pts, double edge) {
  ControlMesh m;
  m.points = pts;
  const int n = static_cast<int>(pts.size());
  auto isEdge = [&](int a, int b) { return std::abs(glm::distance(pts[a], pts[b]) - edge) < 1e-9; };
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c) {
        if (!isEdge(a, b) || !isEdge(b, c) || !isEdge(a, c)) continue;
        const bool outward = glm::dot(glm::cross(pts[b] - pts[a], pts[c] - pts[a]), pts[a] + pts[b] + pts[c]) > 0;
        addFace(m, outward ? std::initializer_list<int>{a, b, c} : std::initializer_list<int>{a, c, b});
      }
  return m;
}

ControlMesh octahedron() {
  return triangulatedHull({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}, std::sqrt(2.0));
}

ControlMesh icosahedron() {
  const double g = (1 + std::sqrt(5.0)) / 2, r = std::sqrt(1 + g * g);  // scaled onto the unit sphere
  std::vector<glm::dvec3> pts;
  for (double a : {-1.0, 1.0})
    for (double b : {-g, g}) {
      pts.push_back(glm::dvec3(0, a, b) / r);
      pts.push_back(glm::dvec3(a, b, 0) / r);
      pts.push_back(glm::dvec3(b, 0, a) / r);
    }
  return triangulatedHull(pts, 2 / r);
}

TEST(SubdivSurface, RegularGridEqualsUniformBicubicBSpline) {
  // A jittered nu x nv grid with random heights; control point (i,j) is mesh vertex j*nu + i and NURBS
  // control point (i,j) (u index fastest). Grid face (i,j) has corner 0 at vertex (i,j) and corner 1 at
  // (i+1,j); its uniform B-spline span uses control points i-1..i+2, i.e. knots [i+2, i+3].
  const int nu = 9, nv = 8;
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), height(-1.0, 1.0);
  ControlMesh mesh;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) mesh.points.push_back({i + jitter(rng), j + jitter(rng), height(rng)});
  for (int j = 0; j + 1 < nv; ++j)
    for (int i = 0; i + 1 < nu; ++i)
      addFace(mesh, {j * nu + i, j * nu + i + 1, (j + 1) * nu + i + 1, (j + 1) * nu + i});
  std::vector<double> ku, kv;
  for (int k = 0; k < nu + 4; ++k) ku.push_back(k);
  for (int k = 0; k < nv + 4; ++k) kv.push_back(k);
  const NurbsSurface bspline(3, 3, ku, kv, nu, nv, mesh.points);

  ASSERT_EQ(defaultScheme(mesh), SubdivScheme::Catmark);
  const SurfaceModel model = buildSubdivModel(mesh, SubdivScheme::Catmark);
  ASSERT_EQ(model.faces.size(), static_cast<size_t>((nu - 1) * (nv - 1)));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0;
  int facesChecked = 0;
  // Interior faces whose four corners are interior (valence 4) vertices: 1 <= i, i + 1 <= nu - 2.
  for (int j = 1; j + 2 < nv; ++j)
    for (int i = 1; i + 2 < nu; ++i) {
      const Surface& face = *model.faces[j * (nu - 1) + i].surface;
      EXPECT_EQ(face.kind(), "catmark");
      ++facesChecked;
      std::vector<std::pair<double, double>> st = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.5}};
      for (int k = 0; k < 12; ++k) st.push_back({unit(rng), unit(rng)});
      for (auto [s, t] : st) {
        const SurfaceSample a = face.evaluate(s, t), b = bspline.evaluate(i + 2 + s, j + 2 + t);
        for (auto [x, y] :
             {std::pair{a.p, b.p}, {a.su, b.su}, {a.sv, b.sv}, {a.suu, b.suu}, {a.suv, b.suv}, {a.svv, b.svv}})
          worst = std::max(worst, glm::length(x - y));
        EXPECT_LT(glm::length(a.p - b.p), 1e-10) << "face (" << i << "," << j << ") at " << s << "," << t;
        EXPECT_LT(glm::length(a.su - b.su), 1e-10) << "face (" << i << "," << j << ") at " << s << "," << t;
        EXPECT_LT(glm::length(a.sv - b.sv), 1e-10) << "face (" << i << "," << j << ") at " << s << "," << t;
        EXPECT_LT(glm::length(a.suu - b.suu), 1e-10) << "face (" << i << "," << j << ") at " << s << "," << t;
        EXPECT_LT(glm::length(a.suv - b.suv), 1e-10) << "face (" << i << "," << j << ") at " << s << "," << t;
        EXPECT_LT(glm::length(a.svv - b.svv), 1e-10) << "face (" << i << "," << j << ") at " << s << "," << t;
      }
    }
  EXPECT_EQ(facesChecked, (nu - 3) * (nv - 3));
  RecordProperty("worst_subdiv_vs_bspline", std::to_string(worst));
  // The boundary faces interpolate the boundary ("edge and corner"), so they are not that B-spline.
  const SurfaceSample corner = model.faces[0].surface->evaluate(0, 0);
  EXPECT_LT(glm::length(corner.p - mesh.points[0]), 1e-12);
}

TEST(SubdivSurface, LoopOnTriangleMeshesIsFiniteConsistentAndInsideTheHull) {
  for (const ControlMesh& mesh : {octahedron(), icosahedron()}) {
    ASSERT_EQ(defaultScheme(mesh), SubdivScheme::Loop);
    const SurfaceModel model = buildSubdivModel(mesh, SubdivScheme::Loop);
    ASSERT_EQ(model.faces.size(), mesh.faceSizes.size());
    ASSERT_TRUE(mesh.faceSizes.size() == 8 || mesh.faceSizes.size() == 20);
    for (const ModelFace& f : model.faces) {
      EXPECT_EQ(f.surface->kind(), "loop");
      // (0.3, 0.3) and (1/3, 1/3) lie in the middle (rotated) sub-triangle of Bfr's patch tree, (0.03, 0.04)
      // next to an extraordinary (valence 4 or 5) corner.
      for (auto [s, t] :
           {std::pair{0.3, 0.3}, {0.45, 0.2}, {0.2, 0.45}, {1.0 / 3, 1.0 / 3}, {0.1, 0.6}, {0.03, 0.04}}) {
        const SurfaceSample x = f.surface->evaluate(s, t);
        ASSERT_TRUE(finite(x)) << "at " << s << "," << t;
        EXPECT_LT(finiteDifferenceError(*f.surface, s, t), 1e-6) << "at " << s << "," << t;
        // Vertices lie on the unit sphere, so the hull (which holds the limit surface) is inside it.
        EXPECT_LT(glm::length(x.p), 1.0);
        EXPECT_GT(glm::length(x.p), 0.3);
        EXPECT_GT(glm::dot(glm::cross(x.su, x.sv), x.p), 0.0) << "Su x Sv must point outward";
      }
      EXPECT_TRUE(std::isnan(f.surface->evaluate(0.7, 0.7).p.x)) << "beyond the triangle's diagonal";
    }
  }
}

TEST(SubdivSurface, CatmarkCubeIsFiniteConsistentSymmetricAndInsideTheCube) {
  const ControlMesh mesh = cube();
  const SurfaceModel model = buildSubdivModel(mesh, defaultScheme(mesh));
  ASSERT_EQ(model.faces.size(), 6u);
  for (const ModelFace& f : model.faces) {
    EXPECT_FALSE(static_cast<const SubdivFace&>(*f.surface).isRegular()) << "every cube corner has valence 3";
    for (auto [s, t] : {std::pair{0.5, 0.5}, {0.27, 0.3}, {0.8, 0.15}, {0.1, 0.9}, {0.6, 0.6}}) {
      const SurfaceSample x = f.surface->evaluate(s, t);
      ASSERT_TRUE(finite(x));
      EXPECT_LT(finiteDifferenceError(*f.surface, s, t), 1e-6) << "at " << s << "," << t;
      for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(x.p[k]), 1.0);
      EXPECT_GT(glm::dot(glm::cross(x.su, x.sv), x.p), 0.0) << "Su x Sv must point outward";
    }
    // The face centre lies on the face's axis by symmetry.
    const glm::dvec3 c = f.surface->evaluate(0.5, 0.5).p;
    const double big = std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)});
    EXPECT_NEAR(std::abs(c.x) + std::abs(c.y) + std::abs(c.z), big, 1e-12);
    EXPECT_GT(big, 0.5);
  }
  // Corners of adjacent faces meet: face 0's corner 0 and face 2's corner 0 are both vertex 0.
  EXPECT_LT(glm::distance(model.faces[0].surface->evaluate(0, 0).p, model.faces[2].surface->evaluate(0, 0).p), 1e-12);
}

TEST(SubdivSurface, CornersAreTheClosedFormLimitPositionsOfExtraordinaryVertices) {
  // Catmull-Clark: v_limit = (n^2 v + 4 sum(edge neighbours) + sum(face-opposite vertices)) / (n (n + 5)).
  // Cube corner v = (1,1,1), n = 3: the edge neighbours sum to v, the face-opposite ones to -v, so
  // v_limit = (9 + 4 - 1) v / 24 = v / 2 (the same for every corner by symmetry).
  const ControlMesh c = cube();
  const SurfaceModel cubeModel = buildSubdivModel(c, SubdivScheme::Catmark);
  for (size_t f = 0; f < c.faceSizes.size(); ++f)
    for (int k = 0; k < 4; ++k) {
      const double st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      const glm::dvec3 p = cubeModel.faces[f].surface->evaluate(st[k][0], st[k][1]).p;
      EXPECT_LT(glm::distance(p, 0.5 * c.points[c.faceVertices[4 * f + k]]), 1e-12) << "face " << f << " corner " << k;
    }
  // Loop: v_limit = (1 - n chi) v + chi sum(neighbours), chi = 1 / (n + 3 / (8 beta)),
  // beta = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n. Octahedron: n = 4 and the neighbours sum to 0.
  const ControlMesh o = octahedron();
  const SurfaceModel octModel = buildSubdivModel(o, SubdivScheme::Loop);
  const double n = 4, beta = (5.0 / 8 - std::pow(3.0 / 8 + std::cos(2 * std::numbers::pi / n) / 4, 2)) / n;
  const double scale = 1 - n / (n + 3 / (8 * beta));
  for (size_t f = 0; f < o.faceSizes.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const double st[3][2] = {{0, 0}, {1, 0}, {0, 1}};
      const glm::dvec3 p = octModel.faces[f].surface->evaluate(st[k][0], st[k][1]).p;
      EXPECT_LT(glm::distance(p, scale * o.points[o.faceVertices[3 * f + k]]), 1e-12)
          << "face " << f << " corner " << k;
    }
}

TEST(SubdivSurface, InfinitelySharpCreasesKeepCubeFacesPlanar) {
  ControlMesh mesh = cube();
  for (auto [a, b] :
       {std::pair{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}) {
    mesh.creaseEdges.insert(mesh.creaseEdges.end(), {a, b});
    mesh.creaseSharpness.push_back(10.0f);  // Sdc's infinitely sharp
  }
  const SurfaceModel sharp = buildSubdivModel(mesh, SubdivScheme::Catmark);
  const SurfaceModel smooth = buildSubdivModel(cube(), SubdivScheme::Catmark);
  const Surface& top = *sharp.faces[1].surface;  // the z = +1 face
  for (auto [s, t] : {std::pair{0.5, 0.5}, {0.1, 0.2}, {0.9, 0.7}, {0.0, 0.4}}) {
    const SurfaceSample x = top.evaluate(s, t);
    EXPECT_NEAR(x.p.z, 1.0, 1e-12) << "at " << s << "," << t;
    EXPECT_NEAR(x.su.z, 0.0, 1e-10);
    EXPECT_NEAR(x.sv.z, 0.0, 1e-10);
  }
  EXPECT_LT(smooth.faces[1].surface->evaluate(0.5, 0.5).p.z, 0.99);
}

TEST(SubdivSurface, PentagonSubFacesAreContinuousAndDerivativesScaleWithTheTiles) {
  // A pentagon with quads around it (each pentagon edge extruded outward), so the pentagon is an
  // interior, irregular face. Its sub-face tiling is 3 x 2 with tile 5 unused.
  ControlMesh mesh;
  const int n = 5;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    mesh.points.push_back({std::cos(a), std::sin(a), 0.3 * (k % 2)});
  }
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    mesh.points.push_back({2.5 * std::cos(a), 2.5 * std::sin(a), -0.5});
  }
  addFace(mesh, {0, 1, 2, 3, 4});
  for (int k = 0; k < n; ++k) addFace(mesh, {k, n + k, n + (k + 1) % n, (k + 1) % n});
  const SurfaceModel model = buildSubdivModel(mesh, SubdivScheme::Catmark);
  const Surface& pent = *model.faces[0].surface;
  const int cols = 3, rows = 2;
  // A shared tile edge belongs to the tile above or right of it, so "1" inside a tile is 1 - 1e-13.
  auto tile = [&](int k, double a, double b) {
    return pent.evaluate((k % cols + std::min(a, 1 - 1e-13)) / cols, (k / cols + std::min(b, 1 - 1e-13)) / rows);
  };
  const glm::dvec3 centre = tile(0, 1, 1).p;
  for (int k = 0; k < n; ++k) {
    EXPECT_LT(glm::distance(tile(k, 1, 1).p, centre), 1e-11) << "tile " << k << " centre";
    for (double b : {0.0, 0.3, 0.7}) {
      // Tile k's edge a = 1 (edge-k midpoint to centre) is tile k+1's edge b = 1.
      EXPECT_LT(glm::distance(tile(k, 1, b).p, tile((k + 1) % n, b, 1).p), 1e-11) << "tile " << k << " b=" << b;
    }
    EXPECT_LT(finiteDifferenceError(pent, (k % cols + 0.4) / cols, (k / cols + 0.6) / rows, 1e-6), 1e-6);
  }
  EXPECT_TRUE(std::isnan(tile(5, 0.5, 0.5).p.x)) << "tile 5 is not on the surface";
  // Tile k starts at corner k: the limit point of vertex k, which the neighbouring quad also reaches.
  EXPECT_LT(glm::distance(tile(2, 0, 0).p, model.faces[1 + 2].surface->evaluate(0, 0).p), 1e-12);
}

TEST(SubdivSurface, BadTopologyThrowsWithAClearMessage) {
  auto expectThrow = [](const ControlMesh& m, SubdivScheme s, const std::string& part) {
    try {
      buildSubdivModel(m, s);
      ADD_FAILURE() << "no exception, expected one about '" << part << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  ControlMesh m = cube();
  m.faceVertices[5] = 8;
  expectThrow(m, SubdivScheme::Catmark, "out of range");
  expectThrow(cube(), SubdivScheme::Loop, "Loop");
  m = cube();
  m.faceSizes = {2, 2, 4, 4, 4, 4, 4};
  expectThrow(m, SubdivScheme::Catmark, "at least 3");
  m = cube();
  m.creaseEdges = {0, 7};
  m.creaseSharpness = {2.0f};
  expectThrow(m, SubdivScheme::Catmark, "not an edge");
  expectThrow(ControlMesh{}, SubdivScheme::Catmark, "no vertices");
}

// A disc: one n-gon (fan = false) or a fan of n quads around vertex 0 (fan = true, valence n).
ControlMesh bigValence(int n, bool fan) {
  ControlMesh m;
  if (fan) m.points.push_back({0, 0, 0});
  const int ring = fan ? 2 * n : n;
  for (int k = 0; k < ring; ++k) {
    const double a = 2 * M_PI * k / ring, r = fan && k % 2 ? 1.5 : 1.0;
    m.points.push_back({r * std::cos(a), r * std::sin(a), 0.1 * (k % 3)});
  }
  for (int k = 0; k < n && fan; ++k) {
    m.faceSizes.push_back(4);
    m.faceVertices.insert(m.faceVertices.end(), {0, 1 + 2 * k, 2 + 2 * k, 1 + (2 * k + 2) % ring});
  }
  if (!fan) {
    m.faceSizes.push_back(n);
    for (int k = 0; k < n; ++k) m.faceVertices.push_back(k);
  }
  return m;
}

// OpenSubdiv's end caps around a vertex of valence n cost n^2 (issue 30): faces of more than 1000 corners and
// vertices of more than 1000 faces are refused at once, naming the face or vertex and the limit; below it
// the surface is built.
TEST(SubdivSurface, FacesAndValencesBeyondTheLimitAreRefusedAtOnce) {
  for (bool fan : {false, true}) {
    try {
      buildSubdivModel(bigValence(4000, fan), SubdivScheme::Catmark);
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      const std::string want =
          fan ? "vertex 0 is shared by 4000 faces: at most 1000" : "face 0 has 4000 corners: at most 1000";
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  }
  const SurfaceModel model = buildSubdivModel(bigValence(100, false), SubdivScheme::Catmark);
  EXPECT_TRUE(std::isfinite(model.faces[0].surface->evaluate(0.05, 0.05).p.x));
}

TEST(SubdivSurface, BilinearSchemeInterpolatesTheQuads) {
  const SurfaceModel model = buildSubdivModel(cube(), SubdivScheme::Bilinear);
  const Surface& top = *model.faces[1].surface;  // vertices 4, 5, 7, 6
  EXPECT_EQ(top.kind(), "bilinear");
  const SurfaceSample x = top.evaluate(0.25, 0.75);
  EXPECT_LT(glm::distance(x.p, glm::dvec3(-0.5, 0.5, 1.0)), 1e-12);
  EXPECT_LT(glm::distance(x.su, glm::dvec3(2, 0, 0)), 1e-12);
  EXPECT_LT(glm::distance(x.sv, glm::dvec3(0, 2, 0)), 1e-12);
}

}  // namespace
}  // namespace ab
