// The viewer's mouse, keys and picks (see viewer_input.h). Mouse positions come in screen coordinates and
// are scaled to framebuffer pixels here, so that a pick answers the pixel the picture shows under the mouse.
#include "app/viewer/viewer_input.h"

#include "app/viewer/viewer_panels.h"
#include "base/input_error.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

namespace ab {

void takeCamera(ViewerState& st, const PictureLayout& l, const PictureRenderer& pictures) {
  if (st.cameraMoved) return;
  st.camera =
      OrbitCamera::fromSpec(st.prepared.scene.camera, pictures.centre(), st.prepared.radius, l.viewportWidth, l.height);
  st.cameraMoved = true;
}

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

std::vector<std::string> hoverLines(const PickRecord& record, const Scene& scene) {
  std::vector<std::string> lines;
  if (!record.hit) return lines;
  const PixelHit& h = *record.hit;
  char buf[160];
  std::snprintf(buf, sizeof buf, "face %d  u %.6g  v %.6g%s", h.location.face, h.location.u, h.location.v,
                h.refined ? "" : "  (not refined)");
  lines.emplace_back(buf);
  std::vector<std::string> named;
  for (const AttributeSpec& a : scene.attributes) {
    if (std::find(named.begin(), named.end(), a.name) != named.end()) continue;
    named.push_back(a.name);
    const bool underCursor = a.name == record.attribute;
    std::optional<double> value;
    if (a.highlight != Highlight::None || a.line != LineAttribute::None) {
      if (!underCursor) continue;  // per pixel or on lines only: what this pixel shows
      value = h.shown;
    } else {
      const auto field = std::find_if(record.fields.begin(), record.fields.end(),
                                      [&a](const std::pair<std::string, double>& f) { return f.first == a.name; });
      value = field != record.fields.end() ? field->second : record.attributes.value(a.attribute, a.params);
    }
    if (value && std::isfinite(*value))
      std::snprintf(buf, sizeof buf, "%s %s = %.6g", underCursor ? ">" : " ", a.name.c_str(), *value);
    else
      std::snprintf(buf, sizeof buf, "%s %s: no data", underCursor ? ">" : " ", a.name.c_str());
    lines.emplace_back(buf);
  }
  return lines;
}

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
  ImGui::BeginTooltip();
  for (const std::string& line : hoverLines(*st.hover, st.prepared.scene)) ImGui::TextUnformatted(line.c_str());
  ImGui::EndTooltip();
}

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

void answerPick(ViewerState& st, const Picker& picker, const PictureRenderer& pictures, const PictureLayout& l,
                std::pair<int, int> pixel) {
  const auto [x, y] = pixel;
  if (x >= l.width || y >= l.height) return;
  st.pick = pickRecord(picker, st.prepared, st.input.model, pictures.view(l), pictures.block(l), x, y);
  st.picks.push_back(*st.pick);
  // Also on stdout, for copying and for tests: the line `pick` prints for this pixel of the picture.
  std::cout << pickJson(*st.pick).dump() << std::endl;
}

void drawPickMarker(const PickRecord& pick, int pictureLeft, double pixelScale) {
  const float scale = static_cast<float>(pixelScale);
  const ImVec2 at((static_cast<float>(pictureLeft + pick.x) + 0.5f) / scale,
                  (static_cast<float>(pick.y) + 0.5f) / scale);
  ImGui::GetForegroundDrawList()->AddCircle(at, 6.0f, IM_COL32(0, 0, 0, 255), 16, 2.0f);
  ImGui::GetForegroundDrawList()->AddCircle(at, 8.0f, IM_COL32(255, 255, 255, 255), 16, 1.5f);
}

}  // namespace ab
