#pragma once
// The viewer's app loop: opens the window, wires the ImGui panels, the mouse (orbit, pan, zoom, click to
// pick into the pick list, hover for a tooltip; both through the Picker that `pick` uses) and the GL renderer to one
// ViewerState, and renders a frame whenever the state changes (every frame while the lenses crawl). With a screenshot
// path it renders `frames` frames, writes the window (panel included) as a PNG and returns.
#include "app/edit_options.h"

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ab {

struct ViewerOptions {
  std::string input;  // scene file or surface file
  std::string scheme;
  int width = 1280, height = 800;  // window size (the sidebar takes its left part)
  std::string screenshot;
  int frames = 3;
  bool crawl = false;                      // start with the lenses crawling (a new picture every frame)
  bool verbose = false;                    // on exit, print the frame times to stderr
  bool quiet = false;                      // no progress line on the terminal while the files are read
  std::string motionLod = "interpolated";  // while the camera moves: interpolated, half or off (MotionLod)
  // Scripted camera motion (measurement, tests): the camera orbits `orbit` degrees of azimuth per frame
  // for the first `frames` frames. With `settle` the screenshot waits until the picture after the motion is
  // the scene's own (the camera still for the settle time), instead of showing the last moving frame.
  double orbit = 0.0;
  bool settle = false;
  // Editing from the command line (scripts, tests, docs), applied before the first frame in this order:
  // ranges frozen, edits, then `drag` (I, J, DX, DY: control point (I,J) dragged by (DX,DY) picture pixels
  // in the view plane, through the same code as a mouse drag), selection, compare mode.
  std::vector<ScriptedEdit> edits;
  int editFace = -1;  // -1: the first NURBS face
  std::optional<std::array<double, 4>> drag;
  std::vector<std::pair<int, int>> select;
  bool compare = false, freezeRanges = false, hideNet = false;
  std::string saveObj;                     // on exit: the edited model as OBJ (and the saved scene names it)
  std::vector<std::pair<int, int>> picks;  // pixels of the picture to pick at start (into the pick list)
  std::string saveScene, savePng;          // "save scene" / "save PNG" to these files when the viewer ends
  std::string savePicks;                   // "export CSV" of the pick list to this file when the viewer ends
};

// Throws InputError for bad input and when no window can be opened (no display).
void runViewer(const ViewerOptions& options);

}  // namespace ab
