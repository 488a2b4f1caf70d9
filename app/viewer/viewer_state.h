#pragma once
// ViewerState: the data of the interactive viewer, apart from any window, GPU or UI code: the model and the
// prepared scene (whose `scene` is the working copy the panels edit, and whose `displays` hold each slot's
// range, resolved or manual: render/attribute_display.h), the camera, crawl time, the last pick, the pick list and the
// file names of the save actions. The panels edit it, the app loop renders it; both meet only here.
#include "app/pick_record.h"
#include "app/scene_model.h"
#include "app/viewer/orbit_camera.h"
#include "render/prepared_scene.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ab {

// What the viewer draws while the camera moves (orbit, pan, zoom, scripted --orbit), before it draws the
// scene's own picture once the camera has been still for a moment (ParaView's level of detail): the
// interpolated mode (per-vertex exact values, interpolated; the default), the scene's mode at half the
// resolution in x and y, scaled up, or nothing cheaper (off: every frame is the scene's own picture).
// Ranges and legends are those of the scene in every case, so nothing but the shading changes on refinement.
enum class MotionLod { Interpolated, Half, Off };

// "interpolated", "half", "off" (the --motion-lod values).
const char* motionLodName(MotionLod lod);

struct ViewerState {
  LoadedScene input;
  PreparedScene prepared;
  OrbitCamera camera;
  bool cameraMoved = false;  // false: the scene's own camera (auto framing follows the window's aspect)
  bool crawling = false;
  double seconds = 0.0;                       // crawl time: phase = scene phase + crawl * seconds
  std::optional<PickRecord> pick;             // the last click
  std::optional<PickRecord> hover;            // under the mouse, from the same picker (a tooltip)
  std::vector<PickRecord> picks;              // the pick list: every pick of the session, in order
  std::string scenePath, pngPath, picksPath;  // targets of "save scene", "save PNG" and "export CSV"
  std::string message;                        // last action's result, shown in the panel
  bool dirty = true;                          // the picture must be rendered again
  // Status line: the loop's time per frame and the picture's share of it (render + read-back + legends),
  // in ms, smoothed over the last frames; how many pictures were rendered.
  double frameMs = 0.0, pictureMs = 0.0;
  long picturesRendered = 0;
  MotionLod motionLod = MotionLod::Interpolated;  // what moving frames draw
  std::string showing = "exact";                  // what the picture is: "moving: interpolated", "exact", ...

  // How the scene's preparation runs: on this thread, or handed to `runLong` (the app runs it on a worker
  // and shows a progress bar of `progress` meanwhile: app/viewer/progress_bar.h). Empty in tests.
  Progress* progress = nullptr;
  std::function<void(const std::function<void()>&)> runLong;

  // Prepares the scene (tessellation, ranges); throws InputError like prepareScene.
  explicit ViewerState(LoadedScene loaded, Progress* progress = nullptr,
                       std::function<void(const std::function<void()>&)> runLong = {});

  // The camera the renderers use now.
  CameraSpec cameraSpec() const;
  // The scene as shown: camera, current phase (crawl time folded in) and image size; what "save scene"
  // writes, so `render` at that size draws the same picture.
  Scene currentScene(int width, int height) const;
  // Prepares the scene again after `input.model` changed (an edit). The camera framing (bounds, radius)
  // stays, so the view does not jump; automatic ranges follow the new values (manual ones stay). With
  // keepGrid the tessellation keeps its grid (valid while the span breaks stay: control point edits).
  void reprepare(bool keepGrid);
  // Runs `work` (a preparation) through runLong, or here when there is none.
  void runLongWork(const std::function<void()>& work);
};

}  // namespace ab
