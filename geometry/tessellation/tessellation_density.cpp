#include "geometry/tessellation/internal/tessellation_density.h"

#include "base/input_error.h"
#include "base/parallel_for.h"
#include "base/progress.h"
#include "geometry/brep/trim_region.h"
#include "geometry/nurbs/nurbs_surface.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>

namespace ab {
namespace {

// Sampled maxima over one knot span. They are estimates, not bounds: kSafety pads them.
struct SpanBounds {
  double su = 0, sv = 0, suu = 0, suv = 0, svv = 0, suDotSv = 0;
};

constexpr double kSafety = 1.25;
constexpr double kMaxCellsPerSpan = 1e6;
constexpr double kTrimCells = 24;

struct FaceSpans {
  FaceSpanLayout layout;
  std::vector<SpanBounds> bounds;      // span (i, j) at i + j * (breaksU.size() - 1)
  std::vector<double> cellsU, cellsV;  // cells per span column / row (integers kept as double)
};

constexpr int kMaxSpanSamples = 9;  // per direction

// Whether the surface is affine along one direction inside every span: degree 1 there, no parameter map,
// and each control row's weights constant along it (the denominator then does not depend on that
// parameter). Along such a direction P, Su, Sv, Suu, Suv, Svv and Su.Sv are affine, so every norm, |Su.Sv|
// and every coordinate is convex there and takes its maximum (minimum) over a span at the span's ends:
// the two end samples give the same bounds as any denser sampling (planes, and cylinders and cones
// along their axis).
bool affineAlong(const NurbsData& nurbs, bool alongU) {
  const NurbsSurface& s = *nurbs.surface;
  if ((alongU ? s.degreeU() : s.degreeV()) != 1 || !(alongU ? nurbs.mapBreaksU : nurbs.mapBreaksV).empty())
    return false;
  if (!s.isRational()) return true;
  const int along = alongU ? s.countU() : s.countV(), across = alongU ? s.countV() : s.countU();
  for (int r = 0; r < across; ++r)
    for (int k = 1; k < along; ++k)
      if (alongU ? s.weight(k, r) != s.weight(0, r) : s.weight(r, k) != s.weight(r, 0)) return false;
  return true;
}

int samplesPerSpan(const Surface& surface, const std::optional<NurbsData>& nurbs, bool alongU) {
  // NURBS second derivatives vary like polynomials of degree p-2 inside a span: sample a few more points
  // than that, at least 5 (2, the ends, where the surface is affine along the direction); so do other
  // surfaces that are one polynomial patch (regular Catmull-Clark faces: 6 for their bicubic). Other
  // subdivision faces vary much more near extraordinary vertices: 9.
  if (nurbs) {
    if (affineAlong(*nurbs, alongU)) return 2;
    return std::clamp((alongU ? nurbs->surface->degreeU() : nurbs->surface->degreeV()) + 3, 5, kMaxSpanSamples);
  }
  if (const int degree = surface.polynomialPatchDegree(); degree > 0) return std::clamp(degree + 3, 5, kMaxSpanSamples);
  return kMaxSpanSamples;
}

struct SpanSample {
  SpanBounds bounds;
  glm::dvec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
};

// ku, kv: samplesPerSpan of the face (one per face, not per span: nurbsData copies the map breaks).
SpanSample sampleSpan(const ModelFace& face, bool ends, int ku, int kv, double u0, double u1, double v0, double v1) {
  SpanSample out;
  const ParamDomain d = face.surface->domain();
  // NURBS second derivatives peak at span ends, so those are sampled (the upper one from inside the span:
  // derivatives jump at knots). Subdivision surfaces have unbounded second derivatives at extraordinary
  // vertices that the chordal error does not feel (it integrates them), so they are sampled inside only.
  auto at = [ends](double t0, double t1, int k, int count) {
    if (!ends) return t0 + (t1 - t0) * (k + 0.5) / count;
    return k + 1 == count ? std::nextafter(t1, t0) : t0 + (t1 - t0) * k / (count - 1);
  };
  // The sample grid in one call: a NURBS computes each row's and column's basis once.
  double us[kMaxSpanSamples], vs[kMaxSpanSamples];
  // Per thread and kept (an array here would zero its 81 samples on every span).
  thread_local std::vector<SurfaceSample> grid(kMaxSpanSamples * kMaxSpanSamples);
  for (int a = 0; a < ku; ++a) us[a] = std::clamp(at(u0, u1, a, ku), d.u0, d.u1);
  for (int b = 0; b < kv; ++b) vs[b] = std::clamp(at(v0, v1, b, kv), d.v0, d.v1);
  face.surface->evaluateGrid(std::span<const double>(us, static_cast<std::size_t>(ku)),
                             std::span<const double>(vs, static_cast<std::size_t>(kv)),
                             std::span<SurfaceSample>(grid.data(), static_cast<std::size_t>(ku * kv)));
  for (int b = 0; b < kv; ++b)
    for (int a = 0; a < ku; ++a) {
      const SurfaceSample& s = grid[a + b * ku];
      const double vals[6] = {glm::length(s.su),  glm::length(s.sv),  glm::length(s.suu),
                              glm::length(s.suv), glm::length(s.svv), glm::dot(s.su, s.sv)};
      bool finite = std::isfinite(s.p.x) && std::isfinite(s.p.y) && std::isfinite(s.p.z);
      for (double x : vals) finite = finite && std::isfinite(x);
      if (!finite) continue;
      SpanBounds& m = out.bounds;
      m.su = std::max(m.su, vals[0]);
      m.sv = std::max(m.sv, vals[1]);
      m.suu = std::max(m.suu, vals[2]);
      m.suv = std::max(m.suv, vals[3]);
      m.svv = std::max(m.svv, vals[4]);
      m.suDotSv = std::max(m.suDotSv, std::abs(vals[5]));
      out.lo = glm::min(out.lo, s.p);
      out.hi = glm::max(out.hi, s.p);
    }
  SpanBounds& m = out.bounds;
  for (double* x : {&m.su, &m.sv, &m.suu, &m.suv, &m.svv, &m.suDotSv}) *x *= kSafety;
  return out;
}

double ceilCount(double x) { return std::clamp(std::ceil(x - 1e-9), 1.0, kMaxCellsPerSpan); }

// A limit a hu^2 + 2 b hu hv + c hv^2 <= r on the cell sizes of one span, all coefficients >= 0. Both
// limits have this form: the chordal error of the cell's triangles (a, b, c the bounds on |Suu|, |Suv|,
// |Svv|, r = 8 tol: the error of linear interpolation along an edge (du, dv) is at most
// (du^2 |Suu| + 2 |du dv| |Suv| + dv^2 |Svv|) / 8, and the diagonal is the worst edge), and the length
// of the cell diagonal (a = |Su|^2, b = |Su.Sv|, c = |Sv|^2, r = L^2; it bounds the other edges too).
struct CellLimit {
  double a = 0, b = 0, c = 0, r = 1;
  CellLimit transposed() const { return {c, b, a, r}; }
};

// Largest hv for which the limit holds at this hu (infinite when nothing bounds it).
double largestSecond(const CellLimit& q, double hu) {
  const double rest = q.r - q.a * hu * hu;
  if (rest <= 0) return 0;
  const double den = q.b * hu + std::sqrt(q.b * q.b * hu * hu + q.c * rest);  // stable root of the quadratic
  return den > 0 ? rest / den : std::numeric_limits<double>::infinity();
}

// The cell sizes with the largest area hu hv that the limit allows: with x = hu sqrt(a), y = hv sqrt(c)
// the optimum is x = y. Vanishing a or c are raised a little, so that surfaces straight in one direction
// (z = uv) still get square-ish cells rather than strips.
void balancedCell(const CellLimit& q, double& hu, double& hv) {
  const double floor = 1e-3 * std::max({q.a, q.b, q.c});
  const double a = std::max(q.a, floor), c = std::max(q.c, floor);
  if (!(a > 0)) {
    hu = hv = std::numeric_limits<double>::infinity();
    return;
  }
  const double x2 = q.r / (2 * (1 + q.b / std::sqrt(a * c)));
  hu = std::sqrt(x2 / a);
  hv = std::sqrt(x2 / c);
}

// Cell counts per span column and row such that every span's limits hold. Start from each span's
// balanced cell (a column takes the finest of its spans, and so does a row: still within every limit,
// as the limits only tighten with larger cells), then relax rows and columns in turn: each step gives a
// row (column) the largest cells that all its spans allow with the current columns (rows).
void chooseCounts(const ModelFace& face, bool brepMeshed, FaceSpans& f, double tol, double maxEdge) {
  const std::vector<double>&bu = f.layout.breaksU, &bv = f.layout.breaksV;
  const size_t nsu = bu.size() - 1, nsv = bv.size() - 1;
  thread_local std::vector<CellLimit> limits;  // per span: chordal, then edge length when asked for (kept per thread)
  limits.clear();
  const size_t per = maxEdge > 0 ? 2 : 1;
  for (const SpanBounds& m : f.bounds) {
    limits.push_back({m.suu, m.suv, m.svv, 8 * tol});
    if (maxEdge > 0) limits.push_back({m.su * m.su, m.suDotSv, m.sv * m.sv, maxEdge * maxEdge});
  }
  f.cellsU.assign(nsu, 1.0);
  f.cellsV.assign(nsv, 1.0);
  for (size_t j = 0; j < nsv; ++j)
    for (size_t i = 0; i < nsu; ++i)
      for (size_t k = 0; k < per; ++k) {
        double hu, hv;
        balancedCell(limits[(i + j * nsu) * per + k], hu, hv);
        f.cellsU[i] = std::max(f.cellsU[i], ceilCount((bu[i + 1] - bu[i]) / hu));
        f.cellsV[j] = std::max(f.cellsV[j], ceilCount((bv[j + 1] - bv[j]) / hv));
      }
  auto relax = [&](bool rows) {
    const size_t lines = rows ? nsv : nsu, across = rows ? nsu : nsv;
    std::vector<double>& cells = rows ? f.cellsV : f.cellsU;
    const std::vector<double>& other = rows ? f.cellsU : f.cellsV;
    const std::vector<double>&mine = rows ? bv : bu, &theirs = rows ? bu : bv;
    for (size_t j = 0; j < lines; ++j) {
      double h = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < across; ++i) {
        const size_t span = rows ? i + j * nsu : j + i * nsu;
        const double hOther = (theirs[i + 1] - theirs[i]) / other[i];
        for (size_t k = 0; k < per; ++k) {
          const CellLimit& q = limits[span * per + k];
          h = std::min(h, largestSecond(rows ? q : q.transposed(), hOther));
        }
      }
      cells[j] = ceilCount((mine[j + 1] - mine[j]) / h);
    }
  };
  relax(true);
  relax(false);
  relax(true);
  // Trim loops are followed only as well as the grid resolves them (staircase, then snapping onto the
  // loop): at least kTrimCells cells across the loops' bounding box whatever the curvature says. Faces
  // meshed through their B-rep edges (boundary, and the model's edges present) do not need that: their loops are the
  // exact boundary of a constrained triangulation (brep_face_mesh.h), and the grid only has to carry the curvature.
  if (!face.trims.empty() && !brepMeshed) {
    const ParamDomain b = trimBounds(face);
    for (size_t i = 0; i < nsu; ++i)
      f.cellsU[i] = std::max(f.cellsU[i], ceilCount(kTrimCells * (bu[i + 1] - bu[i]) / (b.u1 - b.u0)));
    for (size_t j = 0; j < nsv; ++j)
      f.cellsV[j] = std::max(f.cellsV[j], ceilCount(kTrimCells * (bv[j + 1] - bv[j]) / (b.v1 - b.v0)));
  }
  if (f.layout.triangular) {
    const double n = std::max(f.cellsU[0], f.cellsV[0]);
    f.cellsU.assign(f.cellsU.size(), n);
    f.cellsV.assign(f.cellsV.size(), n);
  }
}

// Neighbouring subdivision faces meet without cracks only if they cut their shared base edge alike.
// A quad's tensor grid gives opposite edges the same count, so counts are equalised over quad strips:
// union-find over base edges with the opposite edges of every quad joined. Other faces (Loop triangles,
// n-gons made of sub-face tiles) join all their edges into one class. Each class takes the largest count
// any of its faces asked for, so no face gets coarser than its own estimate.
// Edge ids per corner of every control face, cornerEdges[firstCorner[f] + k] for edge k (corner k to k + 1), ids
// shared by the faces of an edge and unique over the model; the count of ids. From the meshes' own edge numbers
// where every face has them (subdivision meshes: OpenSubdiv's base level), else by the corners' vertex pairs.
int controlEdgeIds(const SurfaceModel& model, std::vector<std::size_t>& firstCorner, std::vector<int>& cornerEdges) {
  const size_t count = model.faces.size();
  firstCorner.assign(count + 1, 0);
  std::vector<int> cornerVertex, meshEdge;
  std::vector<std::uint32_t> faceMesh(count, 0);
  std::vector<const void*> meshes;
  bool numbered = true;
  for (size_t f = 0; f < count; ++f) {
    const ControlFace control = model.faces[f].surface->controlFace();
    if (control.mesh) {
      auto m = std::find(meshes.begin(), meshes.end(), control.mesh);
      if (m == meshes.end()) m = meshes.insert(m, control.mesh);
      faceMesh[f] = static_cast<std::uint32_t>(m - meshes.begin());
      cornerVertex.insert(cornerVertex.end(), control.corners.begin(), control.corners.end());
      numbered = numbered && control.edges.size() == control.corners.size();
      if (numbered) meshEdge.insert(meshEdge.end(), control.edges.begin(), control.edges.end());
    }
    firstCorner[f + 1] = cornerVertex.size();
  }
  cornerEdges.assign(cornerVertex.size(), 0);
  if (numbered) {  // the meshes' numbers, offset per mesh
    std::vector<int> base(meshes.size() + 1, 0);
    for (size_t f = 0; f < count; ++f)
      for (size_t c = firstCorner[f]; c < firstCorner[f + 1]; ++c)
        base[faceMesh[f] + 1] = std::max(base[faceMesh[f] + 1], meshEdge[c] + 1);
    for (size_t m = 0; m < meshes.size(); ++m) base[m + 1] += base[m];
    for (size_t f = 0; f < count; ++f)
      for (size_t c = firstCorner[f]; c < firstCorner[f + 1]; ++c) cornerEdges[c] = base[faceMesh[f]] + meshEdge[c];
    return base.back();
  }
  // By (mesh, lower vertex, higher vertex) in an open-addressing table (linear probing, at most half full).
  struct EdgeSlot {
    std::uint64_t vertices = 0;  // lower << 32 | higher
    std::uint32_t mesh = 0;
    int id = -1;  // -1: empty
  };
  std::size_t capacity = 16;
  int bits = 4;
  while (capacity < 2 * cornerVertex.size()) capacity *= 2, ++bits;
  std::vector<EdgeSlot> table(capacity);
  int ids = 0;
  for (size_t f = 0; f < count; ++f) {
    const size_t n = firstCorner[f + 1] - firstCorner[f];
    const int* corner = cornerVertex.data() + firstCorner[f];
    for (size_t k = 0; k < n; ++k) {
      const int a = corner[k], b = corner[(k + 1) % n];
      const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b))) << 32) |
                                static_cast<std::uint32_t>(std::max(a, b));
      // Fibonacci hashing: the product's top bits.
      std::size_t i = static_cast<std::size_t>((key + faceMesh[f]) * 0x9E3779B97F4A7C15ull >> (64 - bits));
      for (;; i = (i + 1) & (capacity - 1)) {
        EdgeSlot& slot = table[i];
        if (slot.id < 0) slot = {key, faceMesh[f], ids++};
        if (slot.vertices == key && slot.mesh == faceMesh[f]) break;
      }
      cornerEdges[firstCorner[f] + k] = table[i].id;
    }
  }
  return ids;
}

void conformSubdivisionEdges(const SurfaceModel& model, std::vector<FaceSpans>& faces) {
  std::vector<std::size_t> firstCorner;
  std::vector<int> cornerEdges;
  const int edgeCount = controlEdgeIds(model, firstCorner, cornerEdges);
  if (edgeCount == 0) return;  // no control-mesh faces
  const std::vector<std::size_t>& firstEdge = firstCorner;
  std::vector<int> parent(static_cast<size_t>(edgeCount));
  for (int e = 0; e < edgeCount; ++e) parent[static_cast<size_t>(e)] = e;
  auto find = [&](int e) {
    while (parent[static_cast<size_t>(e)] != e)
      e = parent[static_cast<size_t>(e)] = parent[static_cast<size_t>(parent[static_cast<size_t>(e)])];
    return e;
  };
  auto join = [&](int a, int b) { parent[static_cast<size_t>(find(a))] = find(b); };
  std::vector<char> tensorQuad(faces.size(), 0);  // one span, one tensor grid: opposite edges share a count
  for (size_t f = 0; f < faces.size(); ++f) {
    const int n = static_cast<int>(firstCorner[f + 1] - firstCorner[f]);
    if (n == 0) continue;
    const int* e = &cornerEdges[firstEdge[f]];
    tensorQuad[f] = n == 4 && faces[f].cellsU.size() == 1 && faces[f].cellsV.size() == 1 && !faces[f].layout.seams &&
                    !faces[f].layout.triangular;
    if (tensorQuad[f]) {
      join(e[0], e[2]);
      join(e[1], e[3]);
    } else {
      for (int k = 1; k < n; ++k) join(e[0], e[k]);
    }
  }
  if (parent.empty()) return;
  std::vector<double> need(parent.size(), 1.0);
  auto largest = [](const std::vector<double>& c) { return *std::max_element(c.begin(), c.end()); };
  for (size_t f = 0; f < faces.size(); ++f) {
    if (firstEdge[f] == firstEdge[f + 1]) continue;
    const int* e = &cornerEdges[firstEdge[f]];
    if (tensorQuad[f]) {
      double& nu = need[static_cast<size_t>(find(e[0]))];
      nu = std::max(nu, faces[f].cellsU[0]);
      double& nv = need[static_cast<size_t>(find(e[1]))];
      nv = std::max(nv, faces[f].cellsV[0]);
    } else {
      double& n = need[static_cast<size_t>(find(e[0]))];
      n = std::max({n, largest(faces[f].cellsU), largest(faces[f].cellsV)});
    }
  }
  for (size_t f = 0; f < faces.size(); ++f) {
    if (firstEdge[f] == firstEdge[f + 1]) continue;
    const int* e = &cornerEdges[firstEdge[f]];
    if (tensorQuad[f]) {
      faces[f].cellsU[0] = need[static_cast<size_t>(find(e[0]))];
      faces[f].cellsV[0] = need[static_cast<size_t>(find(e[1]))];
    } else {
      const double n = need[static_cast<size_t>(find(e[0]))];
      faces[f].cellsU.assign(faces[f].cellsU.size(), n);
      faces[f].cellsV.assign(faces[f].cellsV.size(), n);
    }
  }
}

double totalTriangles(const std::vector<FaceSpans>& faces) {
  double total = 0;
  for (const FaceSpans& f : faces) {
    double nu = 0, nv = 0;
    for (double c : f.cellsU) nu += c;
    for (double c : f.cellsV) nv += c;
    total += 2 * nu * nv;
  }
  return total;
}

FaceGrid makeGrid(const FaceSpans& f) {
  FaceGrid g;
  auto fill = [seams = f.layout.seams](const std::vector<double>& breaks, const std::vector<double>& cells,
                                       std::vector<double>& t, std::vector<bool>& isBreak) {
    size_t size = 1;  // one allocation each, of the exact size
    for (size_t i = 0; i + 1 < breaks.size(); ++i) size += static_cast<size_t>(cells[i]) + (seams && i > 0 ? 1 : 0);
    t.reserve(size);
    isBreak.reserve(size);
    for (size_t i = 0; i + 1 < breaks.size(); ++i) {
      if (seams && i > 0) {
        t.push_back(std::nextafter(breaks[i], -HUGE_VAL));
        isBreak.push_back(true);
      }
      const int n = static_cast<int>(cells[i]);
      for (int k = 0; k < n; ++k) {
        // Break values are copied, not computed, so knot lines carry the exact knot value.
        t.push_back(k == 0 ? breaks[i] : breaks[i] + (breaks[i + 1] - breaks[i]) * k / n);
        isBreak.push_back(k == 0);
      }
    }
    t.push_back(breaks.back());
    isBreak.push_back(true);
  };
  fill(f.layout.breaksU, f.cellsU, g.u, g.uIsBreak);
  fill(f.layout.breaksV, f.cellsV, g.v, g.vIsBreak);
  return g;
}

}  // namespace

FaceSpanLayout faceSpanLayout(const ModelFace& face) {
  const ParamDomain& d = face.domain;
  const SpanLayout spans = face.surface->spanLayout();
  FaceSpanLayout out;
  out.seams = spans.seams;
  out.triangular = face.surface->isTriangular();
  // The surface's breaks inside the face's domain (a trimmed or CAD face may use part of the surface).
  out.breaksU.reserve(spans.breaksU.size() + 2);
  out.breaksV.reserve(spans.breaksV.size() + 2);
  out.breaksU.push_back(d.u0);
  out.breaksV.push_back(d.v0);
  for (double k : spans.breaksU)
    if (k > d.u0 && k < d.u1) out.breaksU.push_back(k);
  for (double k : spans.breaksV)
    if (k > d.v0 && k < d.v1) out.breaksV.push_back(k);
  out.breaksU.push_back(d.u1);
  out.breaksV.push_back(d.v1);
  return out;
}

namespace {

// One knot span of one face to sample (planFaceGrids), and how its face is sampled.
struct SpanRef {
  size_t face, index;
  double u0, u1, v0, v1;
};
struct Sampling {
  bool ends;
  int ku, kv;
};

// Every face's span layout and sampling (in parallel, each writing its own entries), then its spans listed in
// face order.
std::vector<SpanRef> listSpans(const SurfaceModel& model, const TessellationOptions& options,
                               std::vector<FaceSpans>& faces, std::vector<Sampling>& sampling) {
  const ProgressPhase spanLayout(options.progress, "tessellating: faces", faces.size());
  parallelForShared(faces.size(), options.threads, 256, [&](size_t f) {
    FaceSpans& fs = faces[f];
    fs.layout = faceSpanLayout(model.faces[f]);
    const std::optional<NurbsData> nurbs = model.faces[f].surface->nurbsData();
    const Surface& surface = *model.faces[f].surface;
    sampling[f] = {nurbs.has_value(), samplesPerSpan(surface, nurbs, true), samplesPerSpan(surface, nurbs, false)};
    fs.bounds.resize((fs.layout.breaksU.size() - 1) * (fs.layout.breaksV.size() - 1));
    spanLayout.tick();
  });
  std::vector<SpanRef> spans;
  for (size_t f = 0; f < faces.size(); ++f) {
    const FaceSpans& fs = faces[f];
    const size_t nsu = fs.layout.breaksU.size() - 1, nsv = fs.layout.breaksV.size() - 1;
    for (size_t j = 0; j < nsv; ++j)
      for (size_t i = 0; i < nsu; ++i)
        spans.push_back({f, i + j * nsu, fs.layout.breaksU[i], fs.layout.breaksU[i + 1], fs.layout.breaksV[j],
                         fs.layout.breaksV[j + 1]});
  }
  return spans;
}

}  // namespace

GridPlan planFaceGrids(const SurfaceModel& model, const TessellationOptions& options) {
  std::vector<FaceSpans> faces(model.faces.size());
  std::vector<Sampling> sampling(faces.size());
  const std::vector<SpanRef> spans = listSpans(model, options, faces, sampling);
  std::vector<SpanSample> samples(spans.size());
  const ProgressPhase progress(options.progress, "tessellating: planning", spans.size());
  parallelForShared(spans.size(), options.threads, 16, [&](size_t k) {
    const SpanRef& s = spans[k];
    const Sampling& m = sampling[s.face];
    samples[k] = sampleSpan(model.faces[s.face], m.ends, m.ku, m.kv, s.u0, s.u1, s.v0, s.v1);
    progress.tick();
  });
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (size_t k = 0; k < spans.size(); ++k) {
    faces[spans[k].face].bounds[spans[k].index] = samples[k].bounds;
    lo = glm::min(lo, samples[k].lo);
    hi = glm::max(hi, samples[k].hi);
  }
  GridPlan plan;
  plan.bboxDiagonal = lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
  double tol = options.chordalTolerance;
  if (!(tol > 0) || !std::isfinite(tol)) tol = 1e-3 * plan.bboxDiagonal;
  if (!(tol > 0)) tol = 1e-3;  // a model collapsed to a point: any grid will do
  parallelForShared(faces.size(), options.threads, 256, [&](size_t f) {
    chooseCounts(model.faces[f], !model.faces[f].boundary.empty() && !model.edges.empty(), faces[f], tol,
                 options.maxEdgeLength);
  });
  conformSubdivisionEdges(model, faces);

  // The cap coarsens every span by the same factor; the chordal error grows like 1 / triangle count.
  const double cap = std::max<double>(static_cast<double>(options.maxTriangles), 2.0);
  const double wanted = totalTriangles(faces);
  double total = wanted;
  // Each pass lowers every count above 1 by at least one, so this ends: at or below the cap, or at one
  // cell per span.
  for (int pass = 0; total > cap; ++pass) {
    const double scale = std::sqrt(cap / total) * (pass == 0 ? 1.0 : 0.97);
    bool shrunk = false;
    for (FaceSpans& f : faces)
      for (std::vector<double>* cells : {&f.cellsU, &f.cellsV})
        for (double& c : *cells) {
          const double next = std::max(1.0, std::floor(c * scale));
          shrunk = shrunk || next < c;
          c = next;
        }
    plan.capped = true;
    total = totalTriangles(faces);
    if (!shrunk) break;
  }
  if (total > cap) {
    std::size_t spanCount = 0;
    for (const FaceSpans& f : faces) spanCount += f.cellsU.size() * f.cellsV.size();
    throw TessellationLimitError(TessellationLimitError::Limit::Triangles,
                                 "a cap of " + std::to_string(options.maxTriangles) + " triangles is below the " +
                                     std::to_string(static_cast<long long>(total)) + " of one cell per knot span (" +
                                     std::to_string(spanCount) + " spans in " + std::to_string(faces.size()) +
                                     (faces.size() == 1 ? " face)" : " faces)"));
  }
  plan.tolerance = plan.capped ? tol * wanted / total : tol;
  plan.grids.resize(faces.size());
  parallelForShared(faces.size(), options.threads, 256, [&](size_t f) { plan.grids[f] = makeGrid(faces[f]); });
  return plan;
}

}  // namespace ab
