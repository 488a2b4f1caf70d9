// `info`'s bounding box skips the faces whose control hull cannot widen it (app/model_info.cpp): the box
// must be the full 17 x 17 grid's of every face, bit for bit, on meshes of regular faces (a closed bumpy torus
// of quads, and of triangles under Loop), boundary faces (an open grid), creases and extraordinary vertices
// (a cube), and a NURBS example (no hulls: every face's grid).
#include "app/model_info.h"
#include "geometry/subdiv/subdiv_surface.h"
#include "io/model_loader.h"

#include <gtest/gtest.h>

#include <glm/common.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace ab {
namespace {

// A bumpy torus of nu x nv quads, or of two triangles each.
ControlMesh bumpyTorus(int nu, int nv, bool triangles) {
  ControlMesh m;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * M_PI * i / nu, b = 2 * M_PI * j / nv;
      const double r = 0.35 + 0.03 * std::sin(7 * a) * std::cos(5 * b), c = 1.0 + r * std::cos(b);
      m.points.emplace_back(c * std::cos(a), c * std::sin(a), r * std::sin(b));
    }
  auto at = [&](int i, int j) { return i % nu + (j % nv) * nu; };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int q[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      if (triangles) {
        m.faceSizes.insert(m.faceSizes.end(), {3, 3});
        m.faceVertices.insert(m.faceVertices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
      } else {
        m.faceSizes.push_back(4);
        m.faceVertices.insert(m.faceVertices.end(), q, q + 4);
      }
    }
  return m;
}

glm::dvec3 corner(const nlohmann::ordered_json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

TEST(ModelInfo, BoundingBoxIsTheWholeGridsBitForBit) {
  const std::string dir = std::string(AB_SOURCE_DIR) + "/";
  std::vector<std::pair<std::string, SurfaceModel>> models;
  models.emplace_back("quad torus", buildSubdivModel(bumpyTorus(40, 25, false), SubdivScheme::Catmark));
  models.emplace_back("triangle torus", buildSubdivModel(bumpyTorus(30, 20, true), SubdivScheme::Loop));
  for (const char* file : {"examples/quad_mesh.obj", "tests/data/catmark_cube_creases1.obj", "examples/torus.obj"})
    models.emplace_back(file, loadModel(dir + file));
  for (const auto& [name, model] : models) {
    SCOPED_TRACE(name);
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const ModelFace& f : model.faces) {
      const ParamDomain& d = f.domain;
      for (int j = 0; j <= 16; ++j)
        for (int i = 0; i <= 16; ++i) {
          const glm::dvec3 p = f.surface->position(d.u0 + (d.u1 - d.u0) * i / 16, d.v0 + (d.v1 - d.v0) * j / 16);
          lo = glm::min(lo, p);
          hi = glm::max(hi, p);
        }
    }
    const nlohmann::ordered_json info = modelInfo(name, model, false);
    const glm::dvec3 a = corner(info["bounding_box"][0]), b = corner(info["bounding_box"][1]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(a[k], lo[k]);
      EXPECT_EQ(b[k], hi[k]);
    }
  }
}

}  // namespace
}  // namespace ab
