#include "geometry/analysis/continuity.h"

#include "base/parallel_for.h"
#include "base/progress.h"
#include "geometry/analysis/internal/continuity_line.h"
#include "geometry/analysis/internal/line_maximum.h"
#include "geometry/brep/trim_region.h"
#include "geometry/model/attribute_catalogue.h"
#include "kernels/attribute_codes.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

namespace ab {

namespace continuity_detail {

double faceSize(const ModelFace& face) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  const ParamDomain& d = face.domain;
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) {
      const glm::dvec3 p = face.surface->evaluate(d.u0 + (d.u1 - d.u0) * i / 4, d.v0 + (d.v1 - d.v0) * j / 4).p;
      if (std::isfinite(p.x + p.y + p.z)) lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
  return hi.x >= lo.x ? glm::length(hi - lo) : 0.0;
}

ContinuityRecord sharedEdgeRecord(int a, int b, bool sameOrientation) {
  ContinuityRecord r;
  r.sharedEdge = true;
  r.face = a;
  r.otherFace = b;
  r.sameOrientation = sameOrientation;
  return r;
}

bool alongDerivativesAgree(const CrossingAt& at, double t0, double t1) {
  for (int i = 0; i <= 8; ++i) {
    CrossingSide a, b;
    SurfaceLocation la, lb;
    at(t0 + (t1 - t0) * i / 8.0, a, b, la, lb);
    const glm::dvec3 ta = directionalDerivative(a.d, a.along, 1), tb = directionalDerivative(b.d, b.along, 1);
    if (!(glm::length(ta - tb) <= 1e-7 * std::max(glm::length(ta), 1e-300))) return false;
  }
  return true;
}

std::array<double, 3> jumpFloors(double size, double extent) {
  const double l = std::max(size, 1e-300), h = std::max(extent, 1e-300);
  return {1e-12 * l / h, 1e-12 * l / (h * h), 1e-12 * l / (h * h * h)};
}

}  // namespace continuity_detail

namespace {

using continuity_detail::BoundaryPiece;
using continuity_detail::EdgeMatch;
using continuity_detail::faceSize;
using continuity_detail::jumpFloors;
using continuity_detail::LineSetup;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kBinomial[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};

// Normal curvature of side s in the tangent direction perpendicular to its along-line tangent.
double crossNormalCurvature(const CrossingSide& s, const glm::dvec3& n) {
  const glm::dvec3 su = s.d.d[1][0], sv = s.d.d[0][1];
  const glm::dvec3 t = directionalDerivative(s.d, s.along, 1);
  const glm::dvec3 w = glm::cross(n, t);
  const double wl = glm::length(w);
  if (!(wl > 0.0)) return kNaN;
  // w = a Su + b Sv in the first fundamental form, then II(a,b) / I(a,b).
  const double e = glm::dot(su, su), f = glm::dot(su, sv), g = glm::dot(sv, sv), det = e * g - f * f;
  const double ws = glm::dot(w, su) / wl, wv = glm::dot(w, sv) / wl;
  const double a = (g * ws - f * wv) / det, b = (e * wv - f * ws) / det;
  const double second =
      a * a * glm::dot(s.d.d[2][0], n) + 2.0 * a * b * glm::dot(s.d.d[1][1], n) + b * b * glm::dot(s.d.d[0][2], n);
  const double first = a * a * e + 2.0 * a * b * f + b * b * g;
  return second / first;
}

// NaN where the normal is undefined by the attributes' rule (kernels/attribute_formulas.h: |Su x Sv| <=
// 1e-14 (E + G), poles and collapsed sides), so rounding at a pole is never a defect.
glm::dvec3 unitNormal(const CrossingSide& s) {
  const glm::dvec3 su = s.d.d[1][0], sv = s.d.d[0][1], n = glm::cross(su, sv);
  const double l = glm::length(n);
  return l > 1e-14 * (glm::dot(su, su) + glm::dot(sv, sv)) ? n / (s.flipNormal ? -l : l) : glm::dvec3(kNaN);
}

// Whether a side is nearly degenerate: |Su x Sv| at most 1e-5 (E + G), one parameter direction about 1e5
// times slower than the other or the two within 1e-5 rad. Normals and curvatures there are defined but
// dominated by the parameterization (a knot line where |Sv| = 4.8e-6 gave g2jump 2e15), not the shape.
bool nearlyDegenerate(const CrossingSide& s) {
  const glm::dvec3 su = s.d.d[1][0], sv = s.d.d[0][1];
  return !(glm::length(glm::cross(su, sv)) > 1e-5 * (glm::dot(su, su) + glm::dot(sv, sv)));
}

// Whether measure m is reported without evaluation: 0 where the knot multiplicity guarantees it, NaN where
// parametric jumps are undefined (shared edges whose parameterizations differ).
std::optional<double> presetValue(const ContinuityRecord& r, int m) {
  const bool parametric = m <= kC3Jump;
  if (parametric && !r.sharedEdge && m + 1 <= r.continuityClass()) return 0.0;
  if (parametric && !r.parameterizationsMatch) return kNaN;
  return std::nullopt;
}

// The record of a line: each measure maximized along it.
ContinuityRecord maximizeMeasures(const LineSetup& line) {
  ContinuityRecord record = line.record;
  for (int m = 0; m < kContinuityMeasureCount; ++m) {
    MeasureMaximum& out = record.measures[m];
    const std::optional<double> preset = presetValue(record, m);
    out.guaranteed = preset && *preset == 0.0;
    if (preset && !out.guaranteed) continue;
    const auto f = [&](double t) {
      CrossingSide a, b;
      SurfaceLocation la, lb;
      line.at(t, a, b, la, lb);
      if (line.trimmed && !insideTrimmedRegion(*line.trimmed, la.u, la.v)) return kNaN;
      return crossingMeasures(a, b, line.floors)[m];
    };
    const LineMaximum best = maximizeAlongLine(f, line.breaks);
    CrossingSide a, b;
    line.at(best.t, a, b, out.where, out.whereOther);
    if (std::isfinite(best.value) && (nearlyDegenerate(a) || nearlyDegenerate(b))) record.degenerate = true;
    out.t = best.t;
    out.measured = best.value;
    out.value = out.guaranteed ? 0.0 : best.value;
  }
  return record;
}

// The reported values (presets applied) at `count` evenly spaced points of the line, ends included.
ContinuityProfile sampleProfile(const LineSetup& line, int count) {
  ContinuityProfile out;
  out.face = line.record.face;
  out.sharedEdge = line.record.sharedEdge;
  out.line = line.record.line;
  out.segment = line.segment;
  out.straight = line.straight;
  out.values.resize(static_cast<std::size_t>(std::max(count, 2)));
  out.uv.resize(out.values.size());
  const double lo = line.breaks.front(), hi = line.breaks.back();
  for (std::size_t i = 0; i < out.values.size(); ++i) {
    CrossingSide a, b;
    SurfaceLocation la, lb;
    line.at(lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(out.values.size() - 1), a, b, la, lb);
    out.uv[i] = {la.u, la.v};
    const bool outside = line.trimmed && !insideTrimmedRegion(*line.trimmed, la.u, la.v);
    const std::array<double, kContinuityMeasureCount> m = crossingMeasures(a, b, line.floors);
    for (int k = 0; k < kContinuityMeasureCount; ++k)
      out.values[i][k] = outside ? kNaN : presetValue(line.record, k).value_or(m[k]);
  }
  return out;
}

// Sorted distinct values of the face's knot lines in `direction` strictly inside (lo, hi), with lo and hi.
std::vector<double> lineBreaks(const Surface& s, int direction, double lo, double hi) {
  std::vector<double> out{lo, hi};
  for (const KnotLine& k : s.knotLines())
    if (k.direction == direction && k.value > lo && k.value < hi) out.push_back(k.value);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

LineSetup knotLineSetup(const SurfaceModel& model, int faceIndex, const KnotLine& line) {
  const ModelFace& face = model.faces[static_cast<size_t>(faceIndex)];
  const Surface& s = *face.surface;
  const double size = faceSize(face);
  const ParamDomain& d = face.domain;
  LineSetup out;
  ContinuityRecord& r = out.record;
  r.face = r.otherFace = faceIndex;
  r.line = line;
  const bool uLine = line.direction == 0;
  const glm::dvec2 cross = uLine ? glm::dvec2(1, 0) : glm::dvec2(0, 1), along(cross.y, cross.x);
  out.at = [&s, faceIndex, line, uLine, cross, along](double t, CrossingSide& a, CrossingSide& b, SurfaceLocation& la,
                                                      SurfaceLocation& lb) {
    const double u = uLine ? line.value : t, v = uLine ? t : line.value;
    la = lb = {faceIndex, u, v};
    a.d =
        s.evaluateSided(u, v, uLine ? ParamSide::Below : ParamSide::Above, uLine ? ParamSide::Above : ParamSide::Below);
    b.d = s.evaluateSided(u, v, ParamSide::Above, ParamSide::Above);
    a.cross = b.cross = cross;
    a.along = b.along = along;
  };
  out.breaks = uLine ? lineBreaks(s, 1, d.v0, d.v1) : lineBreaks(s, 0, d.u0, d.u1);
  if (!face.trims.empty()) {
    // Only the part inside the trims is in use: where the line crosses a loop is a break too, so that the
    // scan visits every piece inside.
    out.trimmed = &face;
    const int across = uLine ? 0 : 1;
    for (const TrimLoop& loop : face.trims)
      for (size_t i = 0, j = loop.uv.size() - 1; i < loop.uv.size(); j = i++) {
        const double x0 = loop.uv[j][across] - line.value, x1 = loop.uv[i][across] - line.value;
        if (!((x0 < 0.0 && x1 >= 0.0) || (x0 >= 0.0 && x1 < 0.0))) continue;
        const double t = loop.uv[j][1 - across] + (loop.uv[i][1 - across] - loop.uv[j][1 - across]) * x0 / (x0 - x1);
        if (t > out.breaks.front() && t < out.breaks.back()) out.breaks.push_back(t);
      }
    std::sort(out.breaks.begin(), out.breaks.end());
    out.breaks.erase(std::unique(out.breaks.begin(), out.breaks.end()), out.breaks.end());
  }
  out.floors = jumpFloors(size, uLine ? d.u1 - d.u0 : d.v1 - d.v0);
  out.segment =
      uLine ? ParamSegment{line.value, d.v0, line.value, d.v1} : ParamSegment{d.u0, line.value, d.u1, line.value};
  return out;
}

glm::dvec2 segmentPoint(const ParamSegment& s, double t) {
  return {s.u0 + (s.u1 - s.u0) * t, s.v0 + (s.v1 - s.v0) * t};
}

// The span side of each parameter that stays inside the face next to a boundary point (outward normal o).
ParamSide insideSide(double outward) { return outward > 0.0 ? ParamSide::Below : ParamSide::Above; }

SurfaceDerivatives evaluateInside(const Surface& s, const ParamSegment& seg, double t) {
  const glm::dvec2 uv = segmentPoint(seg, t), dir(seg.u1 - seg.u0, seg.v1 - seg.v0);
  // Outward normal of a counter-clockwise boundary: the direction of travel turned right.
  return s.evaluateSided(uv.x, uv.y, insideSide(dir.y), insideSide(-dir.x));
}

// The parameter t on piece b closest to x (Gauss-Newton from `guess`, clamped to [0, 1]).
double projectOnPiece(const SurfaceModel& model, const BoundaryPiece& b, const glm::dvec3& x, double guess) {
  const Surface& s = *model.faces[static_cast<size_t>(b.face)].surface;
  const glm::dvec2 dir(b.seg.u1 - b.seg.u0, b.seg.v1 - b.seg.v0);
  double t = guess;
  for (int i = 0; i < 30; ++i) {
    const SurfaceDerivatives d = evaluateInside(s, b.seg, t);
    const glm::dvec3 dp = directionalDerivative(d, dir, 1);
    const double den = glm::dot(dp, dp);
    if (!(den > 0.0)) break;
    const double next = std::clamp(t - glm::dot(d.d[0][0] - x, dp) / den, 0.0, 1.0);
    if (std::abs(next - t) < 1e-15) break;
    t = next;
  }
  return t;
}

// The boundary pieces left to match by position: those of untrimmed faces without B-rep topology that the
// control-mesh matching did not take (`matched`, per face), poles (a side collapsed to a point) left out.
std::vector<BoundaryPiece> boundaryPieces(const SurfaceModel& model, double tol,
                                          const std::vector<std::vector<int>>& matched) {
  std::vector<BoundaryPiece> out;
  for (size_t f = 0; f < model.faces.size(); ++f) {
    const ModelFace& face = model.faces[f];
    // Trimmed faces are not matched by position; faces with B-rep topology share edges through it.
    if (!face.trims.empty() || !face.boundary.empty()) continue;
    const std::vector<ParamSegment> segs = face.surface->boundarySegments(face.domain);
    for (size_t i = 0; i < segs.size(); ++i) {
      if (std::count(matched[f].begin(), matched[f].end(), static_cast<int>(i))) continue;
      BoundaryPiece piece;
      const bool finite = continuity_detail::makePiece(model, static_cast<int>(f), segs[i], piece);
      const double extent = std::max(glm::length(piece.p[4] - piece.p[0]), glm::length(piece.p[2] - piece.p[0]));
      if (finite && extent > 10.0 * tol) out.push_back(piece);
    }
  }
  return out;
}

double modelSize(const SurfaceModel& model) {
  double size = 0.0;
  for (const ModelFace& f : model.faces) size = std::max(size, faceSize(f));
  return size;
}

LineSetup sharedEdgeSetup(const SurfaceModel& model, const EdgeMatch& match, bool fromB) {
  const BoundaryPiece &pa = fromB ? match.b : match.a, &pb = fromB ? match.a : match.b;
  const bool reversed = match.reversed, exact = match.exact;
  const Surface& sa = *model.faces[static_cast<size_t>(pa.face)].surface;
  const Surface& sb = *model.faces[static_cast<size_t>(pb.face)].surface;
  LineSetup out;
  // Counter-clockwise boundaries of consistently oriented faces run against each other along an edge.
  out.record = continuity_detail::sharedEdgeRecord(pa.face, pb.face, reversed);
  ContinuityRecord& r = out.record;
  const glm::dvec2 dirA(pa.seg.u1 - pa.seg.u0, pa.seg.v1 - pa.seg.v0);
  const glm::dvec2 dirB(pb.seg.u1 - pb.seg.u0, pb.seg.v1 - pb.seg.v0);
  const glm::dvec2 outA = glm::normalize(glm::dvec2(dirA.y, -dirA.x));
  const glm::dvec2 outB = glm::normalize(glm::dvec2(dirB.y, -dirB.x));
  const bool flipB = !r.sameOrientation;
  out.at = [&model, &sa, &sb, pa, pb, reversed, exact, outA, outB, dirA, dirB, flipB](
               double t, CrossingSide& a, CrossingSide& b, SurfaceLocation& la, SurfaceLocation& lb) {
    a.d = evaluateInside(sa, pa.seg, t);
    const double guess = reversed ? 1.0 - t : t;
    const double tb = exact ? guess : projectOnPiece(model, pb, a.d.d[0][0], guess);
    b.d = evaluateInside(sb, pb.seg, tb);
    const glm::dvec2 uva = segmentPoint(pa.seg, t), uvb = segmentPoint(pb.seg, tb);
    la = {pa.face, uva.x, uva.y};
    lb = {pb.face, uvb.x, uvb.y};
    a.cross = outA;
    b.cross = -outB;
    a.along = dirA;
    b.along = reversed ? -dirB : dirB;
    b.flipNormal = flipB;
  };
  // The parametric jumps need one parameterization across: equal derivatives along the edge.
  r.parameterizationsMatch = !match.splitParameters && continuity_detail::alongDerivativesAgree(out.at, 0.0, 1.0);
  const ModelFace& faceA = model.faces[static_cast<size_t>(pa.face)];
  const double size = faceSize(faceA);
  const ParamDomain& d = faceA.domain;
  const double extent = std::abs(outA.x) * (d.u1 - d.u0) + std::abs(outA.y) * (d.v1 - d.v0);
  std::vector<double> breaks{0.0, 1.0};
  const int alongDir = std::abs(dirA.x) >= std::abs(dirA.y) ? 0 : 1;
  if (dirA[1 - alongDir] == 0.0) {  // axis-aligned: the face's knots along it are where measures may kink
    const double from = alongDir == 0 ? pa.seg.u0 : pa.seg.v0, len = dirA[alongDir];
    for (const KnotLine& k : sa.knotLines())
      if (k.direction == alongDir) {
        const double t = (k.value - from) / len;
        if (t > 0.0 && t < 1.0) breaks.push_back(t);
      }
    std::sort(breaks.begin(), breaks.end());
  }
  out.breaks = breaks;
  out.floors = jumpFloors(size, extent);
  out.segment = pa.seg;
  return out;
}

bool near(const glm::dvec3& a, const glm::dvec3& b, double tol) { return glm::length(a - b) <= tol; }

}  // namespace

// The measures follow the catalogue's codes kAttrC1Jump .. kAttrG2Jump, whose rows name them.
static_assert(kG2Jump - kC1Jump == shared::kAttrG2Jump - shared::kAttrC1Jump);

const char* continuityMeasureName(int measure) {
  return catalogueRow(shared::kAttrC1Jump + measure)->name.data();  // the rows' names are NUL-terminated literals
}

int ContinuityRecord::leadingMeasure() const {
  for (int m = kC1Jump; m <= kC3Jump; ++m)
    if (!measures[m].guaranteed && measures[m].value > 1e-12) return m;
  return measures[kG1Angle].value > 1e-9 ? kG1Angle : kG2Jump;
}

glm::dvec3 directionalDerivative(const SurfaceDerivatives& d, glm::dvec2 e, int k) {
  glm::dvec3 out(0.0);
  for (int i = 0; i <= k; ++i) {
    const double c = kBinomial[k][i] * std::pow(e.x, i) * std::pow(e.y, k - i);
    if (c != 0.0) out += c * d.d[i][k - i];
  }
  return out;
}

std::array<double, kContinuityMeasureCount> crossingMeasures(const CrossingSide& a, const CrossingSide& b,
                                                             const std::array<double, 3>& floors) {
  std::array<double, kContinuityMeasureCount> out{};
  for (int k = 1; k <= 3; ++k) {
    if (k > a.d.order || k > b.d.order) {
      out[k - 1] = kNaN;
      continue;
    }
    const glm::dvec3 da = directionalDerivative(a.d, a.cross, k), db = directionalDerivative(b.d, b.cross, k);
    const double den = std::max({glm::length(da), glm::length(db), floors[k - 1]});
    out[k - 1] = glm::length(da - db) / den;
  }
  const glm::dvec3 na = unitNormal(a), nb = unitNormal(b);
  out[kG1Angle] = std::atan2(glm::length(glm::cross(na, nb)), glm::dot(na, nb)) * (180.0 / M_PI);
  out[kG2Jump] = std::abs(crossNormalCurvature(a, na) - crossNormalCurvature(b, nb));
  return out;
}

namespace {

// Shared edges matched by 3D position among `pieces`: ends that coincide and interior points on each other.
std::vector<EdgeMatch> matchByPosition(const SurfaceModel& model, std::vector<BoundaryPiece> pieces, double tol,
                                       const std::function<bool(int)>& wanted) {
  std::vector<EdgeMatch> edges;
  // Sweep over the x of the segments' end midpoints: candidates lie within tol of each other.
  const auto key = [](const BoundaryPiece& p) { return 0.5 * (p.p[0].x + p.p[4].x); };
  std::sort(pieces.begin(), pieces.end(),
            [&key](const BoundaryPiece& a, const BoundaryPiece& b) { return key(a) < key(b); });
  std::vector<bool> used(pieces.size(), false);
  for (size_t i = 0; i < pieces.size(); ++i) {
    for (size_t j = i + 1; j < pieces.size() && key(pieces[j]) - key(pieces[i]) <= tol && !used[i]; ++j) {
      const BoundaryPiece &a = pieces[i], &b = pieces[j];
      if (used[j] || !(wanted(a.face) || wanted(b.face))) continue;
      const bool reversed = near(a.p[0], b.p[4], tol) && near(a.p[4], b.p[0], tol);
      const bool same = near(a.p[0], b.p[0], tol) && near(a.p[4], b.p[4], tol);
      if (!reversed && !same) continue;
      bool onEachOther = true;
      for (int k = 1; k <= 3 && onEachOther; ++k) {
        const double t = projectOnPiece(model, b, a.p[k], reversed ? 1.0 - k / 4.0 : k / 4.0);
        const glm::dvec2 uv = segmentPoint(b.seg, t);
        onEachOther = near(model.faces[static_cast<size_t>(b.face)].surface->evaluate(uv.x, uv.y).p, a.p[k], tol);
      }
      if (!onEachOther) continue;
      used[i] = used[j] = true;
      const bool swap = b.face < a.face;  // the lower face first
      edges.push_back({swap ? b : a, swap ? a : b, reversed});
    }
  }
  return edges;
}

// The knot lines strictly inside their faces' domains (of trimmed faces: those that enter the trims).
std::vector<LineSetup> knotLineSetups(const SurfaceModel& model, const std::function<bool(int)>& wanted) {
  std::vector<LineSetup> out;
  for (size_t f = 0; f < model.faces.size(); ++f) {
    if (!wanted(static_cast<int>(f))) continue;
    const ModelFace& face = model.faces[f];
    const ParamDomain& d = face.domain;
    for (const KnotLine& line : face.surface->knotLines()) {
      const bool inside =
          line.direction == 0 ? line.value > d.u0 && line.value < d.u1 : line.value > d.v0 && line.value < d.v1;
      if (!inside) continue;
      LineSetup setup = knotLineSetup(model, static_cast<int>(f), line);
      // A knot line of a trimmed face that never enters the trimmed region is not part of the model.
      bool inUse = !setup.trimmed;
      for (size_t i = 0; i + 1 < setup.breaks.size() && !inUse; ++i)
        for (int k = 1; k <= 3 && !inUse; ++k) {
          const double t = setup.breaks[i] + (setup.breaks[i + 1] - setup.breaks[i]) * k / 4.0;
          inUse = insideTrimmedRegion(*setup.trimmed, line.direction == 0 ? line.value : t,
                                      line.direction == 0 ? t : line.value);
        }
      if (inUse) out.push_back(std::move(setup));
    }
  }
  return out;
}

// Every knot line and every shared edge (lower face first), in face order. Control-mesh faces share edges
// by their corners, other untrimmed faces by position, B-rep faces through their topology. `bothSides`:
// each edge a second time from the other face (for drawing on both).
std::vector<LineSetup> findLines(const SurfaceModel& model, const ContinuityOptions& options, bool bothSides) {
  const std::function<bool(int)> wanted = [&options](int f) { return options.face < 0 || options.face == f; };
  std::vector<std::vector<int>> matched;
  std::vector<EdgeMatch> edges = continuity_detail::controlMeshEdges(model, wanted, matched);
  const double tol = options.matchTolerance * modelSize(model);
  for (EdgeMatch& e : matchByPosition(model, boundaryPieces(model, tol, matched), tol, wanted))
    edges.push_back(std::move(e));
  // Edges in face order, so the output does not depend on the sweep.
  std::stable_sort(edges.begin(), edges.end(), [](const EdgeMatch& x, const EdgeMatch& y) {
    return std::pair(x.a.face, x.b.face) < std::pair(y.a.face, y.b.face);
  });
  std::vector<LineSetup> out = knotLineSetups(model, wanted);
  for (const EdgeMatch& e : edges) {
    out.push_back(sharedEdgeSetup(model, e, false));
    if (bothSides) out.push_back(sharedEdgeSetup(model, e, true));
  }
  // B-rep edges (CAD faces): the file's own topology, not matched by position.
  for (LineSetup& line : continuity_detail::brepEdgeLines(model, wanted, bothSides)) out.push_back(std::move(line));
  return out;
}

}  // namespace

std::vector<ContinuityRecord> analyzeContinuity(const SurfaceModel& model, const ContinuityOptions& options) {
  const std::vector<LineSetup> lines = findLines(model, options, false);
  // Each record writes only its own slot: the same output for any thread count.
  std::vector<ContinuityRecord> out(lines.size());
  const ProgressPhase progress(options.progress, "continuity", out.size());
  parallelFor(out.size(), options.threads, [&](size_t i) {
    out[i] = maximizeMeasures(lines[i]);
    progress.tick();
  });
  return out;
}

std::vector<ContinuityProfile> continuityProfiles(const SurfaceModel& model, const ContinuityOptions& options,
                                                  int samples) {
  const std::vector<LineSetup> lines = findLines(model, options, true);
  std::vector<ContinuityProfile> out(lines.size());
  parallelFor(out.size(), options.threads, [&](size_t i) { out[i] = sampleProfile(lines[i], samples); });
  return out;
}

}  // namespace ab
