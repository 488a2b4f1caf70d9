// `attrblocks view SCENE.json|SURFACE`: the interactive viewer (app/viewer/). With --screenshot it renders
// a few frames, saves the window as a PNG and exits (tests run it under xvfb-run).
#include "app/cli_values.h"
#include "app/commands.h"
#include "app/edit_options.h"
#include "app/png_output.h"
#include "app/viewer/viewer_app.h"
#include "base/file_checks.h"
#include "base/input_error.h"
#include "io/atomic_file.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>

namespace ab {

namespace {

struct ViewCommandOptions {
  ViewerOptions viewer;
  std::string drag;
  std::vector<std::string> picks, select, sink;
};

// Every file the viewer will write, checked before the window opens (the input first, so that an output
// naming it is refused here): a refused name leaves no screenshot and prints no pick.
void checkViewOutputs(const ViewerOptions& v) {
  checkInputFile(v.input, "not a scene or surface file");
  for (const std::string* png : {&v.screenshot, &v.savePng})
    if (!png->empty()) checkPngPath(*png), checkOutputLocation(*png);
  if (!v.saveObj.empty()) {
    const std::string ext = std::filesystem::path(v.saveObj).extension().string();
    if (ext != ".obj" && ext != ".OBJ") throw InputError(v.saveObj, 0, "--save-obj writes an OBJ file (.obj)");
    checkOutputLocation(v.saveObj);
  }
  for (const std::string* other : {&v.saveScene, &v.savePicks})
    if (!other->empty()) checkOutputLocation(*other);
}

void runView(ViewCommandOptions& o, const CLI::App& sub) {
  const std::string& file = o.viewer.input;
  checkViewOutputs(o.viewer);
  for (const std::string& p : o.picks) o.viewer.picks.push_back(parsePixel(p, "--pick", file));
  o.viewer.edits = editsInOrder(sub, file);
  if (!o.drag.empty()) {
    auto d = numbersOfFile(o.drag, 4, "--drag", file);
    o.viewer.drag = std::array<double, 4>{d[0], d[1], d[2], d[3]};
  }
  for (const std::string& text : o.select) {
    auto ij = numbersOfFile(text, 2, "--select", file);
    o.viewer.select.emplace_back(static_cast<int>(ij[0]), static_cast<int>(ij[1]));
  }
  runViewer(o.viewer);
}

}  // namespace

void addViewCommand(CLI::App& app) {
  auto o = std::make_shared<ViewCommandOptions>();
  CLI::App* sub = app.add_subcommand("view", "Interactive viewer (OpenGL window with a control panel)");
  sub->footer(
      "Left drag orbits, right or shift-left drag pans, the wheel zooms (arrow keys orbit, Page Up/Down zoom);\n"
      "while the camera moves the picture is a cheap one (--motion-lod), the exact one follows when it rests.\n"
      "A click picks the surface (the picker of 'pick': ray hit refined on the exact surface, no GL\n"
      "read-back), the pick window shows face, u, v and the exact attributes there (as 'pick' prints them)\n"
      "and the click joins the pick list (a table in the panel, 'export CSV' writes it); hovering shows the same "
      "values in a tooltip. The panel sets lens\n"
      "size, phase, crawl, tiling, layout, ramps and ranges, lighting, background, overlays and exact or\n"
      "interpolated evaluation; 'save scene' writes the view as a scene file for 'render', 'save PNG' the\n"
      "picture right of the panel. A surface file instead of a scene shows all faces with K, H, su, sv in\n"
      "a 2 x 2 block. Needs an X display (xvfb-run -a for a virtual one).\n"
      "Editing (NURBS faces): the control net is drawn over the surface; click a control point to select it\n"
      "(shift-click adds), drag it to move the selection in the view plane, or along x, y, z or the surface\n"
      "normal while X, Y, Z or N is held; Ctrl+Z / Ctrl+Y undo and redo. The Edit window has exact\n"
      "coordinates and weight, row/column selection, the knot vectors (move, insert, remove, re-space,\n"
      "elevate), compare mode, frozen ranges and 'save OBJ'. The edit options of 'edit' (--move, --weight,\n"
      "--insert-knot, ...) and --drag apply before the first frame, for scripts.");
  sub->add_option("input", o->viewer.input, "Scene file (.json) or surface file")->required()->check(CLI::ExistingFile);
  sub->add_option("--width", o->viewer.width, "Window width in px (the panel takes 380)")
      ->check(CLI::Range(400, 16384))
      ->capture_default_str();
  sub->add_option("--height", o->viewer.height, "Window height in px")
      ->check(CLI::Range(200, 16384))
      ->capture_default_str();
  sub->add_option("--screenshot", o->viewer.screenshot, "Render --frames frames, save the window to this PNG, exit");
  sub->add_option("--frames", o->viewer.frames, "Frames before the screenshot")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  sub->add_flag("--crawl", o->viewer.crawl, "Start with the lenses crawling (a new picture every frame)");
  sub->add_flag("-v,--verbose", o->viewer.verbose,
                "On exit, print the mean frame and picture times (ms) to stderr, as the status line shows them\n"
                "(the frames that drew a moving picture also apart)");
  sub->add_option("--motion-lod", o->viewer.motionLod,
                  "While the camera moves (drag, wheel, --orbit): 'interpolated' draws the interpolated mode\n"
                  "(per-vertex exact values, interpolated), 'half' the scene's mode at half the resolution, scaled\n"
                  "up; 'off' the scene's own picture every frame. Once the camera has been still for 200 ms (and no\n"
                  "mouse button is held) the scene's own picture follows; ranges, legends and picks are the same in\n"
                  "both. The status line says which is shown (\"moving: interpolated\", \"exact\")")
      ->check(CLI::IsMember({"interpolated", "half", "off"}))
      ->capture_default_str();
  sub->add_option("--orbit", o->viewer.orbit,
                  "Scripted camera motion (measurements): orbit DEG degrees of azimuth per frame for the first\n"
                  "--frames frames")
      ->check(CLI::Range(-180.0, 180.0));
  sub->add_flag("--settle", o->viewer.settle,
                "With --orbit and --screenshot: take the screenshot once the camera has come to rest and the\n"
                "picture is the scene's own again (instead of the last moving frame)");
  sub->add_option("--pick", o->picks,
                  "Pick pixel X,Y of the picture (right of the panel) at start (repeatable; each goes into the\n"
                  "pick list and prints its 'pick' record on stdout)");
  sub->add_option("--save-scene", o->viewer.saveScene, "On exit, save the view as a scene file (as 'save scene')");
  sub->add_option("--save-png", o->viewer.savePng, "On exit, save the picture right of the panel (as 'save PNG')");
  sub->add_option("--save-picks", o->viewer.savePicks,
                  "On exit, write the pick list as CSV (as 'export CSV'; the columns of 'pick --format csv')");
  addSchemeOption(*sub, o->viewer.scheme);
  addQuietFlag(*sub, o->viewer.quiet);
  sub->add_option("--face", o->viewer.editFace, "NURBS face to edit (default: the first)")
      ->check(CLI::NonNegativeNumber);
  addEditOptions(*sub, o->sink);
  sub->add_option("--drag", o->drag,
                  "I,J,DX,DY: drag control point (I,J) by (DX,DY) pixels in the view plane at start");
  sub->add_option("--select", o->select, "I,J: select control point (I,J) at start (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_flag("--compare", o->viewer.compare, "Show the original (left) and the edited surface (right)");
  sub->add_flag("--freeze-ranges", o->viewer.freezeRanges, "Keep the colour ranges of the surface as loaded");
  sub->add_flag("--hide-net", o->viewer.hideNet, "Do not draw the control net (or cage)");
  sub->add_option("--save-obj", o->viewer.saveObj, "On exit, save the edited surface as OBJ (a saved scene names it)");
  sub->callback([o, sub] { runView(*o, *sub); });
}

}  // namespace ab
