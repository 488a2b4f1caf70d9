#pragma once
// Edits of a NurbsSurface as free functions on values: each returns a new surface and leaves its input
// alone, so an undo stack is a list of values and undo restores the surface bit for bit. Control point
// edits (move, weight) change the shape; knot insertion (Boehm, Piegl & Tiller A5.3 on every row or
// column) and removal (A5.8, only where the shape stays within a tolerance) change the basis, not the
// shape; moving a knot and re-spacing a knot vector keep the control net and change the
// parameterization (and with it the shape). `SurfaceEdit` names one edit as a value for scripts (the
// `edit` command) and the viewer. Invalid requests throw GeometryError saying what is wrong.
#include "base/input_error.h"
#include "geometry/nurbs/nurbs_surface.h"

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace ab {

// The surface's NURBS when it is that NURBS in the NURBS's own parameters (no half-angle maps, no offset), else
// null: what can be edited and written as OBJ free-form without changing any (u,v).
inline const NurbsSurface* plainNurbs(const Surface& surface) {
  const std::optional<NurbsData> d = surface.nurbsData();
  return d && d->mapBreaksU.empty() && d->mapBreaksV.empty() && d->offset == 0.0 ? d->surface : nullptr;
}

enum class ParamDirection { U, V };
enum class KnotSpacing { Uniform, ClampedUniform, ChordLength };

// Control point (i, j) moved by `delta` (i along u, j along v; the weight stays).
NurbsSurface withControlPointsMoved(const NurbsSurface& s, const std::vector<std::pair<int, int>>& indices,
                                    const glm::dvec3& delta);
// Control point (i, j) placed at `point` (Cartesian; the weight stays).
NurbsSurface withControlPoint(const NurbsSurface& s, int i, int j, const glm::dvec3& point);
// Weight of control point (i, j) set to w > 0 (the Cartesian point stays where it is).
NurbsSurface withWeight(const NurbsSurface& s, int i, int j, double weight);

// `value` inserted `times` times into the knots of `dir` (strictly inside the domain; the resulting
// multiplicity must not exceed the degree). The surface is unchanged up to rounding.
NurbsSurface withKnotInserted(const NurbsSurface& s, ParamDirection dir, double value, int times = 1);
// One copy of the interior knot `value` removed, when the surface moves by at most `tolerance` (a
// distance in model units, Piegl & Tiller's bound for rational nets); nullopt when it cannot be removed.
std::optional<NurbsSurface> withKnotRemoved(const NurbsSurface& s, ParamDirection dir, double value, double tolerance);
// All copies of the interior knot `from` moved to `to`, which must lie strictly between the neighbouring
// distinct knots (the order and the multiplicities stay). The control net stays; the shape changes.
NurbsSurface withKnotMoved(const NurbsSurface& s, ParamDirection dir, double from, double to);
// The knots of `dir` replaced by uniform (unclamped), clamped uniform or chord-length (clamped, knots
// averaged from the control net's mean chord lengths, Piegl & Tiller eq. 9.8) knots over the same domain.
NurbsSurface withKnotSpacing(const NurbsSurface& s, ParamDirection dir, KnotSpacing spacing);
// Degree in `dir` raised by `times` (Bezier decomposition, elevation of each segment, knot removal of the
// added copies): the shape stays, every distinct knot gains `times` in multiplicity.
NurbsSurface withDegreeElevated(const NurbsSurface& s, ParamDirection dir, int times = 1);

// Distinct knot values with their multiplicities, in order (the whole vector, ends included).
struct KnotMultiplicity {
  double value;
  int multiplicity;
};
std::vector<KnotMultiplicity> knotMultiplicities(const std::vector<double>& knots);

// One edit as a value. Moves carry one or more (i, j) indices (a row, a column, a selection).
struct MovePointsEdit {
  std::vector<std::pair<int, int>> indices;
  glm::dvec3 delta{0.0};
};
struct SetWeightEdit {
  int i = 0, j = 0;
  double weight = 1.0;
};
struct InsertKnotEdit {
  ParamDirection dir = ParamDirection::U;
  double value = 0.0;
};
struct RemoveKnotEdit {
  ParamDirection dir = ParamDirection::U;
  double value = 0.0;
  double tolerance = 1e-9;
};
struct MoveKnotEdit {
  ParamDirection dir = ParamDirection::U;
  double from = 0.0, to = 0.0;
};
struct KnotSpacingEdit {
  ParamDirection dir = ParamDirection::U;
  KnotSpacing spacing = KnotSpacing::ClampedUniform;
};
struct ElevateDegreeEdit {
  ParamDirection dir = ParamDirection::U;
};
using SurfaceEdit = std::variant<MovePointsEdit, SetWeightEdit, InsertKnotEdit, RemoveKnotEdit, MoveKnotEdit,
                                 KnotSpacingEdit, ElevateDegreeEdit>;

// The surface after `edit`; throws GeometryError (also when a knot cannot be removed).
NurbsSurface applyEdit(const NurbsSurface& s, const SurfaceEdit& edit);
// Short text for menus and logs, e.g. "move (0,0) by (0, 0, 0.5)".
std::string describeEdit(const SurfaceEdit& edit);

// Undo/redo over whole-surface states. Each state is a value, so undo gives back the very bits.
class EditHistory {
 public:
  explicit EditHistory(NurbsSurface original) : states_{std::move(original)} {}
  const NurbsSurface& current() const { return states_[at_]; }
  const NurbsSurface& original() const { return states_.front(); }
  // Applies the edit to current() (throws like applyEdit, leaving the history as it was).
  void apply(const SurfaceEdit& edit) { push(applyEdit(current(), edit)); }
  // Makes `s` the current state and drops what could have been redone.
  void push(NurbsSurface s);
  bool canUndo() const { return at_ > 0; }
  bool canRedo() const { return at_ + 1 < states_.size(); }
  bool undo();
  bool redo();

 private:
  std::vector<NurbsSurface> states_;
  size_t at_ = 0;
};

}  // namespace ab
