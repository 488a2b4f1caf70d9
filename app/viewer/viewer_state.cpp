#include "app/viewer/viewer_state.h"

#include "base/progress.h"
#include "render/ramps.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace ab {

namespace {

// "torus_2x2.scene.json" -> "torus_2x2", "torus.obj" -> "torus".
std::string stem(const std::string& path) {
  std::string s = std::filesystem::path(path).stem().string();
  if (s.size() > 6 && s.ends_with(".scene")) s.resize(s.size() - 6);
  return s;
}

}  // namespace

const char* motionLodName(MotionLod lod) {
  return lod == MotionLod::Interpolated ? "interpolated" : lod == MotionLod::Half ? "half" : "off";
}

ViewerState::ViewerState(LoadedScene loaded, Progress* progressIn,
                         std::function<void(const std::function<void()>&)> runLongIn)
    : input(std::move(loaded)), progress(progressIn), runLong(std::move(runLongIn)) {
  PrepareOptions options = input.prepareOptions();
  options.progress = progress;
  options.keepGrids = true;
  runLongWork([&] { prepared = prepareScene(input.scene, input.model, options); });
  const std::string base = stem(input.scene.file.empty() ? std::string("view") : input.scene.file);
  scenePath = base + ".view.scene.json";
  pngPath = base + ".view.png";
  picksPath = base + ".picks.csv";
}

void ViewerState::reprepare(bool keepGrid) {
  const glm::dvec3 lo = prepared.boundsMin, hi = prepared.boundsMax;
  const double radius = prepared.radius;
  const std::vector<FaceGrid> grids = keepGrid ? prepared.grids : std::vector<FaceGrid>{};
  PrepareOptions options = input.prepareOptions();
  options.progress = progress;
  options.keepGrids = true;
  if (keepGrid) options.grids = &grids;
  std::vector<std::optional<ResolvedRange>> manual;  // copied, so a preparation that throws leaves `prepared` whole
  for (const AttributeDisplay& d : prepared.displays) manual.push_back(d.manual);
  runLongWork([&] { prepared = prepareScene(prepared.scene, input.model, options); });
  prepared.boundsMin = lo;
  prepared.boundsMax = hi;
  prepared.radius = radius;
  // Manual ranges stay; the resolved ones follow the new values.
  for (std::size_t s = 0; s < manual.size() && s < prepared.displays.size(); ++s)
    prepared.displays[s].manual = manual[s];
  dirty = true;
}

void ViewerState::runLongWork(const std::function<void()>& work) {
  auto named = [&] {
    const ProgressPhase preparing(progress, "preparing the scene", 0);
    work();
  };
  if (runLong)
    runLong(named);
  else
    named();
}

CameraSpec ViewerState::cameraSpec() const { return cameraMoved ? camera.spec() : prepared.scene.camera; }

Scene ViewerState::currentScene(int width, int height) const {
  Scene s = prepared.scene;
  s.camera = cameraSpec();
  s.phase += s.crawl * seconds;
  s.width = width;
  s.height = height;
  // A manual range is written as [min, max]; the others keep their rule, which `render` resolves the same way.
  for (std::size_t i = 0; i < prepared.displays.size(); ++i)
    if (const AttributeDisplay& d = prepared.displays[i]; d.manual) {
      const ResolvedRange r = d.range();
      s.attributes[i].range = {RangeKind::Explicit, r.lo, r.hi};
    }
  return s;
}

}  // namespace ab
