#pragma once
// What geometry/analysis/continuity.cpp measures along one line, shared with the B-rep edge lines of
// geometry/analysis/continuity_brep.cpp: a line is a parameter interval t with breaks (where the measures may
// kink) and a function giving both sides of the crossing at t. Internal to the continuity sources.
#include "geometry/analysis/continuity.h"

#include <array>
#include <functional>
#include <vector>

namespace ab::continuity_detail {

// Both sides of the crossing at t, and where each is on its face.
using CrossingAt = std::function<void(double, CrossingSide&, CrossingSide&, SurfaceLocation&, SurfaceLocation&)>;

// One line to measure: its record (identity, flags), the breaks of its parameter interval (the first and
// last are the ends), the denominator floors and `at`.
struct LineSetup {
  ContinuityRecord record;
  std::vector<double> breaks;
  std::array<double, 3> floors{};
  ParamSegment segment{};  // the line in the face's parameter plane, from t = breaks.front() to breaks.back()
  bool straight = true;    // false: a curve in the face's parameter plane (B-rep edges); segment joins its ends
  // Knot lines of trimmed faces: the face whose trimmed region the line is measured in (NaN outside).
  const ModelFace* trimmed = nullptr;
  CrossingAt at;
};

// The record of a shared edge between faces a and b (a's normal as is, b's flipped unless `sameOrientation`).
ContinuityRecord sharedEdgeRecord(int a, int b, bool sameOrientation);

// Whether the two sides' derivatives along the line agree (1e-7 relative) at 9 evenly spaced points of
// [t0, t1]: one parameterization across, so that parametric jumps are defined.
bool alongDerivativesAgree(const CrossingAt& at, double t0, double t1);

// Bounding-box diagonal of a 5 x 5 grid of the face's points.
double faceSize(const ModelFace& face);

// Denominator floors of the relative jumps for a face of size L and parameter extent h across the line.
std::array<double, 3> jumpFloors(double size, double extent);

// The lines of the B-rep edges that two face sides share (SurfaceModel::edges with two or more uses, a seam
// edge's two uses on one face included; degenerate edges left out), for every pair of uses of which one
// face is `wanted`, the lower face first; `bothSides`: each pair a second time from the other face.
std::vector<LineSetup> brepEdgeLines(const SurfaceModel& model, const std::function<bool(int)>& wanted, bool bothSides);

}  // namespace ab::continuity_detail
