// The picture of a closed CAD part has no background specks along its shared edges: render meshes CAD
// faces through their B-rep edges (both faces use the same edge points, so no T-junction cracks). The
// camera looks at the midpoint of curved shared edges (circles between planes and cylinders) from both sides
// (outside the part and inside it), zoomed so that the edge crosses the picture, at a coarse tolerance (1 mm
// on a 410 mm part) that makes any gap between the faces' meshes several pixels wide; a background pixel
// with surface within 4 pixels left, right, above and below is a crack. The per-face meshes of the same
// faces (what render drew before) show such cracks in the same views.
#include "render_fixtures.h"

#include "render/scene_renderer.h"

#include "io/model_loader.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace ab::test {
namespace {

std::string vec(const glm::dvec3& v) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "[%.17g, %.17g, %.17g]", v.x, v.y, v.z);
  return buf;
}

// Background pixels of `r` enclosed by covered pixels within `reach` pixels in all four axis directions.
int enclosedBackground(const RenderResult& r, int w, int h, int reach) {
  auto covered = [&](int x, int y) { return r.covered[static_cast<std::size_t>(y) * w + x] != 0; };
  int count = 0;
  for (int y = reach; y + reach < h; ++y)
    for (int x = reach; x + reach < w; ++x) {
      if (covered(x, y)) continue;
      bool left = false, right = false, up = false, down = false;
      for (int k = 1; k <= reach; ++k) {
        left = left || covered(x - k, y);
        right = right || covered(x + k, y);
        up = up || covered(x, y - k);
        down = down || covered(x, y + k);
      }
      count += left && right && up && down ? 1 : 0;
    }
  return count;
}

TEST(WatertightRender, ClosedCadPartShowsNoBackgroundAlongItsSharedEdges) {
  const SurfaceModel model = loadModel(std::string(AB_TEST_DATA_DIR) + "/face_recognition_sample_part.stp");
  ASSERT_GT(model.edges.size(), 40u);
  // The control: the same faces meshed one by one (no B-rep edges, as render did before), whose boundary
  // vertices are not shared, shows the cracks this test looks for.
  SurfaceModel perFace = model;
  perFace.edges.clear();
  for (ModelFace& f : perFace.faces) f.boundary.clear();
  const glm::dvec3 lo(0.0, -105.0, 0.0), hi(315.0, 0.0, 225.0);  // the part's box (info)
  const double size = glm::length(hi - lo);
  int views = 0, specks = 0, controlSpecks = 0;
  for (std::size_t e = 0; e < model.edges.size() && views < 16; ++e) {
    const ModelEdge& edge = model.edges[e];
    if (edge.degenerate || edge.points.size() < 3 || edge.uses.size() != 2 || edge.uses[0].face == edge.uses[1].face)
      continue;
    // Curved edges (circles between the part's planes and cylinders), where per-face meshes part.
    const glm::dvec3 chord = edge.points.back() - edge.points.front();
    double sag = 0.0;
    for (const glm::dvec3& p : edge.points)
      sag =
          std::max(sag, glm::length(glm::cross(p - edge.points.front(), chord)) / std::max(glm::length(chord), 1e-300));
    if (!(sag > 1e-3 * size) && glm::length(chord) > 1e-3 * size) continue;
    const std::size_t k = edge.points.size() / 2;
    const glm::dvec3 mid = edge.points[k];
    glm::dvec3 normalSum(0.0);
    for (const EdgeUse& use : edge.uses) {
      const SurfaceSample s =
          model.faces[static_cast<std::size_t>(use.face)].surface->evaluate(use.uv[k].x, use.uv[k].y);
      glm::dvec3 n = glm::normalize(glm::cross(s.su, s.sv));
      if (glm::dot(n, normalSum) < 0.0) n = -n;
      normalSum += n;
    }
    const glm::dvec3 tangent = glm::normalize(edge.points[k + 1] - edge.points[k - 1]);
    // A view direction between the two faces' normals, tilted along the edge so neither face is edge-on.
    const glm::dvec3 dir = glm::normalize(glm::normalize(normalSum) + 0.3 * tangent);
    const glm::dvec3 up = glm::normalize(glm::cross(dir, tangent));
    for (double side : {1.0, -1.0}) {
      const glm::dvec3 eye = mid + side * 0.1 * size * dir;
      const Scene scene =
          parseScene(R"({"surface": "none.obj", "attributes": ["K"], "lens": {"size": 0.0},
        "tessellation": {"tolerance": 1.0},
        "camera": {"auto": false, "eye": )" +
                         vec(eye) + R"(, "target": )" + vec(mid) + R"(, "up": )" + vec(up) + R"(, "fov": 30},
        "image": {"legend": false}})",
                     examplePath("band.scene.json"));
      SceneRenderer gl(scene, model, Backend::Gl);
      const int w = 320, h = 240;
      const RenderResult r = gl.renderViewport(w, h);
      const int n = enclosedBackground(r, w, h, 4);
      EXPECT_EQ(n, 0) << "edge " << e << (side > 0 ? " from outside" : " from inside");
      specks += n;
      ++views;
      SceneRenderer control(scene, perFace, Backend::Gl);
      controlSpecks += enclosedBackground(control.renderViewport(w, h), w, h, 4);
    }
  }
  EXPECT_GE(views, 16);
  EXPECT_EQ(specks, 0);
  EXPECT_GT(controlSpecks, 20) << "the per-face mesh should crack (or the views miss the edges)";
  std::printf("background pixels inside the silhouette in %d views: %d (per-face mesh: %d)\n", views, specks,
              controlSpecks);
}

}  // namespace
}  // namespace ab::test
