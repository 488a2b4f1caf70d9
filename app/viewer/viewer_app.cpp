#include "app/viewer/viewer_app.h"

#include "app/cli_values.h"
#include "app/png_output.h"
#include "app/viewer/edit_input.h"
#include "app/viewer/edit_overlay.h"
#include "app/viewer/edit_panel.h"
#include "app/viewer/edit_session.h"
#include "app/viewer/viewer_panels.h"
#include "app/viewer/viewer_state.h"
#include "base/input_error.h"
#include "io/atomic_file.h"
#include "io/mesh_reader.h"
#include "render/camera.h"
#include "render/gl_renderer.h"
#include "render/legend.h"
#include "render/picking.h"
#include "render/scene_writer.h"
#include "render/window_context.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <glm/trigonometric.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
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

// The picture right of the sidebar: the viewport and, when the scene has legends, the legend panel at its
// right, laid out as `render` lays out its PNG so that picks and saved PNGs agree with it.
struct PictureLayout {
  int width = 16, height = 16, viewportWidth = 16;
};

PictureLayout layoutPicture(const Scene& scene, int framebufferWidth, int framebufferHeight) {
  PictureLayout l;
  l.width = std::max(framebufferWidth - kSidebarWidth, 16);
  l.height = std::max(framebufferHeight, 16);
  l.viewportWidth = std::max(l.width - legendPanelWidth(scene, l.width), 16);
  return l;
}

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

// What a picture is: the scene's own (its evaluation mode at full resolution) or, while the camera moves,
// the cheap picture of the state's MotionLod.
enum class Quality { Scene, Interpolated, Half };

// The moving picture of `lod` for a scene evaluated in `mode` (an interpolated scene is its own cheap picture).
Quality movingQuality(MotionLod lod, Evaluation mode) {
  return lod == MotionLod::Interpolated ? (mode == Evaluation::Exact ? Quality::Interpolated : Quality::Scene)
         : lod == MotionLod::Half       ? Quality::Half
                                        : Quality::Scene;
}

// The status line's words for a picture of quality `q` of a scene evaluated in `mode`.
std::string showingText(Quality q, bool moving, Evaluation mode) {
  const char* own = mode == Evaluation::Exact ? "exact" : "interpolated";
  const std::string what = q == Quality::Interpolated ? std::string("interpolated")
                           : q == Quality::Half       ? std::string(own) + " at half resolution"
                                                      : std::string(own);
  return moving ? "moving: " + what : what;
}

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

bool sameView(const CameraView& a, const CameraView& b) {
  return a.clipFromWorld == b.clipFromWorld && a.eye == b.eye && a.width == b.width && a.height == b.height;
}

// Renders what the state shows: the viewport with the state's camera and crawl time. In compare mode the
// original surface fills the left half and the edited one the right half, both with the edited scene's
// uniform block (the same lenses, ramps and ranges).
class PictureRenderer {
 public:
  // Both renderers keep the values of the last camera (GlRenderer::setValueCache): crawling lenses and
  // panel changes other than the camera re-shade from them instead of evaluating every pixel again.
  explicit PictureRenderer(const ViewerState& state) : state_(state) {
    renderer_.setValueCache(true);
    renderer_.setScene(state.prepared);
  }

  // After the prepared scene changed (an edit): upload it again.
  void reload() {
    renderer_.setScene(state_.prepared);
    if (halfRenderer_) halfRenderer_->setScene(state_.prepared);
  }
  // Compare mode on (with the original's prepared scene) or off (null).
  void setOriginal(const PreparedScene* original) {
    if (original && !originalRenderer_) {
      originalRenderer_.emplace();
      originalRenderer_->setValueCache(true);
    }
    if (original) originalRenderer_->setScene(*original);
    comparing_ = original != nullptr;
  }
  bool comparing() const { return comparing_; }

  // Where the edited surface's viewport lies inside the picture.
  int editedLeft(const PictureLayout& l) const { return comparing_ ? l.viewportWidth / 2 : 0; }
  int editedWidth(const PictureLayout& l) const { return l.viewportWidth - editedLeft(l); }
  CameraView cameraView(int width, int height) const {
    CameraSpec spec = state_.cameraSpec();
    // Each half of compare mode shows what the whole viewport showed: twice the horizontal field of view
    // of a half-width picture (automatic cameras fit the surface to any aspect by themselves).
    if (comparing_ && !spec.autoFrame)
      spec.fov = 2.0 * glm::degrees(std::atan(2.0 * std::tan(0.5 * glm::radians(spec.fov))));
    return makeCameraView(spec, centre(), state_.prepared.radius, width, height);
  }

  // The edited surface's viewport: its camera and uniform block (what the picker shades too).
  CameraView view(const PictureLayout& l) const { return cameraView(editedWidth(l), l.height); }
  shared::UniformBlock block(const PictureLayout& l) const {
    return makeUniformBlock(state_.prepared, editedWidth(l), l.height, state_.seconds);
  }

  // The picture in quality `q`: the legend panel is the same in every quality (the scene's ranges).
  Image picture(const PictureLayout& l, Quality q) {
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

  glm::dvec3 centre() const { return 0.5 * (state_.prepared.boundsMin + state_.prepared.boundsMax); }

 private:
  // One viewport (width x height) of `r` with the state's camera, lenses and ramps, in quality `q`.
  Image viewport(GlRenderer& r, int width, int height, Quality q) const {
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

  // What the legend panel shows: its size, the ramps (ranges included), the layout and the names.
  std::string legendKey(const PictureLayout& l) const {
    const PreparedScene& p = state_.prepared;
    std::string k = std::to_string(l.width) + "x" + std::to_string(l.height) + "/" + std::to_string(l.viewportWidth);
    k.append(reinterpret_cast<const char*>(p.ramps.data()), p.ramps.size() * sizeof(shared::RampParams));
    for (const auto& row : p.scene.cells)
      for (int c : row) k += "," + std::to_string(c);
    k += "/" + std::to_string(p.scene.backgroundAttribute);
    for (const AttributeSpec& a : p.scene.attributes) k += "/" + a.name + ":" + a.ramp;
    return k;
  }

  const ViewerState& state_;
  GlRenderer renderer_;
  std::optional<GlRenderer> halfRenderer_;  // half-resolution moving frames (no value cache), made when needed
  std::optional<GlRenderer> originalRenderer_;
  bool comparing_ = false;
  Font font_;
  Image legend_;
  std::string legendKey_;
};

// The camera the mouse and the scripted orbit move: from the first move on the state's own, starting
// where the scene's camera is.
void takeCamera(ViewerState& st, const PictureLayout& l, const PictureRenderer& pictures) {
  if (st.cameraMoved) return;
  st.camera =
      OrbitCamera::fromSpec(st.prepared.scene.camera, pictures.centre(), st.prepared.radius, l.viewportWidth, l.height);
  st.cameraMoved = true;
}

// Mouse input over the picture: left drag orbits, right or shift-left drag pans, the wheel zooms and a
// left click without drag picks. Returns the picture pixel to pick, if any.
std::optional<std::pair<int, int>> handleMouse(ViewerState& st, const PictureLayout& l, const PictureRenderer& pictures,
                                               double pixelScale) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return std::nullopt;
  auto startMoving = [&] { takeCamera(st, l, pictures); };
  const double dx = io.MouseDelta.x * pixelScale, dy = io.MouseDelta.y * pixelScale;
  const bool moved = dx != 0.0 || dy != 0.0;
  if (moved && (io.MouseDown[1] || (io.MouseDown[0] && io.KeyShift))) {
    startMoving();
    st.camera.pan(dx, dy, l.height);
    st.dirty = true;
  } else if (moved && io.MouseDown[0] && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    startMoving();
    st.camera.orbit(dx, dy);
    st.dirty = true;
  }
  if (io.MouseWheel != 0.0f) {
    startMoving();
    st.camera.zoom(io.MouseWheel);
    st.dirty = true;
  }
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 9.0f) {
    const int x = static_cast<int>(std::floor(io.MousePos.x * pixelScale)) - kSidebarWidth;
    const int y = static_cast<int>(std::floor(io.MousePos.y * pixelScale));
    if (x >= 0 && y >= 0 && x < l.width && y < l.height) return std::make_pair(x, y);
  }
  return std::nullopt;
}

// Keys (while the panel does not take the keyboard): the arrow keys orbit by 5 degrees, Page Up / Page Down
// zoom in and out by one wheel step; held keys repeat.
void handleKeys(ViewerState& st, const PictureLayout& l, const PictureRenderer& pictures) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard) return;
  constexpr double kStepPixels = 12.5;  // OrbitCamera turns 0.4 degrees per pixel
  auto pressed = [](ImGuiKey_ key) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), true); };
  const double dx =
      (pressed(ImGuiKey_RightArrow) ? kStepPixels : 0.0) - (pressed(ImGuiKey_LeftArrow) ? kStepPixels : 0.0);
  const double dy = (pressed(ImGuiKey_UpArrow) ? kStepPixels : 0.0) - (pressed(ImGuiKey_DownArrow) ? kStepPixels : 0.0);
  const double zoom = (pressed(ImGuiKey_PageUp) ? 1.0 : 0.0) - (pressed(ImGuiKey_PageDown) ? 1.0 : 0.0);
  if (dx == 0.0 && dy == 0.0 && zoom == 0.0) return;
  takeCamera(st, l, pictures);
  st.camera.orbit(dx, dy);
  st.camera.zoom(zoom);
  st.dirty = true;
}

// The view as a scene file of the picture's size: `render FILE` draws the same picture. Throws InputError.
void writeViewScene(const ViewerState& st, const PictureLayout& l, const std::string& path) {
  const std::string text = sceneToJson(st.currentScene(l.width, l.height), path);
  writeStreamAtomically(path, [&](std::ostream& out) { out << text; });
}

// The panel's buttons: failures become the panel's message.
void saveScene(ViewerState& st, const PictureLayout& l) {
  try {
    writeViewScene(st, l, st.scenePath);
    st.message = "saved " + st.scenePath;
  } catch (const std::exception& e) {
    st.message = e.what();
  }
}

// The pick list as the CSV `pick --format csv` prints. Throws InputError.
void writePickList(const ViewerState& st, const std::string& path) {
  const std::string text = pickListCsv(st.prepared.scene, st.picks);
  writeStreamAtomically(path, [&](std::ostream& out) { out << text; });
}

void exportPicks(ViewerState& st) {
  try {
    writePickList(st, st.picksPath);
    st.message = "saved " + std::to_string(st.picks.size()) + " picks to " + st.picksPath;
  } catch (const std::exception& e) {
    st.message = e.what();
  }
}

// The record under the mouse while it rests over the picture (no button down), as a tooltip.
// pictureLeft: the window x of the edited picture's left edge.
void hoverPick(ViewerState& st, const PictureLayout& l, const Picker& picker, const PictureRenderer& pictures,
               int pictureLeft, double pixelScale) {
  const ImGuiIO& io = ImGui::GetIO();
  const int x = static_cast<int>(std::floor(io.MousePos.x * pixelScale)) - pictureLeft;
  const int y = static_cast<int>(std::floor(io.MousePos.y * pixelScale));
  if (io.WantCaptureMouse || io.MouseDown[0] || io.MouseDown[1] || x < 0 || y < 0 || x >= l.width || y >= l.height) {
    st.hover.reset();
    return;
  }
  if (!st.hover || st.hover->x != x || st.hover->y != y || st.dirty)
    st.hover = pickRecord(picker, st.prepared, st.input.model, pictures.view(l), pictures.block(l), x, y);
  if (!st.hover->hit) return;
  const PixelHit& h = *st.hover->hit;
  ImGui::BeginTooltip();
  ImGui::Text("face %d  u %.6g  v %.6g%s", h.location.face, h.location.u, h.location.v,
              h.refined ? "" : "  (not refined)");
  if (!st.hover->attribute.empty() && h.shown) ImGui::Text("%s = %.6g", st.hover->attribute.c_str(), *h.shown);
  ImGui::Text("K %.6g  H %.6g", st.hover->attributes.K, st.hover->attributes.H);
  ImGui::EndTooltip();
}

void savePng(ViewerState& st, const Image& picture) {
  try {
    writePngFile(st.pngPath, picture);
    st.message = "saved " + st.pngPath;
  } catch (const std::exception& e) {
    st.message = e.what();
  }
}

// --pick X,Y must be a pixel of the first picture.
void checkPickPixels(const ViewerOptions& o, const ViewerState& st, WindowContext& window) {
  int fw = 0, fh = 0;
  window.framebufferSize(fw, fh);
  const PictureLayout l = layoutPicture(st.prepared.scene, fw, fh);
  for (const auto& [x, y] : o.picks)
    if (x < 0 || y < 0 || x >= l.width || y >= l.height)
      throw InputError(o.input, 0,
                       "--pick " + std::to_string(x) + "," + std::to_string(y) + " is not a pixel of the " +
                           std::to_string(l.width) + " x " + std::to_string(l.height) + " picture");
}

// Evaluates the pick under pixel (x, y) of the picture (the picker of `pick`) into the state's pick window
// and the pick list.
void answerPick(ViewerState& st, const Picker& picker, const PictureRenderer& pictures, const PictureLayout& l,
                std::pair<int, int> pixel) {
  const auto [x, y] = pixel;
  if (x >= l.width || y >= l.height) return;
  st.pick = pickRecord(picker, st.prepared, st.input.model, pictures.view(l), pictures.block(l), x, y);
  st.picks.push_back(*st.pick);
  // Also on stdout, for copying and for tests: the line `pick` prints for this pixel of the picture.
  std::cout << pickJson(*st.pick).dump() << std::endl;
}

// Where the pick was: a ring around the pixel.
// pictureLeft: the window x of the picture's left edge (the sidebar, and compare mode's original half).
void drawPickMarker(const PickRecord& pick, int pictureLeft, double pixelScale) {
  const float scale = static_cast<float>(pixelScale);
  const ImVec2 at((static_cast<float>(pictureLeft + pick.x) + 0.5f) / scale,
                  (static_cast<float>(pick.y) + 0.5f) / scale);
  ImGui::GetForegroundDrawList()->AddCircle(at, 6.0f, IM_COL32(0, 0, 0, 255), 16, 2.0f);
  ImGui::GetForegroundDrawList()->AddCircle(at, 8.0f, IM_COL32(255, 255, 255, 255), 16, 1.5f);
}

}  // namespace

void runViewer(const ViewerOptions& o) {
  LoadOptions load;
  load.scheme = parseScheme(o.scheme);
  LoadedScene loaded = loadSceneOrSurface(o.input, load);
  WarningsOnSuccess warnings;
  warnings.add(loaded.model);
  std::optional<WindowContext> window;
  try {
    window.emplace(o.width, o.height, "attrblocks view " + o.input);
  } catch (const WindowError& e) {
    throw InputError(o.input, 0, std::string(e.what()) + "; the viewer needs an X display (try xvfb-run -a)");
  }
  ViewerState st(std::move(loaded));
  ImGuiSession ui(*window);
  PictureRenderer pictures(st);
  EditSession session(st.input.model);
  if (!session.hasNurbs() && st.prepared.scene.surfaces.size() == 1 &&
      isPolygonMeshExtension(std::filesystem::path(surfacePath(st.prepared.scene, 0)).extension().string()))
    session.cage = readControlMesh(surfacePath(st.prepared.scene, 0));
  // An automatic camera frames the surface's bounds; once the surface is edited the view is pinned where
  // it is, so that a saved scene shows what the viewer showed (render would frame the edited bounds).
  auto pinCamera = [&](const PictureLayout& l) {
    if (st.cameraMoved || !st.prepared.scene.camera.autoFrame) return;
    st.camera = OrbitCamera::fromSpec(st.prepared.scene.camera, pictures.centre(), st.prepared.radius, l.viewportWidth,
                                      l.height);
    st.cameraMoved = true;
  };
  {
    int fw = 0, fh = 0;
    window->framebufferSize(fw, fh);
    const PictureLayout l = layoutPicture(st.prepared.scene, fw, fh);
    applyCommandLineEditing(session, st, o, pictures.cameraView(l.viewportWidth, l.height), o.input);
    if (session.version() > 0) pinCamera(l);
  }
  std::optional<PreparedScene> original;  // compare mode's left half, prepared when first asked for
  int uploaded = 0;                       // the renderer holds the scene as loaded; command-line edits changed it since
  // The same picker as `pick` (no GL read-back); built again after each edit.
  std::optional<Picker> picker;
  picker.emplace(st.prepared, st.input.model);
  std::vector<std::pair<int, int>> pickRequests = o.picks;
  checkPickPixels(o, st, *window);
  Image picture;
  PictureLayout shown;
  auto last = std::chrono::steady_clock::now();
  st.crawling = o.crawl;
  st.motionLod = o.motionLod == "half"  ? MotionLod::Half
                 : o.motionLod == "off" ? MotionLod::Off
                                        : MotionLod::Interpolated;
  // Level of detail: the camera of the picture shown and its quality, and when the camera last changed;
  // a cheap picture is refined once the camera has been still for kSettleMs (and no drag is going on).
  constexpr double kSettleMs = 200.0;
  std::optional<CameraView> shownView;
  Quality shownQuality = Quality::Scene;
  std::optional<std::chrono::steady_clock::time_point> lastMove;
  bool dragHeld = false;  // a mouse button held over the picture (last frame)
  // -v: the frames that drew a moving picture, apart.
  double movingMsTotal = 0.0, movingPictureMsTotal = 0.0, movingCpuMs = 0.0;
  long movingFrames = 0;
  // The -v summary leaves the first frame out: llvmpipe compiles the fragment program there (seconds of CPU
  // for exact mode), which is start-up, not what a frame costs.
  double cpu0 = processCpuMs();
  double frameMsTotal = 0.0, pictureMsTotal = 0.0, firstFrameMs = 0.0, firstFrameCpuMs = 0.0;
  long framesShown = 0, picturesTimed = 0;
  for (int frame = 1; !window->shouldClose(); ++frame, ++framesShown) {
    if (frame == 2) {
      firstFrameMs = frameMsTotal;
      firstFrameCpuMs = processCpuMs() - cpu0;
      cpu0 = processCpuMs();
      frameMsTotal = pictureMsTotal = 0.0;
      framesShown = picturesTimed = 0;
    }
    double pictureMs = 0.0;
    const bool screenshot = !o.screenshot.empty();
    const bool scriptedOrbit = o.orbit != 0.0 && frame <= o.frames;
    // Idle: wait for events, or until a cheap picture is due for refinement (a held drag waits for the
    // release, an event).
    const bool refinePending = shownQuality != Quality::Scene && lastMove;
    double timeout = 0.25;
    if (refinePending && !dragHeld) timeout = std::min(timeout, 1e-3 * (kSettleMs - msSince(*lastMove)));
    const bool animating = st.crawling || st.dirty || scriptedOrbit;
    window->pollEvents(!animating && (!screenshot || refinePending) && timeout > 1e-3, timeout);
    const auto now = std::chrono::steady_clock::now();
    const double frameCpu0 = processCpuMs();
    if (st.crawling) {
      st.seconds += std::chrono::duration<double>(now - last).count();
      st.dirty = true;
    }
    last = now;
    int fw = 0, fh = 0;
    window->framebufferSize(fw, fh);
    const PictureLayout l = layoutPicture(st.prepared.scene, fw, fh);
    ui.newFrame();
    if (scriptedOrbit) {
      takeCamera(st, l, pictures);
      st.camera.azimuth += o.orbit;
      st.dirty = true;
      lastMove = now;
    }
    const CameraView editView = pictures.cameraView(pictures.editedWidth(l), l.height);
    const double scale = window->pixelScale();
    if (!handleEditInput(session, st, editView, kSidebarWidth + pictures.editedLeft(l), scale))
      if (auto click = handleMouse(st, l, pictures, scale)) {
        // In compare mode only the edited (right) half picks.
        if (click->first >= pictures.editedLeft(l))
          pickRequests.push_back({click->first - pictures.editedLeft(l), click->second});
      }
    handleKeys(st, l, pictures);
    hoverPick(st, l, *picker, pictures, kSidebarWidth + pictures.editedLeft(l), scale);
    // The camera moves while it differs from the shown picture's, for kSettleMs after that, and while a
    // drag goes on; the status line says what this frame shows.
    if (shownView && !sameView(*shownView, pictures.view(l))) lastMove = now;
    // A held button keeps a cheap picture (the drag may go on) but does not turn an exact one cheap.
    const ImGuiIO& io = ImGui::GetIO();
    dragHeld = !io.WantCaptureMouse && (io.MouseDown[0] || io.MouseDown[1]);
    const bool moving = lastMove && (msSince(*lastMove) < kSettleMs || (dragHeld && shownQuality != Quality::Scene));
    const Quality quality = moving ? movingQuality(st.motionLod, st.prepared.scene.evaluation) : Quality::Scene;
    st.showing = showingText(quality, moving, st.prepared.scene.evaluation);
    const PanelRequests requests = drawPanels(st, kSidebarWidth, fh);
    drawEditPanel(session, st, static_cast<float>(kSidebarWidth + l.viewportWidth - 8) / static_cast<float>(scale),
                  8.0f);
    if (session.compare != pictures.comparing()) {
      if (session.compare && !original) {
        original = prepareScene(st.prepared.scene, session.original, st.input.prepareOptions());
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
    drawPickPanel(st, static_cast<float>(kSidebarWidth + 8) / static_cast<float>(window->pixelScale()),
                  static_cast<float>(fh - 8) / static_cast<float>(window->pixelScale()));
    if (requests.resetCamera) {
      st.cameraMoved = false;
      st.dirty = true;
    }
    if (st.dirty || quality != shownQuality || l.width != shown.width || l.height != shown.height ||
        l.viewportWidth != shown.viewportWidth) {
      const auto t0 = std::chrono::steady_clock::now();
      picture = pictures.picture(l, quality);
      pictureMs = msSince(t0);
      st.pictureMs = smoothed(st.pictureMs, pictureMs, st.picturesRendered++);
      ++picturesTimed;
      shown = l;
      shownView = pictures.view(l);
      shownQuality = quality;
      st.dirty = false;
    }
    for (const std::pair<int, int>& pixel : pickRequests) answerPick(st, *picker, pictures, l, pixel);
    pickRequests.clear();
    if (requests.saveScene) saveScene(st, l);
    if (requests.savePng) savePng(st, picture);
    if (requests.exportPicks) exportPicks(st);
    window->drawImage(picture, kSidebarWidth);
    drawEditOverlay(session, editView, kSidebarWidth + pictures.editedLeft(l), scale);
    if (st.pick) drawPickMarker(*st.pick, kSidebarWidth + pictures.editedLeft(l), window->pixelScale());
    ui.render();
    // --settle: the screenshot once the camera rests and the picture is the scene's own.
    const bool settled = !o.settle || (!moving && shownQuality == Quality::Scene);
    if (screenshot && frame >= o.frames && settled) {
      writePngFile(o.screenshot, window->readFramebuffer());
      frameMsTotal += msSince(now);
      pictureMsTotal += pictureMs;
      ++framesShown;
      break;
    }
    window->swapBuffers();
    // After the wait for events: what one frame costs while the lenses crawl.
    st.frameMs = smoothed(st.frameMs, msSince(now), frame - 1);
    frameMsTotal += msSince(now);
    pictureMsTotal += pictureMs;
    if (moving && pictureMs > 0.0 && frame > 1) {
      movingMsTotal += msSince(now);
      movingPictureMsTotal += pictureMs;
      movingCpuMs += processCpuMs() - frameCpu0;
      ++movingFrames;
    }
  }
  if (o.verbose && framesShown > 0 && picturesTimed > 0)
    std::cerr << "view: " << framesShown << " frames after the first at " << shown.width << " x " << shown.height
              << " (viewport " << shown.viewportWidth << " x " << shown.height << "), mean frame "
              << frameMsTotal / static_cast<double>(framesShown) << " ms, mean picture "
              << pictureMsTotal / static_cast<double>(picturesTimed) << " ms (" << picturesTimed
              << " pictures), process CPU " << (processCpuMs() - cpu0) / static_cast<double>(framesShown)
              << " ms per frame; first frame (shader compilation) " << firstFrameMs << " ms, CPU " << firstFrameCpuMs
              << " ms\n";
  if (o.verbose && movingFrames > 0)
    std::cerr << "view: " << movingFrames << " moving frames (--motion-lod " << motionLodName(st.motionLod)
              << "), mean frame " << movingMsTotal / static_cast<double>(movingFrames) << " ms ("
              << 1e3 * static_cast<double>(movingFrames) / movingMsTotal << " fps), mean picture "
              << movingPictureMsTotal / static_cast<double>(movingFrames) << " ms, process CPU "
              << movingCpuMs / static_cast<double>(movingFrames) << " ms per frame\n";
  // The buttons' actions on exit, for scripts; failures are errors here, not panel messages.
  if (!o.saveObj.empty()) session.saveObj(st, o.saveObj);
  if (!o.saveScene.empty()) writeViewScene(st, shown, o.saveScene);
  if (!o.savePng.empty()) writePngFile(o.savePng, picture);
  if (!o.savePicks.empty()) writePickList(st, o.savePicks);
}

}  // namespace ab
