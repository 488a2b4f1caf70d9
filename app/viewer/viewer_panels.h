#pragma once
// The viewer's ImGui panels: one sidebar that edits a ViewerState (lenses, tiling and layout, attribute
// ramps and ranges, look, overlays, camera) and shows the last pick. Edits mark the state dirty; actions
// that need the app loop (saving, resetting the camera) come back as requests.
#include "app/viewer/viewer_state.h"

namespace ab {

struct PanelRequests {
  bool saveScene = false;
  bool savePng = false;
  bool resetCamera = false;
  bool exportPicks = false;
};

// The sidebar's width in framebuffer pixels; the picture fills the rest of the window.
inline constexpr int kSidebarWidth = 380;

// Draws the sidebar at the window's left edge, `width` x `height` pixels, within an ImGui frame.
PanelRequests drawPanels(ViewerState& state, int width, int height);

// The last pick's record (the keys `pick` prints) in a small window with its bottom-left corner at
// (left, bottom) of the window.
void drawPickPanel(const ViewerState& state, float left, float bottom);

}  // namespace ab
