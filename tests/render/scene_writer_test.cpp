// Scene writer: parse(write(scene)) is the same scene for every example and for a scene that sets every key
// away from its default, surface paths still find the same files from another folder, and a written scene
// renders the same picture as the scene it came from.
#include "render/scene_writer.h"

#include "render/default_scene.h"
#include "render/scene_renderer.h"
#include "tests/render/render_fixtures.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace ab {
namespace {

namespace fs = std::filesystem;

void expectSameScene(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.surfaces.size(), b.surfaces.size());
  for (std::size_t i = 0; i < a.surfaces.size(); ++i)
    EXPECT_EQ(fs::weakly_canonical(surfacePath(a, i)), fs::weakly_canonical(surfacePath(b, i)));
  EXPECT_EQ(a.faces, b.faces);
  ASSERT_EQ(a.attributes.size(), b.attributes.size());
  for (std::size_t i = 0; i < a.attributes.size(); ++i) {
    const AttributeSpec &x = a.attributes[i], &y = b.attributes[i];
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.attribute, y.attribute);
    EXPECT_EQ(x.highlight, y.highlight);
    EXPECT_EQ(x.field, y.field);
    EXPECT_EQ(x.ramp, y.ramp);
    EXPECT_EQ(x.colors, y.colors);
    ASSERT_EQ(x.stops.size(), y.stops.size());
    for (std::size_t k = 0; k < x.stops.size(); ++k) {
      EXPECT_EQ(x.stops[k].value, y.stops[k].value);
      EXPECT_EQ(x.stops[k].color, y.stops[k].color);
    }
    EXPECT_EQ(x.diverging, y.diverging);
    EXPECT_EQ(x.center, y.center);
    EXPECT_EQ(x.symmetric, y.symmetric);
    EXPECT_EQ(x.range.kind, y.range.kind);
    if (x.range.kind != RangeKind::Auto) {
      EXPECT_EQ(x.range.a, y.range.a);
      EXPECT_EQ(x.range.b, y.range.b);
    }
    EXPECT_EQ(x.logScale, y.logScale);
    EXPECT_EQ(x.steps, y.steps);
  }
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (std::size_t i = 0; i < a.fields.size(); ++i) {
    const FieldSpec &x = a.fields[i], &y = b.fields[i];
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.samples.empty(), y.samples.empty());
    if (!x.samples.empty()) {
      EXPECT_EQ(fs::weakly_canonical(scenePath(a, x.samples)), fs::weakly_canonical(scenePath(b, y.samples)));
    }
    if (!x.reference.empty()) {
      EXPECT_EQ(fs::weakly_canonical(scenePath(a, x.reference)), fs::weakly_canonical(scenePath(b, y.reference)));
    }
    EXPECT_EQ(x.column, y.column);
    EXPECT_EQ(x.power, y.power);
    EXPECT_EQ(x.neighbours, y.neighbours);
    EXPECT_EQ(x.parameterSpace, y.parameterSpace);
    EXPECT_EQ(x.scale, y.scale);
  }
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.space, b.space);
  EXPECT_EQ(a.blocks, b.blocks);
  EXPECT_EQ(a.lensSize, b.lensSize);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.crawl, b.crawl);
  EXPECT_EQ(a.background, b.background);
  if (a.background == BackgroundMode::Attribute) {
    EXPECT_EQ(a.backgroundAttribute, b.backgroundAttribute);
  }
  EXPECT_EQ(a.lighting, b.lighting);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.spans, b.spans);
  EXPECT_EQ(a.spanDashes, b.spanDashes);
  EXPECT_EQ(a.isolines, b.isolines);
  EXPECT_EQ(a.lineWidth, b.lineWidth);
  EXPECT_EQ(a.evaluation, b.evaluation);
  EXPECT_EQ(a.precision, b.precision);
  EXPECT_EQ(a.camera.autoFrame, b.camera.autoFrame);
  EXPECT_EQ(a.camera.fov, b.camera.fov);
  if (a.camera.autoFrame) {
    EXPECT_EQ(a.camera.azimuth, b.camera.azimuth);
    EXPECT_EQ(a.camera.elevation, b.camera.elevation);
    EXPECT_EQ(a.camera.zoom, b.camera.zoom);
  } else {
    EXPECT_EQ(a.camera.eye, b.camera.eye);
    EXPECT_EQ(a.camera.target, b.camera.target);
    EXPECT_EQ(a.camera.up, b.camera.up);
  }
  EXPECT_EQ(a.highlights.zebraAxis, b.highlights.zebraAxis);
  EXPECT_EQ(a.highlights.zebraStripes, b.highlights.zebraStripes);
  EXPECT_EQ(a.highlights.light, b.highlights.light);
  EXPECT_EQ(a.highlights.isophoteBands, b.highlights.isophoteBands);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.legend, b.legend);
  EXPECT_EQ(a.tolerance, b.tolerance);
  EXPECT_EQ(a.maxTriangles, b.maxTriangles);
  EXPECT_EQ(a.maxEdge, b.maxEdge);
}

// Writes `scene` into another folder than its own and reads it back.
Scene roundTrip(const Scene& scene) {
  const fs::path dir = fs::temp_directory_path() / "attrblocks_scene_writer_test" / "elsewhere";
  fs::create_directories(dir);
  const std::string file = (dir / "saved.scene.json").string();
  return parseScene(sceneToJson(scene, file), file);
}

TEST(SceneWriter, EveryExampleReadsBackTheSame) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(test::examplePath(""))) {
    const std::string name = entry.path().filename().string();
    if (!name.ends_with(".scene.json")) continue;
    SCOPED_TRACE(name);
    const Scene scene = test::exampleScene(name);
    expectSameScene(scene, roundTrip(scene));
    ++count;
  }
  EXPECT_GE(count, 5);
}

TEST(SceneWriter, NonDefaultValuesReadBackTheSame) {
  Scene s = parseScene(R"({
    "surface": ["torus.obj", "sphere.obj"], "faces": [1, 0],
    "attributes": [
      {"name": "K", "ramp": "coolwarm", "center": 0.1, "symmetric": false, "range": [-0.3, 0.7]},
      {"name": "H", "colors": ["#0000ff", [1, 1, 1], "#ff0000"], "center": 0.5, "range": {"percentile": [2, 97]}},
      {"name": "su", "ramp": "viridis", "scale": "log", "steps": 5},
      {"name": "sv", "stops": [[0, "#000000"], [2.5, "#ff8000"], [3, "#ffffff"]]},
      {"name": "zebra"}, {"name": "isophotes", "ramp": "greys", "steps": 6},
      {"name": "T", "samples": "heated_plate_samples.csv", "ramp": "magma", "scale": "log", "range": [300, 400],
       "power": 3, "neighbours": 8, "space": "parameter"},
      {"name": "gap", "reference": "sheet_rest.obj", "scale": -2.5, "ramp": "RdBu", "center": 0.1, "steps": 4}
    ],
    "layout": {"cells": [["K", "H", "zebra", "T"], ["su", "sv", "isophotes", "gap"]]},
    "highlights": {"zebra": {"axis": [0.3, 1, 0.2], "stripes": 12}, "isophotes": {"light": [1, 1, 1], "bands": 5}},
    "tiling": {"space": "pixel", "size": [100, 80]},
    "lens": {"size": 0.6, "phase": [0.5, 0.25], "crawl": [1, -0.5]},
    "background": "sv", "lighting": false,
    "overlays": {"edges": true, "spans": true, "dashes": 12, "isolines": 4, "width": 2.5},
    "evaluation": "interpolated", "precision": "float",
    "camera": {"eye": [10, 1, 5], "target": [0.5, 0, 0], "up": [0, 1, 1], "fov": 40},
    "image": {"width": 320, "height": 200, "legend": false},
    "tessellation": {"tolerance": 0.01, "max_triangles": 5000, "max_edge": 0.05}
  })",
                       test::examplePath("x.scene.json"));
  expectSameScene(s, roundTrip(s));
  s.camera = CameraSpec{};
  s.camera.azimuth = -75.0;
  s.camera.zoom = 1.5;
  s.background = BackgroundMode::None;
  expectSameScene(s, roundTrip(s));
}

TEST(SceneWriter, DefaultSceneOfASurfaceFile) {
  const Scene s = defaultScene(test::examplePath("torus.obj"));
  EXPECT_EQ(fs::weakly_canonical(surfacePath(s, 0)), fs::weakly_canonical(test::examplePath("torus.obj")));
  expectSameScene(s, roundTrip(s));
}

TEST(SceneWriter, DefaultSceneOfManyFacesTilesInPixelSpace) {
  // One block per face of a fine control mesh would make sub-pixel lenses (a moire, not a picture).
  const Scene few = defaultScene(test::examplePath("torus.obj"), 1);
  const Scene many = defaultScene(test::examplePath("quad_mesh.obj"), kDefaultSceneMaxParameterTiledFaces + 1);
  EXPECT_EQ(few.space, TilingSpace::Parameter);
  EXPECT_EQ(many.space, TilingSpace::Pixel);
  EXPECT_GE(many.blocks.x / many.columns(), 24.0);  // lens cells of at least 24 px
  expectSameScene(many, roundTrip(many));
}

TEST(SceneWriter, WrittenSceneRendersTheSamePicture) {
  const Scene scene = test::exampleScene("torus_2x2.scene.json");
  const SurfaceModel model = test::sceneModel(scene);
  const Image a = SceneRenderer(scene, model, Backend::Gl).render(200, 150);
  const Image b = SceneRenderer(roundTrip(scene), model, Backend::Gl).render(200, 150);
  EXPECT_EQ(a.rgba, b.rgba);
}

}  // namespace
}  // namespace ab
