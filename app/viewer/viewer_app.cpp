// The viewer's frame loop: one ViewerLoop holds what outlives a frame, and runViewer calls its steps in
// the order a frame needs them (input, panels and edits, picture, picks and saves, drawing, screenshot), so
// that the back-and-forth between the UI, the renderer, the geometry and the files reads in one place.
#include "app/viewer/viewer_app.h"

#include "app/cli_values.h"
#include "app/png_output.h"
#include "app/progress_line.h"
#include "app/viewer/edit_input.h"
#include "app/viewer/edit_overlay.h"
#include "app/viewer/edit_panel.h"
#include "app/viewer/edit_session.h"
#include "app/viewer/progress_bar.h"
#include "app/viewer/viewer_files.h"
#include "app/viewer/viewer_input.h"
#include "app/viewer/viewer_panels.h"
#include "app/viewer/viewer_picture.h"
#include "app/viewer/viewer_state.h"
#include "base/input_error.h"
#include "io/mesh_reader.h"
#include "render/camera.h"
#include "render/picking.h"
#include "render/window_context.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

namespace ab {

namespace {

// ImGui's context and its GLFW and OpenGL 3 backends for one window, torn down in reverse order.
class ImGuiSession {
 public:
  explicit ImGuiSession(WindowContext& window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
    ImGui::StyleColorsLight();
    ImGui_ImplGlfw_InitForOpenGL(window.handle(), true);
    ImGui_ImplOpenGL3_Init("#version 450 core");
  }
  ~ImGuiSession() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;

  void newFrame() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
  }
  void render() {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  }
};

// CPU time of the whole process (llvmpipe's threads included), in ms.
double processCpuMs() {
  rusage r{};
  getrusage(RUSAGE_SELF, &r);
  return 1e3 * static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
         1e-3 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Exponential average over about the last 16 values (the plain mean of the first ones).
double smoothed(double average, double value, long count) {
  const double a = count < 16 ? 1.0 / static_cast<double>(count + 1) : 1.0 / 16.0;
  return average + a * (value - average);
}

bool sameView(const CameraView& a, const CameraView& b) {
  return a.clipFromWorld == b.clipFromWorld && a.eye == b.eye && a.width == b.width && a.height == b.height;
}

// The window, or an InputError that says how to get a display.
void openWindow(std::optional<WindowContext>& window, const ViewerOptions& o) {
  try {
    window.emplace(o.width, o.height, "attrblocks view " + o.input);
  } catch (const WindowError& e) {
    throw InputError(o.input, 0, std::string(e.what()) + "; the viewer needs an X display (try xvfb-run -a)");
  }
}

// A single polygon mesh surface (subdivision) shows its control mesh as the edit window's cage.
void readCage(EditSession& session, const ViewerState& st) {
  if (!session.hasNurbs() && st.prepared.scene.surfaces.size() == 1 &&
      isPolygonMeshExtension(std::filesystem::path(surfacePath(st.prepared.scene, 0)).extension().string()))
    session.cage = readControlMesh(surfacePath(st.prepared.scene, 0));
}

// -v: what frames cost. The summary leaves the first frame out: llvmpipe compiles the fragment program
// there (seconds of CPU for exact mode), which is start-up, not what a frame costs.
struct FrameTimes {
  double cpu0 = 0.0;
  double frameMsTotal = 0.0, pictureMsTotal = 0.0, firstFrameMs = 0.0, firstFrameCpuMs = 0.0;
  long framesShown = 0, picturesTimed = 0;
  // The frames that drew a moving picture, apart.
  double movingMsTotal = 0.0, movingPictureMsTotal = 0.0, movingCpuMs = 0.0;
  long movingFrames = 0;

  // At the start of the second frame: the first one's cost aside, the counts from zero.
  void restartAfterFirstFrame() {
    firstFrameMs = frameMsTotal;
    firstFrameCpuMs = processCpuMs() - cpu0;
    cpu0 = processCpuMs();
    frameMsTotal = pictureMsTotal = 0.0;
    framesShown = picturesTimed = 0;
  }
  void addFrame(double frameMs, double pictureMs) {
    frameMsTotal += frameMs;
    pictureMsTotal += pictureMs;
    ++framesShown;
  }
  // The summary lines on stderr; `shown`: the last picture's layout.
  void report(const PictureLayout& shown, MotionLod lod) const {
    if (framesShown > 0 && picturesTimed > 0)
      std::cerr << "view: " << framesShown << " frames after the first at " << shown.width << " x " << shown.height
                << " (viewport " << shown.viewportWidth << " x " << shown.height << "), mean frame "
                << frameMsTotal / static_cast<double>(framesShown) << " ms, mean picture "
                << pictureMsTotal / static_cast<double>(picturesTimed) << " ms (" << picturesTimed
                << " pictures), process CPU " << (processCpuMs() - cpu0) / static_cast<double>(framesShown)
                << " ms per frame; first frame (shader compilation) " << firstFrameMs << " ms, CPU " << firstFrameCpuMs
                << " ms\n";
    if (movingFrames > 0)
      std::cerr << "view: " << movingFrames << " moving frames (--motion-lod " << motionLodName(lod) << "), mean frame "
                << movingMsTotal / static_cast<double>(movingFrames) << " ms ("
                << 1e3 * static_cast<double>(movingFrames) / movingMsTotal << " fps), mean picture "
                << movingPictureMsTotal / static_cast<double>(movingFrames) << " ms, process CPU "
                << movingCpuMs / static_cast<double>(movingFrames) << " ms per frame\n";
  }
};

// What one frame's steps hand on to the later ones.
struct Frame {
  int number = 1;
  bool screenshot = false, scriptedOrbit = false;
  std::chrono::steady_clock::time_point now;
  double cpu0 = 0.0;  // process CPU time at the frame's start (after the wait for events)
  int framebufferHeight = 0;
  PictureLayout layout;
  double scale = 1.0;   // framebuffer pixels per screen coordinate
  CameraView editView;  // the edited picture's camera before this frame's mouse and keys moved it
  bool moving = false;  // the camera moves: the picture is the cheap one of the state's MotionLod
  Quality quality = Quality::Scene;
  double pictureMs = 0.0;  // the time this frame took to render its picture (0: it kept the last one)
};

// Level of detail: a cheap picture is refined once the camera has been still for kSettleMs (and no drag
// is going on).
constexpr double kSettleMs = 200.0;

// The frame loop's state between frames and its steps, in the order runViewer calls them.
struct ViewerLoop {
  ViewerLoop(const ViewerOptions& options, WindowContext& w, ViewerState& state, ImGuiSession& imgui,
             PictureRenderer& renderer, EditSession& edits);

  Frame beginFrame(int number);
  void handleInput(Frame& f);
  void chooseQuality(Frame& f);
  PanelRequests drawPanels(const Frame& f);
  void renderPicture(Frame& f);
  void answerPicks(const PictureLayout& l);
  void saveRequested(const PanelRequests& requests, const PictureLayout& l);
  void drawWindow(const Frame& f);
  bool takeScreenshot(const Frame& f);
  void endFrame(const Frame& f);
  void saveOnExit();

  void waitForEvents(const Frame& f);
  void pinCamera(const PictureLayout& l);
  void followEdits(const PictureLayout& l);

  const ViewerOptions& o;
  WindowContext& window;
  ViewerState& st;
  ImGuiSession& ui;
  PictureRenderer& pictures;
  EditSession& session;
  std::optional<PreparedScene> original;  // compare mode's left half, prepared when first asked for
  int uploaded = 0;                       // the renderer holds the scene as loaded; command-line edits changed it since
  // The same picker as `pick` (no GL read-back); built again after each edit.
  std::optional<Picker> picker;
  std::vector<std::pair<int, int>> pickRequests;
  Image picture;
  PictureLayout shown;
  std::chrono::steady_clock::time_point last;  // the last frame's start (the crawl's clock)
  // The camera of the picture shown and its quality, and when the camera last changed.
  std::optional<CameraView> shownView;
  Quality shownQuality = Quality::Scene;
  std::optional<std::chrono::steady_clock::time_point> lastMove;
  bool dragHeld = false;  // a mouse button held over the picture (last frame)
  FrameTimes times;
};

// The command line's edits, picks and modes, before the first frame.
ViewerLoop::ViewerLoop(const ViewerOptions& options, WindowContext& w, ViewerState& state, ImGuiSession& imgui,
                       PictureRenderer& renderer, EditSession& edits)
    : o(options), window(w), st(state), ui(imgui), pictures(renderer), session(edits) {
  int fw = 0, fh = 0;
  window.framebufferSize(fw, fh);
  const PictureLayout l = layoutPicture(st.prepared.scene, fw, fh);
  applyCommandLineEditing(session, st, o, pictures.cameraView(l.viewportWidth, l.height), o.input);
  if (session.version() > 0) pinCamera(l);
  picker.emplace(st.prepared, st.input.model);
  pickRequests = o.picks;
  checkPickPixels(o, st, window);
  last = std::chrono::steady_clock::now();
  st.crawling = o.crawl;
  st.motionLod = o.motionLod == "half"  ? MotionLod::Half
                 : o.motionLod == "off" ? MotionLod::Off
                                        : MotionLod::Interpolated;
  times.cpu0 = processCpuMs();
}

// An automatic camera frames the surface's bounds; once the surface is edited the view is pinned where
// it is, so that a saved scene shows what the viewer showed (render would frame the edited bounds).
void ViewerLoop::pinCamera(const PictureLayout& l) {
  if (st.prepared.scene.camera.autoFrame) takeCamera(st, l, pictures);
}

// The wait for events, the crawl's clock and the picture's layout, then a new ImGui frame.
Frame ViewerLoop::beginFrame(int number) {
  if (number == 2) times.restartAfterFirstFrame();
  Frame f;
  f.number = number;
  f.screenshot = !o.screenshot.empty();
  f.scriptedOrbit = o.orbit != 0.0 && number <= o.frames;
  waitForEvents(f);
  f.now = std::chrono::steady_clock::now();
  f.cpu0 = processCpuMs();
  if (st.crawling) {
    st.seconds += std::chrono::duration<double>(f.now - last).count();
    st.dirty = true;
  }
  last = f.now;
  int fw = 0;
  window.framebufferSize(fw, f.framebufferHeight);
  f.layout = layoutPicture(st.prepared.scene, fw, f.framebufferHeight);
  ui.newFrame();
  return f;
}

// Idle: wait for events, or until a cheap picture is due for refinement (a held drag waits for the
// release, an event).
void ViewerLoop::waitForEvents(const Frame& f) {
  const bool refinePending = shownQuality != Quality::Scene && lastMove;
  double timeout = 0.25;
  if (refinePending && !dragHeld) timeout = std::min(timeout, 1e-3 * (kSettleMs - msSince(*lastMove)));
  const bool animating = st.crawling || st.dirty || f.scriptedOrbit;
  window.pollEvents(!animating && (!f.screenshot || refinePending) && timeout > 1e-3, timeout);
}

// The scripted orbit, then the mouse (editing first: a drag of a control point neither orbits nor picks),
// the keys and the hover tooltip.
void ViewerLoop::handleInput(Frame& f) {
  const PictureLayout& l = f.layout;
  if (f.scriptedOrbit) {
    takeCamera(st, l, pictures);
    st.camera.azimuth += o.orbit;
    st.dirty = true;
    lastMove = f.now;
  }
  f.editView = pictures.cameraView(pictures.editedWidth(l), l.height);
  f.scale = window.pixelScale();
  if (!handleEditInput(session, st, f.editView, kSidebarWidth + pictures.editedLeft(l), f.scale))
    if (auto click = handleMouse(st, l, pictures, f.scale)) {
      // In compare mode only the edited (right) half picks.
      if (click->first >= pictures.editedLeft(l))
        pickRequests.push_back({click->first - pictures.editedLeft(l), click->second});
    }
  handleKeys(st, l, pictures);
  hoverPick(st, l, *picker, pictures, kSidebarWidth + pictures.editedLeft(l), f.scale);
}

// The camera moves while it differs from the shown picture's, for kSettleMs after that, and while a
// drag goes on; the status line says what this frame shows.
void ViewerLoop::chooseQuality(Frame& f) {
  if (shownView && !sameView(*shownView, pictures.view(f.layout))) lastMove = f.now;
  // A held button keeps a cheap picture (the drag may go on) but does not turn an exact one cheap.
  const ImGuiIO& io = ImGui::GetIO();
  dragHeld = !io.WantCaptureMouse && (io.MouseDown[0] || io.MouseDown[1]);
  f.moving = lastMove && (msSince(*lastMove) < kSettleMs || (dragHeld && shownQuality != Quality::Scene));
  f.quality = f.moving ? movingQuality(st.motionLod, st.prepared.scene.evaluation) : Quality::Scene;
  st.showing = showingText(f.quality, f.moving, st.prepared.scene.evaluation);
}

// The sidebar, the edit window (whose edits the renderers and the picker then follow) and the pick window;
// what the sidebar's buttons ask of the loop comes back.
PanelRequests ViewerLoop::drawPanels(const Frame& f) {
  const PanelRequests requests = ab::drawPanels(st, kSidebarWidth, f.framebufferHeight);
  drawEditPanel(session, st,
                static_cast<float>(kSidebarWidth + f.layout.viewportWidth - 8) / static_cast<float>(f.scale), 8.0f);
  followEdits(f.layout);
  drawPickPanel(st, static_cast<float>(kSidebarWidth + 8) / static_cast<float>(window.pixelScale()),
                static_cast<float>(f.framebufferHeight - 8) / static_cast<float>(window.pixelScale()));
  if (requests.resetCamera) {
    st.cameraMoved = false;
    st.dirty = true;
  }
  return requests;
}

// Compare mode switched, or the surface edited: the renderers and the picker take the new scene.
void ViewerLoop::followEdits(const PictureLayout& l) {
  if (session.compare != pictures.comparing()) {
    if (session.compare && !original) {
      PrepareOptions options = st.input.prepareOptions();
      options.progress = st.progress;
      st.runLongWork([&] { original = prepareScene(st.prepared.scene, session.original, options); });
      original->boundsMin = st.prepared.boundsMin;  // the same framing as the edited half
      original->boundsMax = st.prepared.boundsMax;
      original->radius = st.prepared.radius;
    }
    pictures.setOriginal(session.compare ? &*original : nullptr);
    st.dirty = true;
  }
  if (session.version() != uploaded) {
    pinCamera(l);
    pictures.reload();
    picker.emplace(st.prepared, st.input.model);
    uploaded = session.version();
    st.dirty = true;
  }
}

// A new picture when the state changed, the quality or the layout differs from the shown one's.
void ViewerLoop::renderPicture(Frame& f) {
  const PictureLayout& l = f.layout;
  if (st.dirty || f.quality != shownQuality || l.width != shown.width || l.height != shown.height ||
      l.viewportWidth != shown.viewportWidth) {
    const auto t0 = std::chrono::steady_clock::now();
    picture = pictures.picture(l, f.quality);
    f.pictureMs = msSince(t0);
    st.pictureMs = smoothed(st.pictureMs, f.pictureMs, st.picturesRendered++);
    ++times.picturesTimed;
    shown = l;
    shownView = pictures.view(l);
    shownQuality = f.quality;
    st.dirty = false;
  }
}

// The clicks of this frame (and the command line's --pick at the first), on the picture just rendered.
void ViewerLoop::answerPicks(const PictureLayout& l) {
  for (const std::pair<int, int>& pixel : pickRequests) answerPick(st, *picker, pictures, l, pixel);
  pickRequests.clear();
}

void ViewerLoop::saveRequested(const PanelRequests& requests, const PictureLayout& l) {
  if (requests.saveScene) saveScene(st, l);
  if (requests.savePng) savePng(st, picture);
  if (requests.exportPicks) exportPicks(st);
}

// The picture, the control net over it, the pick's marker and the ImGui windows into the back buffer.
void ViewerLoop::drawWindow(const Frame& f) {
  window.drawImage(picture, kSidebarWidth);
  drawEditOverlay(session, f.editView, kSidebarWidth + pictures.editedLeft(f.layout), f.scale);
  if (st.pick) drawPickMarker(*st.pick, kSidebarWidth + pictures.editedLeft(f.layout), window.pixelScale());
  ui.render();
}

// --screenshot: the window after `frames` frames; with --settle once the camera rests and the picture is
// the scene's own. True when written (the viewer ends).
bool ViewerLoop::takeScreenshot(const Frame& f) {
  const bool settled = !o.settle || (!f.moving && shownQuality == Quality::Scene);
  if (!(f.screenshot && f.number >= o.frames && settled)) return false;
  writePngFile(o.screenshot, window.readFramebuffer());
  times.addFrame(msSince(f.now), f.pictureMs);
  return true;
}

void ViewerLoop::endFrame(const Frame& f) {
  window.swapBuffers();
  // After the wait for events: what one frame costs while the lenses crawl.
  st.frameMs = smoothed(st.frameMs, msSince(f.now), f.number - 1);
  times.addFrame(msSince(f.now), f.pictureMs);
  if (f.moving && f.pictureMs > 0.0 && f.number > 1) {
    times.movingMsTotal += msSince(f.now);
    times.movingPictureMsTotal += f.pictureMs;
    times.movingCpuMs += processCpuMs() - f.cpu0;
    ++times.movingFrames;
  }
}

// The buttons' actions on exit, for scripts; failures are errors here, not panel messages.
void ViewerLoop::saveOnExit() {
  if (!o.saveObj.empty()) session.saveObj(st, o.saveObj);
  if (!o.saveScene.empty()) writeViewScene(st, shown, o.saveScene);
  if (!o.savePng.empty()) writePngFile(o.savePng, picture);
  if (!o.savePicks.empty()) writePickList(st, o.savePicks);
}

}  // namespace

void runViewer(const ViewerOptions& o) {
  WarningsOnSuccess warnings;
  // Reading the files comes before the window (bad input is refused without one): a terminal's progress line.
  std::optional<ProgressLine> terminal(std::in_place, o.quiet);
  LoadOptions load;
  load.scheme = parseScheme(o.scheme);
  load.progress = terminal->progress();
  LoadedScene loaded = loadSceneOrSurface(o.input, load);
  terminal.reset();
  warnings.add(loaded.model);
  std::optional<WindowContext> window;
  openWindow(window, o);
  ImGuiSession ui(*window);
  // Tessellation and ranges, now and after edits: a progress bar in the window.
  Progress progress;
  ViewerState st(std::move(loaded), &progress, [&window, &progress](const std::function<void()>& work) {
    runWithProgressBar(*window, progress, work);
  });
  PictureRenderer pictures(st);
  EditSession session(st.input.model);
  readCage(session, st);
  ViewerLoop loop(o, *window, st, ui, pictures, session);
  for (int frame = 1; !window->shouldClose(); ++frame) {
    Frame f = loop.beginFrame(frame);
    loop.handleInput(f);
    loop.chooseQuality(f);
    const PanelRequests requests = loop.drawPanels(f);
    loop.renderPicture(f);
    loop.answerPicks(f.layout);
    loop.saveRequested(requests, f.layout);
    loop.drawWindow(f);
    if (loop.takeScreenshot(f)) break;
    loop.endFrame(f);
  }
  if (o.verbose) loop.times.report(loop.shown, st.motionLod);
  loop.saveOnExit();
}

}  // namespace ab
