// pickPixels prepares only what its pixels need (ScenePreparation: the exact data of the faces under them),
// and its records are those of the whole preparation: the same JSON, byte for byte, as prepareScene +
// Picker + pickRecord on a grid of pixels of examples of every kind (NURBS, a subdivision mesh, a CAD part,
// see-through background, continuity bands, fields).
#include "app/pick_record.h"
#include "app/scene_model.h"
#include "render/legend.h"
#include "render/picking.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace ab {
namespace {

const std::string kExamples = std::string(AB_SOURCE_DIR) + "/examples/";

// The records of the whole preparation, as pickPixels made them before it prepared step by step.
std::vector<std::string> fullPreparation(const LoadedScene& input, int width, int height,
                                         const std::vector<std::pair<int, int>>& pixels) {
  const PreparedScene prepared = prepareScene(input.scene, input.model, input.prepareOptions());
  const Picker picker(prepared, input.model);
  const int viewportWidth = std::max(width - legendPanelWidth(input.scene, width), 16);
  const CameraView view = renderCameraView(prepared, viewportWidth, height);
  const shared::UniformBlock block = makeUniformBlock(prepared, viewportWidth, height, 0.0);
  std::vector<std::string> out;
  for (const auto& [x, y] : pixels)
    out.push_back(pickJson(pickRecord(picker, prepared, input.model, view, block, x, y)).dump());
  return out;
}

TEST(PickPixels, StepByStepPreparationGivesTheWholePreparationsRecords) {
  constexpr int kW = 240, kH = 180;
  std::vector<std::pair<int, int>> pixels;
  for (int y = 5; y < kH; y += 17)
    for (int x = 3; x < kW; x += 13) pixels.emplace_back(x, y);
  for (const char* file :
       {"torus_2x2.scene.json", "torus_see_through.scene.json", "quad_mesh_curvature.scene.json",
        "cad_sample.scene.json", "continuity_bands.scene.json", "heated_plate.scene.json", "polygon.obj"}) {
    SCOPED_TRACE(file);
    const LoadedScene input = loadSceneOrSurface(kExamples + file);
    const std::vector<std::string> expected = fullPreparation(input, kW, kH, pixels);
    const std::vector<PickRecord> records = pickPixels(input, kW, kH, pixels);
    ASSERT_EQ(records.size(), expected.size());
    int hits = 0;
    for (std::size_t i = 0; i < records.size(); ++i) {
      EXPECT_EQ(pickJson(records[i]).dump(), expected[i]) << "pixel " << pixels[i].first << "," << pixels[i].second;
      hits += records[i].hit ? 1 : 0;
    }
    EXPECT_GT(hits, 10);  // the grid sees the surface
  }
}

}  // namespace
}  // namespace ab
