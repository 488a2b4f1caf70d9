#include "app/viewer/viewer_state.h"

#include "base/progress.h"
#include "render/ramps.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace ab {

namespace {

// The extent of a slot's per-vertex values (finite, positive for log scales), symmetric about the centre
// of diverging ramps: the automatic range of an attribute whose scene range was not automatic.
ResolvedRange vertexRange(const PreparedScene& p, int slot) {
  const AttributeSpec& spec = p.scene.attributes[static_cast<std::size_t>(slot)];
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = static_cast<std::size_t>(slot); i < p.values.size();
       i += static_cast<std::size_t>(p.slotCount)) {
    const double x = p.values[i];
    if (!std::isfinite(x) || (spec.logScale && x <= 0.0)) continue;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  if (!(lo < hi)) return p.ranges[static_cast<std::size_t>(slot)];
  if (spec.diverging && spec.symmetric) {
    const double half = std::max(spec.center - lo, hi - spec.center);
    return {spec.center - half, spec.center + half};
  }
  return {lo, hi};
}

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
  runLongWork([&] { prepared = prepareScene(input.scene, input.model, options); });
  slots.resize(static_cast<std::size_t>(prepared.slotCount));
  resolveAutoRanges(true);
  const std::string base = stem(input.scene.file.empty() ? std::string("view") : input.scene.file);
  scenePath = base + ".view.scene.json";
  pngPath = base + ".view.png";
  picksPath = base + ".picks.csv";
}

void ViewerState::resolveAutoRanges(bool fromScene) {
  for (int s = 0; s < prepared.slotCount; ++s) {
    SlotDisplay& d = slots[static_cast<std::size_t>(s)];
    const ResolvedRange resolved = prepared.ranges[static_cast<std::size_t>(s)];
    if (fromScene) {
      d.spec = prepared.scene.attributes[static_cast<std::size_t>(s)];
      d.manual = d.spec.range.kind != RangeKind::Auto;
      d.manualRange = resolved;
    }
    d.automatic = d.spec.range.kind == RangeKind::Auto ? resolved : vertexRange(prepared, s);
  }
}

void ViewerState::reprepare(bool keepGrid) {
  const glm::dvec3 lo = prepared.boundsMin, hi = prepared.boundsMax;
  const double radius = prepared.radius;
  const std::vector<FaceGrid> grids = keepGrid ? prepared.grids : std::vector<FaceGrid>{};
  PrepareOptions options = input.prepareOptions();
  options.progress = progress;
  if (keepGrid) options.grids = &grids;
  runLongWork([&] { prepared = prepareScene(prepared.scene, input.model, options); });
  prepared.boundsMin = lo;
  prepared.boundsMax = hi;
  prepared.radius = radius;
  resolveAutoRanges(false);
  updateRamps();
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
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const SlotDisplay& d = slots[i];
    AttributeSpec& a = s.attributes[i];
    a = d.spec;
    if (d.manual) {
      a.range = {RangeKind::Explicit, d.manualRange.lo, d.manualRange.hi};
    } else if (a.range.kind != RangeKind::Auto) {
      // The viewer's automatic range is the vertex extent: write it so `render` shows the same colours.
      a.range = {RangeKind::Explicit, d.automatic.lo, d.automatic.hi};
    }
  }
  return s;
}

ResolvedRange SlotDisplay::resolved() const {
  ResolvedRange range = manual ? manualRange : automatic;
  if (!(range.lo < range.hi)) range.hi = range.lo + std::max(1e-12, 1e-6 * std::abs(range.lo));
  return range;
}

void ViewerState::updateRamps() {
  for (std::size_t s = 0; s < slots.size(); ++s) {
    const SlotDisplay& d = slots[s];
    const ResolvedRange range = d.resolved();
    prepared.scene.attributes[s] = d.spec;
    prepared.ranges[s] = range;
    prepared.ramps[s] = makeRampParams(d.spec, range.lo, range.hi, rampAttributeCode(d.spec));
  }
  dirty = true;
}

}  // namespace ab
