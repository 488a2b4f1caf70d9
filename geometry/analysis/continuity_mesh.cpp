// Shared edges of control-mesh faces (geometry/analysis/internal/continuity_line.h): found by the corner
// vertices the faces have in common, not by position, so that each side is evaluated at the same point of the
// limit curve. An n-gon's edge lies in two of its sub-face tiles, each half of the edge at full tile parameter
// length; its neighbour's edge (a quad's, or another n-gon's pair of tile pieces) is cut at its midpoint, where
// the first subdivision step puts the edge point on both faces alike, and the halves are matched point for point.
#include "geometry/analysis/internal/continuity_line.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace ab::continuity_detail {

bool makePiece(const SurfaceModel& model, int face, const ParamSegment& seg, BoundaryPiece& out) {
  const Surface& s = *model.faces[static_cast<size_t>(face)].surface;
  out = {face, seg, {}};
  if (s.spanLayout().seams) {
    // A tile edge inside the parameter square belongs to the tile above or right of it (SubdivFace): a piece
    // that ends on one is pulled in by 1e-12 of its length, so that its ends are evaluated in its own tile.
    const double du = 1e-12 * (seg.u1 - seg.u0), dv = 1e-12 * (seg.v1 - seg.v0);
    out.seg = {seg.u0 + du, seg.v0 + dv, seg.u1 - du, seg.v1 - dv};
  }
  for (int i = 0; i < 5; ++i) {
    const double t = i / 4.0;
    out.p[i] = s.evaluate(out.seg.u0 + (out.seg.u1 - out.seg.u0) * t, out.seg.v0 + (out.seg.v1 - out.seg.v0) * t).p;
    if (!std::isfinite(out.p[i].x + out.p[i].y + out.p[i].z)) return false;
  }
  return true;
}

namespace {

// One face's use of a control-mesh edge: corner k to corner k + 1, as one piece or two tile halves.
struct EdgeUse {
  int face = 0;
  int from = 0;               // the corner vertex it starts at
  std::vector<int> segments;  // indices into the face's boundarySegments(): one, or the two halves in order
  std::vector<ParamSegment> pieces;
};

std::array<ParamSegment, 2> halves(const ParamSegment& s) {
  const double um = 0.5 * (s.u0 + s.u1), vm = 0.5 * (s.v0 + s.v1);
  return {ParamSegment{s.u0, s.v0, um, vm}, ParamSegment{um, vm, s.u1, s.v1}};
}

// The uses of every edge of every control-mesh face, keyed by (mesh, lower vertex, upper vertex).
using EdgeKey = std::tuple<const void*, int, int>;
std::map<EdgeKey, std::vector<EdgeUse>> edgeUses(const SurfaceModel& model) {
  std::map<EdgeKey, std::vector<EdgeUse>> out;
  for (size_t f = 0; f < model.faces.size(); ++f) {
    const ModelFace& face = model.faces[f];
    const ControlFace control = face.surface->controlFace();
    if (!control.mesh || !face.trims.empty()) continue;
    const std::vector<ParamSegment> segs = face.surface->boundarySegments(face.domain);
    const int n = static_cast<int>(control.corners.size());
    // SubdivFace::boundarySegments: edge k is segment k, or (n-gons) tile pieces 2k and 2(k + 1) + 1.
    const bool split = static_cast<int>(segs.size()) == 2 * n;
    if (n < 3 || (!split && static_cast<int>(segs.size()) != n)) continue;
    for (int k = 0; k < n; ++k) {
      const int a = control.corners[static_cast<size_t>(k)], b = control.corners[static_cast<size_t>((k + 1) % n)];
      EdgeUse use{static_cast<int>(f), a, {}, {}};
      use.segments = split ? std::vector<int>{2 * k, 2 * ((k + 1) % n) + 1} : std::vector<int>{k};
      for (int i : use.segments) use.pieces.push_back(segs[static_cast<size_t>(i)]);
      out[{control.mesh, std::min(a, b), std::max(a, b)}].push_back(std::move(use));
    }
  }
  return out;
}

// The matches of two uses of one edge: whole pieces, or halves where either side is split.
void matchUses(const SurfaceModel& model, const EdgeUse& x, const EdgeUse& y, std::vector<EdgeMatch>& out) {
  const bool reversed = x.from != y.from;
  const bool split = x.pieces.size() == 2 || y.pieces.size() == 2;
  const auto pieceOf = [split](const EdgeUse& u, int h) {
    if (!split) return u.pieces[0];
    return u.pieces.size() == 2 ? u.pieces[static_cast<size_t>(h)] : halves(u.pieces[0])[static_cast<size_t>(h)];
  };
  for (int h = 0; h < (split ? 2 : 1); ++h) {
    EdgeMatch m;
    m.reversed = reversed;
    m.exact = true;
    m.splitParameters = split;
    const bool ok = makePiece(model, x.face, pieceOf(x, h), m.a) &&
                    makePiece(model, y.face, pieceOf(y, split && reversed ? 1 - h : h), m.b);
    if (!ok) continue;                             // faces without a limit surface share no edge
    if (m.b.face < m.a.face) std::swap(m.a, m.b);  // the lower face first
    out.push_back(m);
  }
}

}  // namespace

std::vector<EdgeMatch> controlMeshEdges(const SurfaceModel& model, const std::function<bool(int)>& wanted,
                                        std::vector<std::vector<int>>& matched) {
  matched.assign(model.faces.size(), {});
  std::vector<EdgeMatch> out;
  for (const auto& [key, uses] : edgeUses(model))
    for (size_t i = 0; i < uses.size(); ++i)
      for (size_t j = i + 1; j < uses.size(); ++j) {
        const EdgeUse &x = uses[i], &y = uses[j];
        if (x.face == y.face || !(wanted(x.face) || wanted(y.face))) continue;
        const size_t before = out.size();
        matchUses(model, x, y, out);
        if (out.size() == before) continue;
        for (const EdgeUse* u : {&x, &y})
          for (int s : u->segments) matched[static_cast<size_t>(u->face)].push_back(s);
      }
  return out;
}

}  // namespace ab::continuity_detail
