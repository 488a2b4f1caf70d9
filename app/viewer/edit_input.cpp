#include "app/viewer/edit_input.h"

#include "app/viewer/edit_overlay.h"
#include "base/input_error.h"

#include <imgui.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace ab {
namespace {

constexpr double kGrabRadius = 10.0;  // picture pixels

DragConstraint heldConstraint() {
  if (ImGui::IsKeyDown('X')) return DragConstraint::AxisX;
  if (ImGui::IsKeyDown('Y')) return DragConstraint::AxisY;
  if (ImGui::IsKeyDown('Z')) return DragConstraint::AxisZ;
  if (ImGui::IsKeyDown('N')) return DragConstraint::Normal;
  return DragConstraint::ViewPlane;
}

}  // namespace

glm::dvec3 dragDelta(const NurbsSurface& s, ControlIndex grabbed, const CameraView& view, const glm::dvec2& pixelDelta,
                     DragConstraint constraint) {
  const glm::dvec3 p = s.point(grabbed.first, grabbed.second);
  switch (constraint) {
    case DragConstraint::AxisX:
      return directionDelta(view, p, {1, 0, 0}, pixelDelta);
    case DragConstraint::AxisY:
      return directionDelta(view, p, {0, 1, 0}, pixelDelta);
    case DragConstraint::AxisZ:
      return directionDelta(view, p, {0, 0, 1}, pixelDelta);
    case DragConstraint::Normal: {
      const double u = grevilleAbscissa(s.knotsU(), s.degreeU(), grabbed.first);
      const double v = grevilleAbscissa(s.knotsV(), s.degreeV(), grabbed.second);
      const SurfaceSample x = s.evaluate(u, v);
      return directionDelta(view, p, glm::cross(x.su, x.sv), pixelDelta);
    }
    case DragConstraint::ViewPlane:
      break;
  }
  return viewPlaneDelta(view, p, pixelDelta);
}

bool handleEditInput(EditSession& session, ViewerState& st, const CameraView& view, double pictureLeft,
                     double pixelScale) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureKeyboard && io.KeyCtrl) {
    if (ImGui::IsKeyPressed('Z', false)) (io.KeyShift ? session.redo(st) : session.undo(st));
    if (ImGui::IsKeyPressed('Y', false)) session.redo(st);
  }
  if (!session.hasNurbs() || !session.showNet) return false;
  const glm::dvec2 mouse(io.MousePos.x * pixelScale - pictureLeft, io.MousePos.y * pixelScale);
  if (session.dragging()) {
    if (!io.MouseDown[0]) {
      session.endDrag();
      return true;
    }
    if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
      // Measured on the surface as the drag found it, so the point follows the cursor without drift.
      session.dragTo(
          st, dragDelta(session.dragOrigin(), session.grabbed(), view, mouse - session.dragMouse(), heldConstraint()));
    }
    return true;
  }
  if (io.WantCaptureMouse || !ImGui::IsMouseClicked(ImGuiMouseButton_Left)) return false;
  const auto hit = nearestControlPoint(projectNet(*session.surface(), view), mouse, kGrabRadius);
  if (!hit) return false;
  auto& sel = session.selection;
  const auto it = std::find(sel.begin(), sel.end(), *hit);
  if (io.KeyShift) {
    if (it != sel.end()) {
      sel.erase(it);
      st.dirty = true;
      return true;
    }
    sel.push_back(*hit);
  } else if (it == sel.end()) {
    sel = {*hit};
  }
  session.beginDrag(*hit, mouse);
  st.dirty = true;
  return true;
}

void applyCommandLineEditing(EditSession& session, ViewerState& st, const ViewerOptions& o, const CameraView& view,
                             const std::string& file) {
  const bool editing = !o.edits.empty() || o.drag || !o.select.empty() || o.compare || o.editFace >= 0;
  if (editing && !session.hasNurbs()) throw InputError(file, 0, "editing needs a NURBS face (this model has none)");
  if (o.editFace >= 0) {
    const auto& faces = session.editableFaces();
    if (std::find(faces.begin(), faces.end(), o.editFace) == faces.end())
      throw InputError(file, 0, "--face " + std::to_string(o.editFace) + " is not an editable NURBS face");
    session.setFace(o.editFace);
  }
  if (o.freezeRanges) session.setFrozen(st, true);
  for (const ScriptedEdit& e : o.edits)
    if (auto error = session.apply(st, e.edit)) throw InputError(file, 0, e.text + ": " + *error);
  auto checkIndex = [&](int i, int j, const std::string& what) {
    const NurbsSurface& s = *session.surface();
    if (i < 0 || j < 0 || i >= s.countU() || j >= s.countV())
      throw InputError(file, 0,
                       what + ": control point (" + std::to_string(i) + "," + std::to_string(j) + ") is outside the " +
                           std::to_string(s.countU()) + " x " + std::to_string(s.countV()) + " net");
  };
  if (o.drag) {
    const auto [di, dj, dx, dy] = *o.drag;
    const ControlIndex grabbed{static_cast<int>(di), static_cast<int>(dj)};
    checkIndex(grabbed.first, grabbed.second, "--drag");
    const auto at = projectToPicture(view, session.surface()->point(grabbed.first, grabbed.second));
    if (!at) throw InputError(file, 0, "--drag: the control point is behind the camera");
    session.selection = {grabbed};
    session.beginDrag(grabbed, *at);
    // Four mouse moves, as a hand would make them; the drag stays one undo entry.
    for (int step = 1; step <= 4; ++step)
      session.dragTo(st, dragDelta(session.dragOrigin(), grabbed, view, glm::dvec2(dx, dy) * (step / 4.0),
                                   DragConstraint::ViewPlane));
    session.endDrag();
  }
  if (!o.select.empty()) {
    session.selection.clear();
    for (auto [i, j] : o.select) {
      checkIndex(i, j, "--select");
      session.selection.emplace_back(i, j);
    }
  }
  session.compare = o.compare;
  // A CAD part (B-rep topology: STEP, IGES) is mostly looked at, not edited: one face's control net over the
  // model and an open Edit window only get in the way (issue 30). Editing options open both.
  const SurfaceModel& model = session.original;
  const bool cad = !model.edges.empty() || std::any_of(model.faces.begin(), model.faces.end(),
                                                       [](const ModelFace& f) { return !f.boundary.empty(); });
  // A dense cage (a scanned or sculpted mesh: 69k faces on the Stanford bunny) drawn over the surface covers it
  // and takes most of a frame: shown from the start only up to kCageFacesShown faces; "show cage" draws it.
  constexpr std::size_t kCageFacesShown = 2000;
  const bool denseCage = session.cage && session.cage->faceSizes.size() > kCageFacesShown;
  session.showNet = !o.hideNet && (editing || (!cad && !denseCage));
  session.panelCollapsed = cad && !editing;
}

}  // namespace ab
