#pragma once
// The viewer's mouse and keys over the picture (orbit, pan, zoom, click to pick, hover for a tooltip) and
// the picks they lead to, apart from the frame loop: each call is one step of a frame, within an ImGui
// frame, so that the loop reads as the order of its steps.
#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_picture.h"
#include "app/viewer/viewer_state.h"
#include "render/picking.h"
#include "render/window_context.h"

#include "app/pick_record.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ab {

// The camera the mouse and the scripted orbit move: from the first move on the state's own, starting
// where the scene's camera is.
void takeCamera(ViewerState& st, const PictureLayout& l, const PictureRenderer& pictures);

// Mouse input over the picture: left drag orbits, right or shift-left drag pans, the wheel zooms and a
// left click without drag picks. Returns the picture pixel to pick, if any.
std::optional<std::pair<int, int>> handleMouse(ViewerState& st, const PictureLayout& l, const PictureRenderer& pictures,
                                               double pixelScale);

// Keys (while the panel does not take the keyboard): the arrow keys orbit by 5 degrees, Page Up / Page Down
// zoom in and out by one wheel step; held keys repeat.
void handleKeys(ViewerState& st, const PictureLayout& l, const PictureRenderer& pictures);

// The tooltip's lines for a hit: where (face, u, v), then every attribute of the scene at that point, in scene
// order, one line each ("K = -0.0833"; "no data" where undefined), the lens under the cursor marked with '>'.
// Highlights and continuity entries have a value only in their own lens (the one the pixel shows).
std::vector<std::string> hoverLines(const PickRecord& record, const Scene& scene);

// The record under the mouse while it rests over the picture (no button down), as a tooltip: hoverLines.
// pictureLeft: the window x of the edited picture's left edge.
void hoverPick(ViewerState& st, const PictureLayout& l, const Picker& picker, const PictureRenderer& pictures,
               int pictureLeft, double pixelScale);

// --pick X,Y must be a pixel of the first picture.
void checkPickPixels(const ViewerOptions& o, const ViewerState& st, WindowContext& window);

// Evaluates the pick under pixel (x, y) of the picture (the picker of `pick`) into the state's pick window
// and the pick list.
void answerPick(ViewerState& st, const Picker& picker, const PictureRenderer& pictures, const PictureLayout& l,
                std::pair<int, int> pixel);

// Where the pick was: a ring around the pixel.
// pictureLeft: the window x of the picture's left edge (the sidebar, and compare mode's original half).
void drawPickMarker(const PickRecord& pick, int pictureLeft, double pixelScale);

}  // namespace ab
