#pragma once
// The picture right of the viewer's sidebar, apart from the frame loop that asks for it: its layout (laid
// out as `render` lays out its PNG, so that picks and saved PNGs agree with the window), the level of
// detail while the camera moves, and PictureRenderer, which owns the GL renderers and the legend panel's
// cache so that the loop only says which quality a frame needs.
#include "app/viewer/viewer_state.h"
#include "render/camera.h"
#include "render/gl_renderer.h"
#include "render/image.h"
#include "render/legend.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace ab {

// The picture right of the sidebar: the viewport and, when the scene has legends, the legend panel at its
// right, laid out as `render` lays out its PNG so that picks and saved PNGs agree with it.
struct PictureLayout {
  int width = 16, height = 16, viewportWidth = 16;
};

PictureLayout layoutPicture(const Scene& scene, int framebufferWidth, int framebufferHeight);

// What a picture is: the scene's own (its evaluation mode at full resolution) or, while the camera moves,
// the cheap picture of the state's MotionLod.
enum class Quality { Scene, Interpolated, Half };

// The moving picture of `lod` for a scene evaluated in `mode` (an interpolated scene is its own cheap picture).
Quality movingQuality(MotionLod lod, Evaluation mode);

// The status line's words for a picture of quality `q` of a scene evaluated in `mode`.
std::string showingText(Quality q, bool moving, Evaluation mode);

// Renders what the state shows: the viewport with the state's camera and crawl time. In compare mode the
// original surface fills the left half and the edited one the right half, both with the edited scene's
// uniform block (the same lenses, ramps and ranges).
class PictureRenderer {
 public:
  // Both renderers keep the values of the last camera (GlRenderer::setValueCache): crawling lenses and
  // panel changes other than the camera re-shade from them instead of evaluating every pixel again.
  explicit PictureRenderer(const ViewerState& state);

  // After the prepared scene changed (an edit): upload it again.
  void reload();
  // Compare mode on (with the original's prepared scene) or off (null).
  void setOriginal(const PreparedScene* original);
  bool comparing() const { return comparing_; }

  // Where the edited surface's viewport lies inside the picture.
  int editedLeft(const PictureLayout& l) const { return comparing_ ? l.viewportWidth / 2 : 0; }
  int editedWidth(const PictureLayout& l) const { return l.viewportWidth - editedLeft(l); }
  CameraView cameraView(int width, int height) const;

  // The edited surface's viewport: its camera and uniform block (what the picker shades too).
  CameraView view(const PictureLayout& l) const { return cameraView(editedWidth(l), l.height); }
  shared::UniformBlock block(const PictureLayout& l) const;

  // The picture in quality `q`: the legend panel is the same in every quality (the scene's ranges).
  Image picture(const PictureLayout& l, Quality q);

  glm::dvec3 centre() const { return 0.5 * (state_.prepared.boundsMin + state_.prepared.boundsMax); }

 private:
  // One viewport (width x height) of `r` with the state's camera, lenses and ramps, in quality `q`.
  Image viewport(GlRenderer& r, int width, int height, Quality q) const;

  // What the legend panel shows: its size, the ramps (ranges included), the layout and the names.
  std::string legendKey(const PictureLayout& l) const;

  const ViewerState& state_;
  GlRenderer renderer_;
  std::optional<GlRenderer> halfRenderer_;  // half-resolution moving frames (no value cache), made when needed
  std::optional<GlRenderer> originalRenderer_;
  bool comparing_ = false;
  Font font_;
  Image legend_;
  std::string legendKey_;
};

}  // namespace ab
