#pragma once
// EditSession: the viewer's editing state apart from any UI code: which NURBS face is edited and its undo
// history (geometry/nurbs/nurbs_edit.h, whole-surface values, so undo is bitwise), the selected control points,
// the compare / freeze / net toggles, the model as loaded (for compare mode) and, for subdivision input,
// the control mesh (cage) to draw. Every change of the surface goes through here and updates the viewer's
// model and prepared scene, timing the update.
#include "app/viewer/viewer_state.h"
#include "geometry/nurbs/nurbs_edit.h"
#include "geometry/subdiv/subdiv_surface.h"

#include <glm/vec2.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ab {

using ControlIndex = std::pair<int, int>;  // (i along u, j along v)

class EditSession {
 public:
  // Histories for the model's plain NURBS faces; the first of them is edited.
  explicit EditSession(const SurfaceModel& model);

  bool hasNurbs() const { return face_ >= 0; }
  int face() const { return face_; }
  // Faces that can be edited (plain NURBS), in model order.
  const std::vector<int>& editableFaces() const { return editable_; }
  void setFace(int face);  // clears the selection; ignored for faces that are not editable
  // The edited face's current surface, or null when nothing is editable.
  const NurbsSurface* surface() const;
  const EditHistory* history() const;

  // Applies `edit` to the current face and updates `st`; an invalid edit leaves everything as it was and
  // returns what is wrong (st.message then names the edit too).
  std::optional<std::string> apply(ViewerState& st, const SurfaceEdit& edit);
  // A drag moves the selection by a total delta from where it started, as one history entry. It
  // remembers the grabbed point and the mouse position (picture pixels) where it began.
  void beginDrag(ControlIndex grabbed, const glm::dvec2& mouse);
  void dragTo(ViewerState& st, const glm::dvec3& totalDelta);
  void endDrag() { dragOrigin_.reset(); }
  bool dragging() const { return dragOrigin_.has_value(); }
  const NurbsSurface& dragOrigin() const { return *dragOrigin_; }
  ControlIndex grabbed() const { return grabbed_; }
  const glm::dvec2& dragMouse() const { return dragMouse_; }
  // Control point edits keep the tessellation grid (so unchanged parts stay pixel-identical); this plans
  // a new one for the current shape.
  void retessellate(ViewerState& st);
  bool undo(ViewerState& st);
  bool redo(ViewerState& st);

  // Freezing makes every range manual at its current value (so saved scenes keep it too); unfreezing
  // restores the manual flags as they were.
  void setFrozen(ViewerState& st, bool frozen);
  bool frozen() const { return frozen_; }

  // Writes the viewer's model (every face must be a NURBS) as OBJ free-form and makes the scene name that
  // file, so "save scene" afterwards saves a view of the edited surface; throws InputError.
  void saveObj(ViewerState& st, const std::string& path) const;
  // Counts the changes of the model: the app uploads the prepared scene again when it moves.
  int version() const { return version_; }

  std::vector<ControlIndex> selection;
  bool showNet = true;
  bool panelCollapsed = false;  // the Edit window starts as its title bar only (CAD input)
  bool compare = false;
  std::string objPath = "edited.obj";
  std::optional<ControlMesh> cage;  // subdivision input: the control mesh, drawn as the cage
  SurfaceModel original;            // as loaded: the left half of compare mode
  double lastUpdateMs = 0.0;        // the last edit's model + prepared-scene update

 private:
  void sync(ViewerState& st, bool newGrid = false);

  std::vector<int> editable_;
  std::vector<std::optional<EditHistory>> histories_;  // per model face
  int face_ = -1;
  int version_ = 0;
  std::optional<NurbsSurface> dragOrigin_;
  bool dragPushed_ = false;
  ControlIndex grabbed_{0, 0};
  glm::dvec2 dragMouse_{0.0};
  bool frozen_ = false;
  std::vector<std::optional<ResolvedRange>> manualBeforeFreeze_;  // each display's manual range before freezing
};

// The Greville abscissa of control point i (mean of knots i+1 .. i+p), clamped into the domain: where the
// point pulls hardest, used for the surface normal of normal-constrained drags.
double grevilleAbscissa(const std::vector<double>& knots, int degree, int i);

}  // namespace ab
