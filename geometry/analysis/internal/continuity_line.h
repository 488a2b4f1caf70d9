#pragma once
// What geometry/analysis/continuity.cpp measures along one line, shared with the B-rep edge lines of
// geometry/analysis/continuity_brep.cpp: a line is a parameter interval t with breaks (where the measures may
// kink) and a function giving both sides of the crossing at t. Internal to the continuity sources.
#include "geometry/analysis/continuity.h"

#include <glm/vec3.hpp>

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

// A boundary segment of a face with its 3D samples at t = 0, 1/4, 1/2, 3/4, 1.
struct BoundaryPiece {
  int face;
  ParamSegment seg;
  std::array<glm::dvec3, 5> p;
};

// Two boundary pieces that are one edge: b runs against a (`reversed`) or along it. `exact`: the pieces are
// the same curve point for point at equal (reversed: complementary) piece parameters, known from the
// control mesh; otherwise b's point is found by projection. `splitParameters`: parametric jumps undefined
// (a piece is a sub-face half of an n-gon edge, whose tile layout scales the parameters).
struct EdgeMatch {
  BoundaryPiece a, b;
  bool reversed = true;
  bool exact = false;
  bool splitParameters = false;
};

// The piece with its five samples; false when one of them is not finite.
bool makePiece(const SurfaceModel& model, int face, const ParamSegment& seg, BoundaryPiece& out);

// The edges that faces of one control mesh share (Surface::controlFace: faces with a corner pair in
// common), pairs of faces of which one is `wanted`. An edge of an n-gon is two pieces, one per sub-face tile
// (SubdivFace::boundarySegments), so the other face's edge is cut at its midpoint and each half is matched
// to a tile piece: one match per half. `matched[f]` receives the indices into face f's boundarySegments()
// that were matched (they are not matched again by position).
std::vector<EdgeMatch> controlMeshEdges(const SurfaceModel& model, const std::function<bool(int)>& wanted,
                                        std::vector<std::vector<int>>& matched);

// The lines of the B-rep edges that two face sides share (SurfaceModel::edges with two or more uses, a seam
// edge's two uses on one face included; degenerate edges left out), for every pair of uses of which one
// face is `wanted`, the lower face first; `bothSides`: each pair a second time from the other face.
std::vector<LineSetup> brepEdgeLines(const SurfaceModel& model, const std::function<bool(int)>& wanted, bool bothSides);

}  // namespace ab::continuity_detail
