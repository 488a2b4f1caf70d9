#pragma once
// Continuity across knot lines and across edges that faces share: how far a model is from C^k and G^k
// there. Attribute Blocks alone are blind to span boundaries (an attribute is smooth inside every span),
// so these are measured on the lines themselves, from one-sided evaluation (Surface::evaluateSided).
//
// At a point of a line, with side A before and side B after the crossing:
// - c1jump, c2jump, c3jump: |D^k_A - D^k_B| / max(|D^k_A|, |D^k_B|), D^k the k-th parametric derivative
//   across the line (for a u-knot line d^k S/du^k; across a shared edge the derivative along each face's
//   own unit parameter direction that crosses the edge). A denominator below 1e-12 L / h^k (L the face's
//   size, h its parameter extent across) counts as that floor, so rounding on a flat side is not a jump.
// - g1angle: the angle between the two sides' unit normals, degrees.
// - g2jump: |kappa_A - kappa_B|, the normal curvatures of the two sides in the tangent direction
//   perpendicular to the line (1 / length unit).
// On a trimmed face a knot line counts only inside the trims (outside it is NaN; a line that never enters
// them is left out). Each record holds the maximum of each measure along its line (coarse scan + Brent, line_maximum.h)
// and where it is. On a knot line of multiplicity m in degree p the surface is C^(p-m) by construction: those jumps are
// reported as exactly 0 (`guaranteed`), and the number actually measured stays in `measured`.
//
// Shared edges of faces with B-rep topology (CAD files) are the file's own: each ModelEdge with uses on
// two face sides (a seam's two pcurves on one face included) is one line, parameterized by the edge's
// curve parameter t, each side at its pcurve's (u,v) at t (cubic interpolation of the reader's samples);
// the faces' orientations come from their boundary loops. Faces of one control mesh (Surface::controlFace)
// share the edges whose corner vertices they share, each side at the same point of the limit curve; an
// n-gon's edge lies in two sub-face tiles, so it is two records, one per half, with the neighbour's edge cut
// at its midpoint (parametric jumps NaN: the tiles scale the parameters). Other shared edges are found by
// 3D position: two boundary segments (Surface::boundarySegments of untrimmed faces without B-rep topology)
// whose ends coincide and whose interior points lie on each other within the tolerance; partial overlaps
// (T-junctions) are not matched. The parametric jumps of an edge are defined only where the two faces'
// parameterizations agree along it (B-rep edges: an iso line on both faces; then equal derivatives along
// the edge in each face's own parameter); elsewhere they are NaN, while g1angle and g2jump, which are
// geometric, always are defined.
#include "geometry/model/surface_model.h"

#include <glm/vec2.hpp>

#include <array>
#include <limits>
#include <vector>

namespace ab {

class Progress;

enum ContinuityMeasure { kC1Jump, kC2Jump, kC3Jump, kG1Angle, kG2Jump, kContinuityMeasureCount };
// "c1jump", "c2jump", "c3jump", "g1angle", "g2jump".
const char* continuityMeasureName(int measure);

struct MeasureMaximum {
  double value = std::numeric_limits<double>::quiet_NaN();     // reported maximum (0 where guaranteed)
  double measured = std::numeric_limits<double>::quiet_NaN();  // what evaluation gave
  bool guaranteed = false;
  SurfaceLocation where;       // on `face`
  SurfaceLocation whereOther;  // the same point on `otherFace` (shared edges; equal to where on knot lines)
  double t = 0.0;              // the line's parameter there (B-rep edges: the edge curve's parameter)
};

struct ContinuityRecord {
  bool sharedEdge = false;
  int face = 0, otherFace = 0;         // knot lines: otherFace == face
  int brepEdge = -1;                   // shared B-rep edges: the index into SurfaceModel::edges
  KnotLine line;                       // knot lines only
  bool sameOrientation = true;         // shared edges: whether the faces' normals agree (else B's is flipped)
  bool parameterizationsMatch = true;  // shared edges: parametric jumps defined
  // A measure's maximum lies where a side is nearly degenerate (|Su x Sv| <= 1e-5 (E + G)): its values
  // there say more about the parameterization than about the shape; summaries leave the record out.
  bool degenerate = false;
  std::array<MeasureMaximum, kContinuityMeasureCount> measures;

  int continuityClass() const { return line.degree - line.multiplicity; }
  // The measure whose location a one-location report shows: the lowest-order parametric jump that is
  // not guaranteed and above 1e-12, else g1angle above 1e-9 degrees, else g2jump.
  int leadingMeasure() const;
};

struct ContinuityOptions {
  int face = -1;                 // -1: every face; else only this face's knot lines and edges
  double matchTolerance = 1e-7;  // shared edges: distance, relative to the model's bounding-box diagonal
  int threads = 0;               // 0: all hardware threads (results do not depend on it)
  Progress* progress = nullptr;  // analyzeContinuity's phase "continuity" (base/progress.h); may be null
};

// Knot lines (in face order, u lines then v lines) and then shared edges.
std::vector<ContinuityRecord> analyzeContinuity(const SurfaceModel& model, const ContinuityOptions& options = {});

// What the renderers draw along one line: the reported values (0 where guaranteed, NaN where undefined) of
// every measure at `values.size()` evenly spaced points of the line (ends included) and where each is in
// the face's parameter plane (`uv`). A shared edge gives one profile on each of its two faces.
struct ContinuityProfile {
  int face = 0;
  bool sharedEdge = false;
  KnotLine line;           // knot lines only (multiplicity, degree)
  ParamSegment segment{};  // straight lines: the line; curved ones (B-rep edges): joins the ends
  bool straight = true;
  std::vector<glm::dvec2> uv;
  std::vector<std::array<double, kContinuityMeasureCount>> values;
};

// The lines of analyzeContinuity, each sampled at `samples` (>= 2) points by the same evaluation.
std::vector<ContinuityProfile> continuityProfiles(const SurfaceModel& model, const ContinuityOptions& options,
                                                  int samples);

// One side of a crossing at one point: the face's one-sided derivatives, the unit parameter direction
// that crosses the line (pointing from A into B on both sides), the parameter direction along the line
// (the two sides' along directions describe the same motion in 3D) and whether its normal is flipped.
struct CrossingSide {
  SurfaceDerivatives d;
  glm::dvec2 cross{1.0, 0.0};
  glm::dvec2 along{0.0, 1.0};
  bool flipNormal = false;
};

// The five measures at one point; floors[k-1] is the denominator floor of the k-th jump.
std::array<double, kContinuityMeasureCount> crossingMeasures(const CrossingSide& a, const CrossingSide& b,
                                                             const std::array<double, 3>& floors);

// The k-th derivative of the surface along the parameter direction e: sum_i C(k,i) e.x^i e.y^(k-i) d[i][k-i].
glm::dvec3 directionalDerivative(const SurfaceDerivatives& d, glm::dvec2 e, int k);

}  // namespace ab
