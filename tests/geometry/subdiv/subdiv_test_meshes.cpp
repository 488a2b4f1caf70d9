#include "tests/geometry/subdiv/subdiv_test_meshes.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <random>

namespace ab::test {
namespace {

void addFace(ControlMesh& m, std::initializer_list<int> vs) {
  m.faceSizes.push_back(static_cast<int>(vs.size()));
  m.faceVertices.insert(m.faceVertices.end(), vs);
}

// An open nu x nv vertex grid, jittered, with random heights: regular interior and boundary quads.
ControlMesh grid(int nu, int nv, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), height(-1.0, 1.0);
  ControlMesh m;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) m.points.push_back({i + jitter(rng), j + jitter(rng), height(rng)});
  for (int j = 0; j + 1 < nv; ++j)
    for (int i = 0; i + 1 < nu; ++i) addFace(m, {j * nu + i, j * nu + i + 1, (j + 1) * nu + i + 1, (j + 1) * nu + i});
  return m;
}

// The cube [-1,1]^3 (vertex index = x + 2y + 4z bits), jittered so that no symmetry hides an error: eight
// valence-3 vertices.
ControlMesh cube() {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  ControlMesh m;
  for (int v = 0; v < 8; ++v)
    m.points.push_back(glm::dvec3(v & 1 ? 1 : -1, v & 2 ? 1 : -1, v & 4 ? 1 : -1) +
                       glm::dvec3(jitter(rng), jitter(rng), jitter(rng)));
  m.faceSizes.assign(6, 4);
  m.faceVertices = {0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5};
  return m;
}

ControlMesh creasedCube() {
  ControlMesh m = cube();
  m.creaseEdges = {0, 1, 1, 3, 3, 2, 4, 5};
  m.creaseSharpness = {2.5f, 1.0f, 10.0f, 0.7f};
  m.cornerVertices = {7};
  m.cornerSharpness = {3.0f};
  return m;
}

// An n-gon with a ring of quads around it (each edge extruded outward, tilted), appended to m.
void addRingedPolygon(ControlMesh& m, int n, glm::dvec3 at) {
  const int first = static_cast<int>(m.points.size());
  for (int ring = 0; ring < 2; ++ring)
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * k / n, r = ring ? 2.5 : 1.0 + 0.1 * (k % 3);
      m.points.push_back(at + glm::dvec3(r * std::cos(a), r * std::sin(a), ring ? -0.5 : 0.3 * (k % 2)));
    }
  std::vector<int> centre;
  for (int k = 0; k < n; ++k) centre.push_back(first + k);
  m.faceSizes.push_back(n);
  m.faceVertices.insert(m.faceVertices.end(), centre.begin(), centre.end());
  for (int k = 0; k < n; ++k) addFace(m, {first + k, first + n + k, first + n + (k + 1) % n, first + (k + 1) % n});
}

// n-gon sub-faces of every tiling: open triangle, pentagon, hexagon and 10-gon discs under Catmull-Clark
// (tilings 2 x 2, 3 x 2, 3 x 2 and 4 x 3).
ControlMesh ngons() {
  ControlMesh m;
  addRingedPolygon(m, 3, {0, 0, 0});
  addRingedPolygon(m, 5, {6, 0, 0});
  addRingedPolygon(m, 6, {0, 7, 0});
  addRingedPolygon(m, 10, {7, 7, 0});
  return m;
}

ControlMesh icosahedron() {
  const double g = (1 + std::sqrt(5.0)) / 2;
  ControlMesh m;
  for (double a : {-1.0, 1.0})
    for (double b : {-g, g}) {
      m.points.push_back({0, a, b});
      m.points.push_back({a, b, 0});
      m.points.push_back({b, 0, a});
    }
  const int n = static_cast<int>(m.points.size());
  auto edge = [&](int a, int b) { return std::abs(glm::distance(m.points[a], m.points[b]) - 2.0) < 1e-9; };
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c) {
        if (!edge(a, b) || !edge(b, c) || !edge(a, c)) continue;
        const glm::dvec3 &pa = m.points[a], &pb = m.points[b], &pc = m.points[c];
        const bool outward = glm::dot(glm::cross(pb - pa, pc - pa), pa + pb + pc) > 0;
        addFace(m, outward ? std::initializer_list<int>{a, b, c} : std::initializer_list<int>{a, c, b});
      }
  return m;
}

// A triangulated open grid with random heights: Loop triangles on and next to a boundary.
ControlMesh triangleGrid(int nu, int nv) {
  ControlMesh q = grid(nu, nv, 7), m;
  m.points = q.points;
  for (size_t f = 0; f < q.faceSizes.size(); ++f) {
    const int* v = &q.faceVertices[4 * f];
    addFace(m, {v[0], v[1], v[2]});
    addFace(m, {v[0], v[2], v[3]});
  }
  return m;
}

// A jittered nu x nv grid of triangles with random diagonals (valences 3 to 9: extraordinary vertices all
// over), more faces than one chunk of patches (SubdivLimit::kChunkFaces) holds.
ControlMesh randomTriangles(int nu, int nv, std::uint64_t seed) {
  ControlMesh q = grid(nu, nv, seed), m;
  m.points = q.points;
  std::mt19937_64 rng(seed);
  for (size_t f = 0; f < q.faceSizes.size(); ++f) {
    const int* v = &q.faceVertices[4 * f];
    if (rng() % 2) {
      addFace(m, {v[0], v[1], v[2]});
      addFace(m, {v[0], v[2], v[3]});
    } else {
      addFace(m, {v[0], v[1], v[3]});
      addFace(m, {v[1], v[2], v[3]});
    }
  }
  return m;
}

// A large quad grid with random semi-sharp creases, a corner and a hole: several chunks of patches.
ControlMesh creasedGrid(int nu, int nv, std::uint64_t seed) {
  ControlMesh m = grid(nu, nv, seed);
  std::mt19937_64 rng(seed);
  for (int k = 0; k < 400; ++k) {
    const int i = static_cast<int>(rng() % (nu - 1)), j = static_cast<int>(rng() % nv);
    m.creaseEdges.insert(m.creaseEdges.end(), {j * nu + i, j * nu + i + 1});
    m.creaseSharpness.push_back(0.5f + static_cast<float>(rng() % 40) / 10.0f);
  }
  m.cornerVertices = {nu * (nv / 2) + nu / 2};
  m.cornerSharpness = {2.0f};
  m.holeFaces = {(nu - 1) * (nv / 3) + nu / 3};
  return m;
}

}  // namespace

std::vector<FaceType> subdivFaceTypes() {
  ControlMesh holes = grid(6, 5, 11);
  holes.holeFaces = {7, 8};
  ControlMesh noBoundary = grid(6, 6, 12);
  noBoundary.boundary = BoundaryInterpolation::None;
  ControlMesh edgeOnly = grid(5, 6, 13);
  edgeOnly.boundary = BoundaryInterpolation::EdgeOnly;
  return {
      {"regular and boundary quads", grid(9, 8, 20261212), SubdivScheme::Catmark},
      {"irregular quads (cube)", cube(), SubdivScheme::Catmark},
      {"creases and corners", creasedCube(), SubdivScheme::Catmark},
      {"n-gon sub-faces", ngons(), SubdivScheme::Catmark},
      {"Loop triangles (icosahedron)", icosahedron(), SubdivScheme::Loop},
      {"Loop triangles with a boundary", triangleGrid(6, 5), SubdivScheme::Loop},
      {"holes", holes, SubdivScheme::Catmark},
      {"no boundary interpolation", noBoundary, SubdivScheme::Catmark},
      {"edge-only boundary", edgeOnly, SubdivScheme::Catmark},
      {"bilinear quads and n-gons", ngons(), SubdivScheme::Bilinear},
      {"Loop triangles over several patch chunks", randomTriangles(70, 70, 5), SubdivScheme::Loop, 1e-11},
      {"creased quads over several patch chunks", creasedGrid(100, 100, 6), SubdivScheme::Catmark, 1e-11},
  };
}

}  // namespace ab::test
