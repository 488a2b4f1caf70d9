#include "app/viewer/edit_session.h"

#include "base/input_error.h"
#include "geometry/nurbs/nurbs_edit.h"
#include "io/atomic_file.h"
#include "io/obj_freeform.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace ab {

EditSession::EditSession(const SurfaceModel& model) : original(model) {
  histories_.resize(model.faces.size());
  for (size_t f = 0; f < model.faces.size(); ++f) {
    const Surface& s = *model.faces[f].surface;
    const NurbsSurface* n = plainNurbs(s);
    if (!n) continue;  // CAD faces with angle parameters keep them
    histories_[f].emplace(*n);
    editable_.push_back(static_cast<int>(f));
  }
  if (!editable_.empty()) face_ = editable_.front();
}

void EditSession::setFace(int face) {
  if (face < 0 || face >= static_cast<int>(histories_.size()) || !histories_[static_cast<size_t>(face)]) return;
  face_ = face;
  selection.clear();
}

const EditHistory* EditSession::history() const {
  return face_ < 0 ? nullptr : &*histories_[static_cast<size_t>(face_)];
}

const NurbsSurface* EditSession::surface() const { return face_ < 0 ? nullptr : &history()->current(); }

void EditSession::sync(ViewerState& st, bool newGrid) {
  const auto start = std::chrono::steady_clock::now();
  std::shared_ptr<const Surface>& slot = st.input.model.faces[static_cast<size_t>(face_)].surface;
  const NurbsSurface& next = history()->current();
  // The grid stays valid while the span breaks do: point and weight edits (and their undo) keep it, so
  // the triangles, and with them every pixel outside the moved basis functions' support, stay the same.
  const NurbsSurface* before = plainNurbs(*slot);
  const bool sameBreaks =
      before && before->spanBreaksU() == next.spanBreaksU() && before->spanBreaksV() == next.spanBreaksV();
  slot = std::make_shared<NurbsSurface>(next);
  st.reprepare(sameBreaks && !newGrid);
  ++version_;
  lastUpdateMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::optional<std::string> EditSession::apply(ViewerState& st, const SurfaceEdit& edit) {
  if (face_ < 0) return std::string("no NURBS face to edit");
  try {
    histories_[static_cast<size_t>(face_)]->apply(edit);
  } catch (const GeometryError& e) {
    st.message = describeEdit(edit) + ": " + e.what();
    return std::string(e.what());
  }
  // Knot edits change the net's size: keep only selected points that still exist.
  const NurbsSurface& s = *surface();
  std::erase_if(selection, [&](const ControlIndex& c) { return c.first >= s.countU() || c.second >= s.countV(); });
  sync(st);
  st.message = describeEdit(edit);
  return std::nullopt;
}

void EditSession::beginDrag(ControlIndex grabbed, const glm::dvec2& mouse) {
  if (face_ < 0) return;
  dragOrigin_.emplace(history()->current());
  dragPushed_ = false;
  grabbed_ = grabbed;
  dragMouse_ = mouse;
}

void EditSession::dragTo(ViewerState& st, const glm::dvec3& totalDelta) {
  if (face_ < 0 || selection.empty() || !dragOrigin_) return;
  EditHistory& h = *histories_[static_cast<size_t>(face_)];
  if (dragPushed_) h.undo();  // back to where the drag started; the push below replaces the drag's state
  h.push(withControlPointsMoved(*dragOrigin_, selection, totalDelta));
  dragPushed_ = true;
  sync(st);
}

void EditSession::retessellate(ViewerState& st) {
  if (face_ >= 0) sync(st, true);
}

bool EditSession::undo(ViewerState& st) {
  if (face_ < 0 || !histories_[static_cast<size_t>(face_)]->undo()) return false;
  sync(st);
  return true;
}

bool EditSession::redo(ViewerState& st) {
  if (face_ < 0 || !histories_[static_cast<size_t>(face_)]->redo()) return false;
  sync(st);
  return true;
}

void EditSession::setFrozen(ViewerState& st, bool frozen) {
  if (frozen == frozen_) return;
  frozen_ = frozen;
  if (frozen) {
    manualBeforeFreeze_.clear();
    for (AttributeDisplay& d : st.prepared.displays) {
      manualBeforeFreeze_.push_back(d.manual);
      if (!d.manual) d.manual = manualRange(d.resolved.lo, d.resolved.hi);
    }
  } else {
    for (size_t k = 0; k < st.prepared.displays.size() && k < manualBeforeFreeze_.size(); ++k)
      st.prepared.displays[k].manual = manualBeforeFreeze_[k];
  }
  st.dirty = true;
}

void EditSession::saveObj(ViewerState& st, const std::string& path) const {
  try {
    writeStreamAtomically(
        path, [&](std::ostream& out) { writeObjFreeform(out, st.input.model, "edited in attrblocks view"); });
  } catch (const std::invalid_argument& e) {
    throw InputError(path, 0, e.what());
  }
  st.prepared.scene.surfaces = {std::filesystem::absolute(path).string()};
}

double grevilleAbscissa(const std::vector<double>& knots, int degree, int i) {
  double sum = 0.0;
  for (int k = 1; k <= degree; ++k) sum += knots[static_cast<size_t>(i + k)];
  const double lo = knots[static_cast<size_t>(degree)], hi = knots[knots.size() - 1 - static_cast<size_t>(degree)];
  return std::clamp(sum / degree, lo, hi);
}

}  // namespace ab
