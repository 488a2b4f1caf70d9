// The rendering half of the viewer's picture (see viewer_picture.h): compare mode's two halves, the
// half-resolution moving frames and the legend panel, which is drawn again only when what it shows changed.
#include "app/viewer/viewer_picture.h"

#include "app/viewer/viewer_panels.h"

#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace ab {

namespace {

// A half-resolution frame's lengths in pixels (line widths, pixel-space tiling) halved, so that scaled up
// it shows the lenses and lines of the full-resolution frame.
void halvePixelLengths(shared::BlockParams& p) {
  p.edgeWidth *= 0.5f;
  p.spanWidth *= 0.5f;
  p.isoWidth *= 0.5f;
  p.bandWidth *= 0.5f;
  if (p.space == shared::kSpacePixel) {
    p.tilingX *= 0.5f;
    p.tilingY *= 0.5f;
  }
}

// `half` scaled up 2 x (nearest pixel) and cut to width x height.
Image scaledUp(const Image& half, int width, int height) {
  Image out(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) std::copy_n(half.pixel(x / 2, y / 2), 4, out.pixel(x, y));
  return out;
}

}  // namespace

PictureLayout layoutPicture(const Scene& scene, int framebufferWidth, int framebufferHeight) {
  PictureLayout l;
  l.width = std::max(framebufferWidth - kSidebarWidth, 16);
  l.height = std::max(framebufferHeight, 16);
  l.viewportWidth = std::max(l.width - legendPanelWidth(scene, l.width), 16);
  return l;
}

Quality movingQuality(MotionLod lod, Evaluation mode) {
  return lod == MotionLod::Interpolated ? (mode == Evaluation::Exact ? Quality::Interpolated : Quality::Scene)
         : lod == MotionLod::Half       ? Quality::Half
                                        : Quality::Scene;
}

std::string showingText(Quality q, bool moving, Evaluation mode) {
  const char* own = mode == Evaluation::Exact ? "exact" : "interpolated";
  const std::string what = q == Quality::Interpolated ? std::string("interpolated")
                           : q == Quality::Half       ? std::string(own) + " at half resolution"
                                                      : std::string(own);
  return moving ? "moving: " + what : what;
}

PictureRenderer::PictureRenderer(const ViewerState& state) : state_(state) {
  renderer_.setValueCache(true);
  renderer_.setScene(state.prepared);
}

void PictureRenderer::reload() {
  renderer_.setScene(state_.prepared);
  if (halfRenderer_) halfRenderer_->setScene(state_.prepared);
}

void PictureRenderer::setOriginal(const PreparedScene* original) {
  if (original && !originalRenderer_) {
    originalRenderer_.emplace();
    originalRenderer_->setValueCache(true);
  }
  if (original) originalRenderer_->setScene(*original);
  comparing_ = original != nullptr;
}

CameraView PictureRenderer::cameraView(int width, int height) const {
  CameraSpec spec = state_.cameraSpec();
  // Each half of compare mode shows what the whole viewport showed: twice the horizontal field of view
  // of a half-width picture (automatic cameras fit the surface to any aspect by themselves).
  if (comparing_ && !spec.autoFrame)
    spec.fov = 2.0 * glm::degrees(std::atan(2.0 * std::tan(0.5 * glm::radians(spec.fov))));
  return makeCameraView(spec, centre(), state_.prepared.radius, width, height);
}

shared::UniformBlock PictureRenderer::block(const PictureLayout& l) const {
  return makeUniformBlock(state_.prepared, editedWidth(l), l.height, state_.seconds);
}

Image PictureRenderer::picture(const PictureLayout& l, Quality q) {
  if (q == Quality::Half && !halfRenderer_) {
    halfRenderer_.emplace();
    halfRenderer_->setScene(state_.prepared);
  }
  // Half-resolution frames go to a renderer of their own: through renderer_ they would replace its value
  // cache (full-resolution layers) by half-resolution ones every frame.
  Image edited = viewport(q == Quality::Half ? *halfRenderer_ : renderer_, editedWidth(l), l.height, q);
  if (!comparing_ && l.viewportWidth == l.width) return edited;
  Image image(l.width, l.height);
  const int left = editedLeft(l), w = editedWidth(l);
  for (int y = 0; y < l.height; ++y) std::copy_n(edited.pixel(0, y), 4 * w, image.pixel(left, y));
  if (comparing_) {
    const Image o = viewport(*originalRenderer_, left, l.height, q);
    for (int y = 0; y < l.height; ++y) std::copy_n(o.pixel(0, y), 4 * left, image.pixel(0, y));
  }
  if (l.viewportWidth == l.width) return image;
  // The legend panel changes with the ranges and ramps, not with the camera or the crawl: draw it again
  // only when those (or the size) changed, and copy it in otherwise.
  const std::string key = legendKey(l);
  if (key != legendKey_) {
    drawLegends(image, l.viewportWidth, l.width - l.viewportWidth, state_.prepared, font_);
    legend_ = Image(l.width - l.viewportWidth, l.height);
    for (int y = 0; y < l.height; ++y)
      std::copy_n(image.pixel(l.viewportWidth, y), 4 * legend_.width, legend_.pixel(0, y));
    legendKey_ = key;
  } else {
    for (int y = 0; y < l.height; ++y)
      std::copy_n(legend_.pixel(0, y), 4 * legend_.width, image.pixel(l.viewportWidth, y));
  }
  return image;
}

Image PictureRenderer::viewport(GlRenderer& r, int width, int height, Quality q) const {
  if (q == Quality::Half) {
    const int hw = (width + 1) / 2, hh = (height + 1) / 2;
    shared::UniformBlock b = makeUniformBlock(state_.prepared, hw, hh, state_.seconds);
    halvePixelLengths(b.params);
    return scaledUp(r.render(cameraView(hw, hh), b).color, width, height);
  }
  shared::UniformBlock b = makeUniformBlock(state_.prepared, width, height, state_.seconds);
  if (q == Quality::Interpolated) b.params.evaluation = shared::kEvalInterpolated;
  return std::move(r.render(cameraView(width, height), b).color);
}

std::string PictureRenderer::legendKey(const PictureLayout& l) const {
  const PreparedScene& p = state_.prepared;
  std::string k = std::to_string(l.width) + "x" + std::to_string(l.height) + "/" + std::to_string(l.viewportWidth);
  for (std::size_t s = 0; s < p.displays.size(); ++s) {
    const shared::RampParams ramp = p.displays[s].ramp(p.scene.attributes[s]);
    k.append(reinterpret_cast<const char*>(&ramp), sizeof ramp);
    k += rangeRuleLabel(p.displays[s].range());
  }
  for (const auto& row : p.scene.cells)
    for (int c : row) k += "," + std::to_string(c);
  k += "/" + std::to_string(p.scene.backgroundAttribute);
  for (const AttributeSpec& a : p.scene.attributes) k += "/" + a.name + ":" + a.ramp;
  return k;
}

}  // namespace ab
