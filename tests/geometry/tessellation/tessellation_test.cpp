// Tessellation: values at vertices against computeAttributes and closed forms, knot lines as mesh lines,
// measured chordal error on sphere and torus, edge limits, the triangle cap, trims, subdivision faces,
// determinism across thread counts and the overlay polylines.
#include "geometry/tessellation/tessellation.h"
#include "geometry/analysis/chordal_error.h"
#include "geometry/brep/trim_region.h"
#include "geometry/subdiv/subdiv_surface.h"
#include "geometry/tessellation/overlay_lines.h"
#include "tests/geometry/batch_contract.h"
#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <set>

namespace ab {
namespace {

std::vector<Attribute> allAttributes() { return {kAllAttributes.begin(), kAllAttributes.end()}; }

SurfaceModel modelOf(const NurbsSurface& s) {
  SurfaceModel m;
  m.addFace(std::make_shared<NurbsSurface>(s));
  return m;
}

bool sameFloat(float got, double want) {
  if (std::isnan(want)) return std::isnan(got);
  return got == static_cast<float>(want);
}

// Largest distance between a triangle and the surface at the same (u,v), sampled at edge midpoints, the
// centroid and points near the corners (linear interpolation of position and of (u,v)).
TEST(Tessellation, VertexValuesAreComputeAttributesAtTheirLocation) {
  const SurfaceModel model = modelOf(test::makeTorus());
  const Tessellation t(model, allAttributes());
  ASSERT_GT(t.vertexCount(), 100u);
  for (size_t k = 0; k < t.vertexCount(); ++k) {
    const SurfaceLocation loc = t.location(k);
    ASSERT_EQ(loc.face, 0);
    // To the batch evaluator's contract (tests/geometry/batch_contract.h), which computes the vertices.
    const GeometricAttributes a = computeAttributes(model.faces[0].surface->evaluate(loc.u, loc.v));
    for (int c = 0; c < 3; ++c) {
      ASSERT_TRUE(test::agreesWithReference(t.positions()[k][c], a.point[c])) << "position at vertex " << k;
      ASSERT_TRUE(test::agreesWithReference(t.normals()[k][c], a.normal[c])) << "normal at vertex " << k;
    }
    for (size_t i = 0; i < t.attributes().size(); ++i)
      ASSERT_TRUE(test::floatAgreesWithReference(t.attributeValues(i)[k], a.value(t.attributes()[i])))
          << attributeName(t.attributes()[i]) << " at vertex " << k;
  }
}

TEST(Tessellation, TorusValuesMatchTheClosedForm) {
  const Tessellation t(modelOf(test::makeTorus()), {Attribute::K, Attribute::H, Attribute::K1, Attribute::K2});
  for (size_t k = 0; k < t.vertexCount(); ++k) {
    const test::TorusClosedForm c = test::torusClosedForm(t.positions()[k]);
    EXPECT_LT(glm::length(t.positions()[k] - c.point), 1e-12);
    EXPECT_LT(glm::length(t.normals()[k] - c.normal), 1e-12);
    const double want[4] = {c.K, c.H, c.k1, c.k2};
    for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(t.attributeValues(i)[k], want[i], 1e-6) << "attribute " << i;
  }
  // Triangles wind counter-clockwise seen from the outward normal.
  const auto& tri = t.triangles();
  const auto& p = t.positions();
  for (size_t k = 0; k < tri.size(); k += 3) {
    const glm::dvec3 n = glm::cross(p[tri[k + 1]] - p[tri[k]], p[tri[k + 2]] - p[tri[k]]);
    EXPECT_GT(glm::dot(n, t.normals()[tri[k]]), 0.0);
  }
}

TEST(Tessellation, ChordalToleranceHoldsOnTorusAndSphere) {
  for (const SurfaceModel& model : {modelOf(test::makeTorus()), modelOf(test::makeUnitSphere())}) {
    for (double tol : {0.0, 1e-2, 1e-3}) {
      TessellationOptions o;
      o.chordalTolerance = tol;
      const Tessellation t(model, {}, o);
      const double aimed = t.effectiveTolerance();
      if (tol > 0) {
        EXPECT_EQ(aimed, tol);
      }
      const double err = measuredChordalError(model, t);
      EXPECT_LE(err, aimed) << "tolerance " << aimed << ", " << t.triangleCount() << " triangles";
      // Not wildly finer than asked either (the estimate pads, but by small factors only).
      EXPECT_GT(err, 0.05 * aimed) << "tolerance " << aimed << ", " << t.triangleCount() << " triangles";
    }
  }
  // Random rational surfaces of several degrees, with knots of every multiplicity.
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    test::RandomSurfaceSpec spec;
    spec.degreeU = 1 + static_cast<int>(seed % 4);
    spec.degreeV = 1 + static_cast<int>(seed * 7 % 5);
    const SurfaceModel model = modelOf(test::makeRandomSurface(seed, spec));
    const Tessellation t(model, {});
    const double err = measuredChordalError(model, t);
    EXPECT_LE(err, t.effectiveTolerance()) << "seed " << seed;
    EXPECT_GT(err, 0.05 * t.effectiveTolerance()) << "seed " << seed;
  }
  // The default is 1e-3 of the bounding-box diagonal (torus R=3, r=1: box 8 x 8 x 2).
  const Tessellation t(modelOf(test::makeTorus()), {});
  EXPECT_NEAR(t.effectiveTolerance(), 1e-3 * std::sqrt(8.0 * 8 + 8 * 8 + 2 * 2), 1e-3 * 1e-2);
  // Geometric deviation from the true torus is no larger than the parametric one.
  for (size_t k = 0; k < t.triangles().size(); k += 3) {
    glm::dvec3 c(0.0);
    for (int i = 0; i < 3; ++i) c += t.positions()[t.triangles()[k + i]] / 3.0;
    EXPECT_LE(glm::length(test::torusClosedForm(c).point - c), t.effectiveTolerance());
  }
}

TEST(Tessellation, KnotLinesAreMeshLines) {
  test::RandomSurfaceSpec spec;
  spec.countU = 9;
  spec.countV = 7;
  spec.domainStart = -0.5;
  spec.domainLength = 3.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const NurbsSurface s = test::makeRandomSurface(seed, spec);
    const Tessellation t(modelOf(s), {Attribute::K});
    const std::vector<double> bu = s.spanBreaksU(), bv = s.spanBreaksV();
    std::map<double, size_t> verticesAtU, verticesAtV;
    for (size_t k = 0; k < t.vertexCount(); ++k) {
      ++verticesAtU[t.u()[k]];
      ++verticesAtV[t.v()[k]];
    }
    const FaceGrid& g = t.faceGrid(0);
    for (double k : bu) EXPECT_EQ(verticesAtU[k], g.v.size()) << "u knot " << k << " seed " << seed;
    for (double k : bv) EXPECT_EQ(verticesAtV[k], g.u.size()) << "v knot " << k << " seed " << seed;
    // No triangle straddles a knot line.
    for (size_t k = 0; k < t.triangles().size(); k += 3) {
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (int i = 0; i < 3; ++i) {
        const uint32_t vtx = t.triangles()[k + i];
        lo[0] = std::min(lo[0], t.u()[vtx]), hi[0] = std::max(hi[0], t.u()[vtx]);
        lo[1] = std::min(lo[1], t.v()[vtx]), hi[1] = std::max(hi[1], t.v()[vtx]);
      }
      for (double b : bu) ASSERT_FALSE(b > lo[0] && b < hi[0]) << "seed " << seed;
      for (double b : bv) ASSERT_FALSE(b > lo[1] && b < hi[1]) << "seed " << seed;
    }
    // Edge tags from the knot structure: each interior u knot carries (cells along v) edges, and so on.
    const size_t cellsU = g.u.size() - 1, cellsV = g.v.size() - 1;
    const size_t wantSpan = (bu.size() - 2) * cellsV + (bv.size() - 2) * cellsU;
    const size_t wantPatch = 2 * (cellsU + cellsV);
    size_t span = 0, patch = 0, interior = 0;
    for (const TessellationEdge& e : t.edges()) {
      const bool sameU = t.u()[e.a] == t.u()[e.b], sameV = t.v()[e.a] == t.v()[e.b];
      const double tu = t.u()[e.a], tv = t.v()[e.a];
      const bool onUKnot = sameU && std::count(bu.begin(), bu.end(), tu) > 0;
      const bool onVKnot = sameV && std::count(bv.begin(), bv.end(), tv) > 0;
      const bool onEnd =
          (sameU && (tu == bu.front() || tu == bu.back())) || (sameV && (tv == bv.front() || tv == bv.back()));
      switch (e.tag) {
        case EdgeTag::SpanBoundary:
          ++span;
          EXPECT_TRUE((onUKnot || onVKnot) && !onEnd);
          break;
        case EdgeTag::PatchBoundary:
          ++patch;
          EXPECT_TRUE(onEnd);
          break;
        case EdgeTag::Interior:
          ++interior;
          EXPECT_FALSE(onUKnot || onVKnot);
          break;
      }
    }
    EXPECT_EQ(span, wantSpan) << "seed " << seed;
    EXPECT_EQ(patch, wantPatch) << "seed " << seed;
    EXPECT_EQ(span + patch + interior, t.edges().size());
    // Euler: a grid of cellsU x cellsV cells, two triangles each.
    EXPECT_EQ(t.triangleCount(), 2 * cellsU * cellsV);
    EXPECT_EQ(t.edges().size(), cellsU * (cellsV + 1) + cellsV * (cellsU + 1) + cellsU * cellsV);
  }
}

TEST(Tessellation, SpherePolesKeepNaNNormalsAndFiniteShadingNormals) {
  const Tessellation t(modelOf(test::makeUnitSphere()), {Attribute::K});
  size_t poles = 0;
  for (size_t k = 0; k < t.vertexCount(); ++k) {
    const bool atPole = t.v()[k] == 0.0 || t.v()[k] == 1.0;
    if (!atPole) continue;
    ++poles;
    EXPECT_TRUE(std::isnan(t.normals()[k].x));
    EXPECT_TRUE(std::isnan(t.attributeValues(0)[k]));
    const glm::vec3 n = t.shadingNormals()[k];
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    EXPECT_GT(n.z * static_cast<float>(t.positions()[k].z), 0.9f);
  }
  EXPECT_GT(poles, 0u);
  for (size_t k = 0; k < t.triangles().size(); k += 3) {
    const auto& p = t.positions();
    EXPECT_GT(glm::length(glm::cross(p[t.triangles()[k + 1]] - p[t.triangles()[k]],
                                     p[t.triangles()[k + 2]] - p[t.triangles()[k]])),
              0.0);
  }
}

TEST(Tessellation, MaxEdgeLengthAndTriangleCap) {
  const SurfaceModel model = modelOf(test::makeTorus());
  TessellationOptions o;
  o.maxEdgeLength = 0.25;
  const Tessellation t(model, {}, o);
  double longest = 0;
  for (const TessellationEdge& e : t.edges())
    longest = std::max(longest, glm::length(t.positions()[e.a] - t.positions()[e.b]));
  EXPECT_LE(longest, 0.25);
  EXPECT_GT(longest, 0.1);

  o = {};
  o.maxTriangles = 1000;
  const Tessellation capped(model, {}, o);
  EXPECT_TRUE(capped.capped());
  EXPECT_LE(capped.triangleCount(), 1000u);
  EXPECT_GT(capped.triangleCount(), 500u);
  EXPECT_GT(capped.effectiveTolerance(), Tessellation(model, {}).effectiveTolerance());
  EXPECT_LE(measuredChordalError(model, capped), 2 * capped.effectiveTolerance());
  // One cell per knot span (4 x 4 spans) is the coarsest mesh: a cap right there is met exactly, a cap
  // below it is an error, never silently exceeded.
  o.maxTriangles = 2 * 4 * 4;
  EXPECT_EQ(Tessellation(model, {}, o).triangleCount(), 2u * 4 * 4);
  o.maxTriangles = 4;
  try {
    Tessellation tooFew(model, {}, o);
    ADD_FAILURE() << "a cap of 4 triangles was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "a cap of 4 triangles is below the 32 of one cell per knot span (16 spans in 1 face)");
  }
}

TEST(Tessellation, DeterministicForAnyThreadCount) {
  const SurfaceModel model = modelOf(test::makeRandomSurface(7, {}));
  TessellationOptions o;
  o.threads = 1;
  const Tessellation a(model, allAttributes(), o);
  o.threads = 5;
  const Tessellation b(model, allAttributes(), o);
  EXPECT_EQ(a.positions(), b.positions());
  EXPECT_EQ(a.triangles(), b.triangles());
  for (size_t i = 0; i < a.attributes().size(); ++i) {
    ASSERT_EQ(a.attributeValues(i).size(), b.attributeValues(i).size());
    for (size_t k = 0; k < a.vertexCount(); ++k)
      ASSERT_TRUE(sameFloat(a.attributeValues(i)[k], b.attributeValues(i)[k]));
  }
}

TEST(Tessellation, TrimmedFaceKeepsOnlyTheTrimmedRegion) {
  // A bicubic patch on [0,1]^2 trimmed to the square [0.1,0.9]^2 with a round hole of radius 0.25.
  SurfaceModel model = modelOf(test::makeRandomSurface(3, {}));
  ModelFace& face = model.faces[0];
  face.domain = {0, 1, 0, 1};
  face.trims.push_back({{{0.1, 0.1}, {0.9, 0.1}, {0.9, 0.9}, {0.1, 0.9}}, true});
  TrimLoop hole;
  hole.outer = false;
  for (int k = 0; k < 32; ++k)
    hole.uv.push_back({0.5 + 0.25 * std::cos(-k * M_PI / 16), 0.5 + 0.25 * std::sin(-k * M_PI / 16)});
  face.trims.push_back(hole);
  TessellationOptions o;
  o.chordalTolerance = 1e-4;  // fine enough that the kept area is close to the region's
  const Tessellation t(model, {}, o);
  const double cell = std::max(t.faceGrid(0).u[1] - t.faceGrid(0).u[0], t.faceGrid(0).v[1] - t.faceGrid(0).v[0]);
  auto distanceToLoops = [&](double u, double v) {
    return glm::length(closestTrimPoint(face, {u, v}, {1, 1}) - glm::dvec2(u, v));
  };
  // Every vertex is inside or on a loop; a triangle between snapped vertices may cut a chord of a
  // concave loop, but by less than a cell.
  for (size_t k = 0; k < t.vertexCount(); ++k)
    EXPECT_TRUE(insideTrimmedRegion(face, t.u()[k], t.v()[k]) || distanceToLoops(t.u()[k], t.v()[k]) < 1e-12);
  double area = 0;
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (size_t k = 0; k < t.triangles().size(); k += 3) {
    const uint32_t* i = &t.triangles()[k];
    const double cu = (t.u()[i[0]] + t.u()[i[1]] + t.u()[i[2]]) / 3, cv = (t.v()[i[0]] + t.v()[i[1]] + t.v()[i[2]]) / 3;
    EXPECT_TRUE(insideTrimmedRegion(face, cu, cv) || distanceToLoops(cu, cv) < cell);
    area += 0.5 * ((t.u()[i[1]] - t.u()[i[0]]) * (t.v()[i[2]] - t.v()[i[0]]) -
                   (t.u()[i[2]] - t.u()[i[0]]) * (t.v()[i[1]] - t.v()[i[0]]));
    for (int e = 0; e < 3; ++e) ++uses[std::minmax(i[e], i[(e + 1) % 3])];
  }
  const double want = 0.8 * 0.8 - 16 * 0.25 * 0.25 * std::sin(M_PI / 16);  // the hole is a 32-gon
  // Boundary vertices are snapped onto the loops, so the region is matched far better than by the grid's
  // staircase (which would be off by about perimeter x cell / 2).
  EXPECT_NEAR(area, want, 0.05 * (3.2 + 2 * M_PI * 0.25) * cell);
  for (const TessellationEdge& e : t.edges())
    if (uses[{e.a, e.b}] == 1) {
      EXPECT_EQ(e.tag, EdgeTag::PatchBoundary);
      for (uint32_t k : {e.a, e.b}) {
        const glm::dvec2 uv(t.u()[k], t.v()[k]);
        EXPECT_LT(glm::length(closestTrimPoint(face, uv, {1, 1}) - uv), 1e-12);
      }
    }
}

// A closed control mesh: a square pyramid (one quad, four triangles) and an octahedron (all triangles).
ControlMesh pyramid() {
  ControlMesh m;
  m.points = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1.5}};
  m.faceSizes = {4, 3, 3, 3, 3};
  m.faceVertices = {0, 3, 2, 1, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
  return m;
}

ControlMesh octahedron() {
  ControlMesh m;
  m.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.faceSizes.assign(8, 3);
  m.faceVertices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  return m;
}

double totalArea(const Tessellation& t) {
  double area = 0;
  const auto& p = t.positions();
  for (size_t k = 0; k < t.triangles().size(); k += 3)
    area += 0.5 * glm::length(glm::cross(p[t.triangles()[k + 1]] - p[t.triangles()[k]],
                                         p[t.triangles()[k + 2]] - p[t.triangles()[k]]));
  return area;
}

TEST(Tessellation, SubdivisionFacesTrianglesAndTiles) {
  for (const auto& [mesh, scheme] :
       {std::pair{octahedron(), SubdivScheme::Loop}, std::pair{pyramid(), SubdivScheme::Catmark}}) {
    const SurfaceModel model = buildSubdivModel(mesh, scheme);
    TessellationOptions coarse, fine;
    coarse.chordalTolerance = 1e-3;
    fine.chordalTolerance = 1e-4;
    const Tessellation t(model, {Attribute::H}, coarse), ref(model, {}, fine);
    for (size_t k = 0; k < t.vertexCount(); ++k) {
      ASSERT_TRUE(std::isfinite(t.positions()[k].x)) << schemeName(scheme);
      if (scheme == SubdivScheme::Loop) {
        EXPECT_LE(t.u()[k] + t.v()[k], 1 + 1e-12);
      }
      const GeometricAttributes a =
          computeAttributes(model.faces[static_cast<size_t>(t.faceIds()[k])].surface->evaluate(t.u()[k], t.v()[k]));
      ASSERT_EQ(t.positions()[k], a.point);
    }
    // Each Loop triangle is cut exactly along s + t = 1: its (s,t) area is 1/2.
    if (scheme == SubdivScheme::Loop) {
      std::vector<double> uvArea(model.faces.size(), 0.0);
      for (size_t k = 0; k < t.triangles().size(); k += 3) {
        const uint32_t* i = &t.triangles()[k];
        uvArea[static_cast<size_t>(t.faceIds()[i[0]])] +=
            0.5 * ((t.u()[i[1]] - t.u()[i[0]]) * (t.v()[i[2]] - t.v()[i[0]]) -
                   (t.u()[i[2]] - t.u()[i[0]]) * (t.v()[i[1]] - t.v()[i[0]]));
      }
      for (double a : uvArea) EXPECT_NEAR(a, 0.5, 1e-12);
    }
    // Extraordinary vertices everywhere (valence 4 under Loop, 3 and 4 under Catmark) and yet:
    EXPECT_LE(measuredChordalError(model, t), coarse.chordalTolerance) << schemeName(scheme);
    // Wrongly evaluated tiles or missing pieces would change the area by far more than the chordal error.
    EXPECT_NEAR(totalArea(t), totalArea(ref), 1e-2 * totalArea(ref)) << schemeName(scheme);
  }
}

// A bumpy quad grid whose faces want very different densities: neighbours must still cut their shared
// base edges at the same points, so the merged mesh has no open edge except on the outer border.
TEST(Tessellation, SubdivisionFacesMeetWithoutCracks) {
  ControlMesh mesh;
  constexpr int kN = 8;
  for (int j = 0; j <= kN; ++j)
    for (int i = 0; i <= kN; ++i)
      mesh.points.emplace_back(i, j, (i == 3 && j == 4) ? 4.0 : 0.1 * ((i * 7 + j * 3) % 5));
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      const int a = j * (kN + 1) + i;
      mesh.faceSizes.push_back(4);
      mesh.faceVertices.insert(mesh.faceVertices.end(), {a, a + 1, a + kN + 2, a + kN + 1});
    }
  const SurfaceModel model = buildSubdivModel(mesh, SubdivScheme::Catmark);
  TessellationOptions options;
  options.chordalTolerance = 2e-3;
  const Tessellation t(model, {}, options);
  // Weld by position (limit points of a shared edge agree to rounding), then count edge uses.
  std::map<std::array<long long, 3>, uint32_t> weld;
  std::vector<uint32_t> welded(t.vertexCount());
  for (size_t k = 0; k < t.vertexCount(); ++k) {
    const glm::dvec3& p = t.positions()[k];
    std::array<long long, 3> key{std::llround(p.x * 1e8), std::llround(p.y * 1e8), std::llround(p.z * 1e8)};
    welded[k] = weld.try_emplace(key, static_cast<uint32_t>(weld.size())).first->second;
  }
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (size_t k = 0; k < t.triangles().size(); k += 3)
    for (int e = 0; e < 3; ++e) {
      uint32_t a = welded[t.triangles()[k + e]], b = welded[t.triangles()[k + (e + 1) % 3]];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::set<uint32_t> border;  // welded vertices on the outer border of the grid
  for (size_t k = 0; k < t.vertexCount(); ++k) {
    const int f = t.faceIds()[k], i = f % kN, j = f / kN;
    const double u = t.u()[k], v = t.v()[k];
    if ((i == 0 && u == 0) || (i == kN - 1 && u == 1) || (j == 0 && v == 0) || (j == kN - 1 && v == 1))
      border.insert(welded[k]);
  }
  int open = 0;
  for (const auto& [edge, count] : uses)
    if (count == 1 && !(border.count(edge.first) && border.count(edge.second))) ++open;
  EXPECT_EQ(open, 0);
  // The faces did ask for different densities: the grid is not uniform everywhere.
  std::set<size_t> sizes;
  for (int f = 0; f < t.faceCount(); ++f) sizes.insert(t.faceGrid(f).u.size());
  EXPECT_GT(sizes.size(), 1u);
}

// Without edges (TessellationOptions::edges = false, the render's preparation) no OpenMesh connectivity is built:
// the same triangles over the same vertex data and shading normals (poles averaged from the triangle list as from
// OpenMesh's neighbourhoods), and no edges. On a sphere (undefined normals at the poles), a trimmed face and Loop.
TEST(Tessellation, WithoutEdgesTheSameTrianglesAndVertexData) {
  SurfaceModel trimmed = modelOf(test::makeRandomSurface(3, {}));
  trimmed.faces[0].domain = {0, 1, 0, 1};
  trimmed.faces[0].trims.push_back({{{0.1, 0.1}, {0.9, 0.1}, {0.5, 0.9}}, true});
  const std::vector<SurfaceModel> models = {modelOf(test::makeUnitSphere()), trimmed,
                                            buildSubdivModel(octahedron(), SubdivScheme::Loop)};
  for (size_t m = 0; m < models.size(); ++m) {
    TessellationOptions withEdges, without;
    without.edges = false;
    const Tessellation a(models[m], {Attribute::K, Attribute::Su}, withEdges),
        b(models[m], {Attribute::K, Attribute::Su}, without);
    EXPECT_GT(a.edges().size(), 0u) << m;
    EXPECT_TRUE(b.edges().empty()) << m;
    ASSERT_EQ(a.triangles().size(), b.triangles().size()) << m;
    size_t undefined = 0;
    for (size_t t = 0; t < a.triangles().size(); ++t) {
      const std::uint32_t i = a.triangles()[t], j = b.triangles()[t];
      ASSERT_EQ(a.positions()[i], b.positions()[j]) << m << " corner " << t;
      ASSERT_EQ(a.faceIds()[i], b.faceIds()[j]);
      ASSERT_EQ(a.u()[i], b.u()[j]);
      ASSERT_EQ(a.v()[i], b.v()[j]);
      for (size_t k = 0; k < 2; ++k) ASSERT_TRUE(sameFloat(a.attributeValues(k)[i], b.attributeValues(k)[j]));
      const bool exact = std::isfinite(a.normals()[i].x);
      undefined += exact ? 0 : 1;
      if (exact) {
        ASSERT_EQ(a.normals()[i], b.normals()[j]);
      }
      EXPECT_LT(glm::length(a.shadingNormals()[i] - b.shadingNormals()[j]), 1e-6f) << m << " corner " << t;
    }
    if (m == 0) {
      EXPECT_GT(undefined, 0u) << "the sphere's poles";
    }
  }
}

TEST(OverlayLines, SpanBoundariesRunAlongMeshVertices) {
  const SurfaceModel model = modelOf(test::makeTorus());
  const Tessellation t(model, {});
  const std::vector<Polyline> lines = spanBoundaryLines(model, t);
  ASSERT_EQ(lines.size(), 6u);  // interior knots 1/4, 1/2, 3/4 in u and v
  std::set<std::tuple<int, double, double>> vertices;
  for (size_t k = 0; k < t.vertexCount(); ++k) vertices.insert({t.faceIds()[k], t.u()[k], t.v()[k]});
  for (const Polyline& l : lines) {
    ASSERT_EQ(l.points.size(), l.constantU ? t.faceGrid(0).v.size() : t.faceGrid(0).u.size());
    const double knot = l.constantU ? l.points[0].location.u : l.points[0].location.v;
    EXPECT_TRUE(knot == 0.25 || knot == 0.5 || knot == 0.75);
    for (const OverlayPoint& p : l.points) {
      EXPECT_EQ(l.constantU ? p.location.u : p.location.v, knot);
      EXPECT_TRUE(vertices.count({p.location.face, p.location.u, p.location.v}));
      EXPECT_LT(glm::length(test::torusClosedForm(p.position).point - p.position), 1e-12);
    }
  }
  const std::vector<Polyline> iso = isoParameterLines(model, t, 0.1, 0.2);
  size_t alongV = 0, alongU = 0;
  for (const Polyline& l : iso) (l.constantU ? alongV : alongU) += 1;
  EXPECT_EQ(alongV, 9u);  // u = 0.1 .. 0.9
  EXPECT_EQ(alongU, 4u);  // v = 0.2 .. 0.8
}

// The product evaluates vertices of plain NURBS faces through the batch evaluator; it must give the
// point-by-point reference's values to its contract (1e-14 relative, tests/geometry/nurbs/nurbs_batch_test.cpp)
// on random rational surfaces of several degrees and the sphere: positions to 1e-14 of the model's size,
// unit normals to 1e-14, and the float attributes to one float rounding (plus 1e-10 of the attribute's
// largest value, for values that cancel to about zero), with NaN exactly where the reference has NaN.
TEST(Tessellation, BatchAndScalarEvaluationAgree) {
  SurfaceModel model;
  for (int k = 0; k < 6; ++k) {
    test::RandomSurfaceSpec spec;
    spec.degreeU = 1 + k;
    spec.degreeV = 3 - k % 3;
    spec.clamped = k % 2 == 0;
    model.addFace(std::make_shared<NurbsSurface>(test::makeRandomSurface(900 + static_cast<std::uint64_t>(k), spec)));
  }
  model.addFace(std::make_shared<NurbsSurface>(test::makeUnitSphere()));
  TessellationOptions batch, scalar;
  batch.threads = scalar.threads = 2;
  scalar.evaluation = EvaluationPath::Scalar;
  const Tessellation a(model, allAttributes(), batch), b(model, allAttributes(), scalar);
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  ASSERT_GT(a.vertexCount(), 1000u);
  double size = 0;
  for (const glm::dvec3& p : b.positions()) size = std::max(size, glm::length(p));
  for (std::size_t i = 0; i < a.vertexCount(); ++i) {
    ASSERT_LE(glm::length(a.positions()[i] - b.positions()[i]), 1e-14 * size) << i;
    for (int c = 0; c < 3; ++c) {
      const double x = a.normals()[i][c], y = b.normals()[i][c];
      ASSERT_TRUE(std::abs(x - y) <= 1e-14 || (std::isnan(x) && std::isnan(y))) << i << ": " << x << " vs " << y;
    }
  }
  for (int s = 0; s < kAttributeCount; ++s) {
    float largest = 0;
    for (float y : b.attributeValues(s))
      if (std::isfinite(y)) largest = std::max(largest, std::abs(y));
    for (std::size_t i = 0; i < a.vertexCount(); ++i) {
      const float x = a.attributeValues(s)[i], y = b.attributeValues(s)[i];
      if (std::isnan(x) || std::isnan(y)) {
        ASSERT_TRUE(std::isnan(x) && std::isnan(y)) << "attribute " << s << " vertex " << i;
        continue;
      }
      const double allowed = std::max(std::abs(x), std::abs(y)) * 0x1p-23 + 1e-10 * largest;
      ASSERT_LE(std::abs(static_cast<double>(x) - y), allowed) << "attribute " << s << " vertex " << i;
    }
  }
}

}  // namespace
}  // namespace ab
