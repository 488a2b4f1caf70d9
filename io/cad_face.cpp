#include "io/cad_face.h"

#include "base/input_error.h"
#include "geometry/nurbs/offset_surface.h"
#include "geometry/nurbs/reparam_nurbs_surface.h"

#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Geom2dAdaptor_Curve.hxx>
#include <Geom2d_Curve.hxx>
#include <GeomConvert.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_ConicalSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_ElementarySurface.hxx>
#include <Geom_OffsetSurface.hxx>
#include <Geom_Plane.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_SphericalSurface.hxx>
#include <Geom_SurfaceOfLinearExtrusion.hxx>
#include <Geom_SurfaceOfRevolution.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Ax3.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

namespace ab::cad {
namespace {

// Pcurves that are not lines are sampled with this many segments per edge: enough for the even-odd
// inside test and for tessellation seeds; exact UV trimming is not the goal of these polylines.
constexpr int kEdgeSegments = 32;
// Relative tolerance of the check that our surface reproduces OpenCASCADE's at the face's samples.
constexpr double kMatchTolerance = 1e-9;

Handle(Geom_Surface) withoutTrim(Handle(Geom_Surface) s) {
  while (auto t = Handle(Geom_RectangularTrimmedSurface)::DownCast(s)) s = t->BasisSurface();
  return s;
}

// Copies a non-periodic Geom_BSplineSurface; knots are shifted by (du, dv), which relabels a periodic
// surface's unrolled period to the one the face uses.
std::shared_ptr<const NurbsSurface> toNurbs(const Geom_BSplineSurface& b, double du, double dv) {
  const int nu = b.NbUPoles(), nv = b.NbVPoles();
  TColStd_Array1OfReal fu(1, nu + b.UDegree() + 1), fv(1, nv + b.VDegree() + 1);
  b.UKnotSequence(fu);
  b.VKnotSequence(fv);
  std::vector<double> ku, kv;
  for (int i = fu.Lower(); i <= fu.Upper(); ++i) ku.push_back(fu(i) + du);
  for (int i = fv.Lower(); i <= fv.Upper(); ++i) kv.push_back(fv(i) + dv);
  std::vector<glm::dvec3> points;
  std::vector<double> weights;
  const bool rational = b.IsURational() || b.IsVRational();
  for (int j = 1; j <= nv; ++j)
    for (int i = 1; i <= nu; ++i) {
      const gp_Pnt p = b.Pole(i, j);
      points.emplace_back(p.X(), p.Y(), p.Z());
      if (rational) weights.push_back(b.Weight(i, j));
    }
  return std::make_shared<NurbsSurface>(b.UDegree(), b.VDegree(), std::move(ku), std::move(kv), nu, nv, points,
                                        weights);
}

// Makes direction u (or v) of `b` non-periodic such that its parameter range, shifted by a whole number
// of periods (returned in `shift`), covers [lo, hi]. Tries every knot as the origin of the period, so a
// face across the surface's seam works too. SetUOrigin and SetUNotPeriodic only relabel and re-express
// the same spline, so the parameterization is unchanged. Returns null when no knot origin covers [lo, hi].
Handle(Geom_BSplineSurface)
    unrollAtKnots(const Handle(Geom_BSplineSurface) & b, bool uDir, double lo, double hi, double& shift) {
  shift = 0.0;
  if (!(uDir ? b->IsUPeriodic() : b->IsVPeriodic())) return b;
  const double period = uDir ? b->UPeriod() : b->VPeriod(), tol = 1e-9 * period;
  const int knots = uDir ? b->NbUKnots() : b->NbVKnots();
  for (int origin = 1; origin <= knots; ++origin) {
    Handle(Geom_BSplineSurface) c = Handle(Geom_BSplineSurface)::DownCast(b->Copy());
    if (uDir) {
      if (origin > 1) c->SetUOrigin(origin);
      c->SetUNotPeriodic();
    } else {
      if (origin > 1) c->SetVOrigin(origin);
      c->SetVNotPeriodic();
    }
    double u0, u1, v0, v1;
    c->Bounds(u0, u1, v0, v1);
    const double a = uDir ? u0 : v0, z = uDir ? u1 : v1;
    const double n = std::floor((lo - a + tol) / period);
    if (lo >= a + n * period - tol && hi <= z + n * period + tol) {
      shift = n * period;
      return c;
    }
  }
  return {};
}

// unrollAtKnots, and where no knot starts a period that holds the face (a periodic spline with few knots,
// e.g. one span of degree 12 whose face crosses the seam), first a knot inserted at the face's start: knot
// insertion keeps the surface exactly (P&T A5.3), so the conversion stays exact.
Handle(Geom_BSplineSurface)
    unrollDirection(const Handle(Geom_BSplineSurface) & b, bool uDir, double lo, double hi, double& shift) {
  if (Handle(Geom_BSplineSurface) c = unrollAtKnots(b, uDir, lo, hi, shift); !c.IsNull()) return c;
  const double period = uDir ? b->UPeriod() : b->VPeriod();
  const double first = uDir ? b->UKnot(1) : b->VKnot(1);
  const double at = first + (lo - first) - std::floor((lo - first) / period) * period;  // lo in the first period
  Handle(Geom_BSplineSurface) c = Handle(Geom_BSplineSurface)::DownCast(b->Copy());
  if (uDir)
    c->InsertUKnot(at, 1, 1e-12 * period);
  else
    c->InsertVKnot(at, 1, 1e-12 * period);
  return unrollAtKnots(c, uDir, lo, hi, shift);
}

struct Rect {
  double u0, u1, v0, v1;
};

// Largest distance between OpenCASCADE's surface and ours at a grid over the face's bounds, relative to
// the size of the sampled points. Fractions avoid the midpoints and ends where the half-angle map and
// the identity agree. `undefinedNormals`: an offset surface, NaN where its basis's normal is undefined (poles);
// such points are left out; NaN when that leaves none.
double relativeMismatch(const Geom_Surface& occt, const Surface& ours, const Rect& r, bool undefinedNormals = false) {
  constexpr double kFractions[] = {0.0, 0.13, 0.37, 0.61, 0.89, 1.0};
  double worst = 0.0, size = 0.0;
  int compared = 0;
  for (double fu : kFractions)
    for (double fv : kFractions) {
      const double u = r.u0 + (r.u1 - r.u0) * fu, v = r.v0 + (r.v1 - r.v0) * fv;
      const glm::dvec3 q = ours.evaluate(u, v).p;
      if (undefinedNormals && std::isnan(q.x + q.y + q.z)) continue;
      const gp_Pnt p = occt.Value(u, v);
      ++compared;
      if (!std::isfinite(q.x + q.y + q.z)) return INFINITY;
      worst = std::max(worst, glm::length(q - glm::dvec3(p.X(), p.Y(), p.Z())));
      size = std::max({size, std::abs(p.X()), std::abs(p.Y()), std::abs(p.Z())});
    }
  return compared == 0 ? NAN : worst / std::max(size, 1e-300);
}

// The parameter maps that make `nurbs` reproduce `occt` at native (u,v): identity where GeomConvert kept
// the parameter, the half-angle map where it put a circle's tangent-half-angle parameter in a span.
std::shared_ptr<const Surface> matchParameterization(const Geom_Surface& occt,
                                                     std::shared_ptr<const NurbsSurface> nurbs, const Rect& r,
                                                     bool& angular, double& mismatch) {
  auto halfAngle = [](const std::vector<double>& breaks) -> std::optional<ParamMap> {
    try {
      return ParamMap::halfAngle(breaks);
    } catch (const GeometryError&) {
      return std::nullopt;
    }
  };
  mismatch = relativeMismatch(occt, *nurbs, r);
  angular = false;
  if (mismatch <= kMatchTolerance) return nurbs;
  const std::optional<ParamMap> au = halfAngle(nurbs->spanBreaksU()), av = halfAngle(nurbs->spanBreaksV());
  const std::pair<const std::optional<ParamMap>*, const std::optional<ParamMap>*> tries[] = {
      {&au, nullptr}, {nullptr, &av}, {&au, &av}};
  for (const auto& [mu, mv] : tries) {
    if ((mu && !*mu) || (mv && !*mv)) continue;
    auto s = std::make_shared<ReparamNurbsSurface>(nurbs, mu ? **mu : ParamMap::identity(),
                                                   mv ? **mv : ParamMap::identity());
    const double m = relativeMismatch(occt, *s, r);
    mismatch = std::min(mismatch, m);
    if (m <= kMatchTolerance) {
      angular = true;
      return s;
    }
  }
  return nullptr;
}

double signedArea(const std::vector<glm::dvec2>& p) {
  double a = 0.0;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) a += (p[j].x - p[i].x) * (p[j].y + p[i].y);
  return 0.5 * a;
}

void appendEdge(const TopoDS_Edge& edge, const TopoDS_Face& face, std::vector<glm::dvec2>& out) {
  double f = 0.0, l = 0.0;
  const Handle(Geom2d_Curve) c = BRep_Tool::CurveOnSurface(edge, face, f, l);
  if (c.IsNull()) return;
  const int n = Geom2dAdaptor_Curve(c, f, l).GetType() == GeomAbs_Line ? 1 : kEdgeSegments;
  const bool reversed = edge.Orientation() == TopAbs_REVERSED;
  // The end point is the next edge's start, so each edge contributes its first n points.
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / n, t = reversed ? l + (f - l) * s : f + (l - f) * s;
    const gp_Pnt2d p = c->Value(t);
    out.emplace_back(p.X(), p.Y());
  }
}

bool onRectangleBoundary(const std::vector<glm::dvec2>& loop, const Rect& r) {
  const double tu = 1e-9 * std::max(r.u1 - r.u0, 1.0), tv = 1e-9 * std::max(r.v1 - r.v0, 1.0);
  return std::all_of(loop.begin(), loop.end(), [&](const glm::dvec2& p) {
    return std::abs(p.x - r.u0) <= tu || std::abs(p.x - r.u1) <= tu || std::abs(p.y - r.v0) <= tv ||
           std::abs(p.y - r.v1) <= tv;
  });
}

// The face's wires as UV polylines, outer loop counter-clockwise, holes clockwise (OpenCASCADE's wire
// orientation depends on the face's; the signed area does not). A single loop along the bounds rectangle
// is the natural boundary: no trims.
std::vector<TrimLoop> boundaryLoops(const TopoDS_Face& face, const Rect& r) {
  std::vector<TrimLoop> loops;
  const TopoDS_Wire outer = BRepTools::OuterWire(face);
  for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next()) {
    const TopoDS_Wire& wire = TopoDS::Wire(w.Current());
    TrimLoop loop;
    loop.outer = wire.IsSame(outer);
    for (BRepTools_WireExplorer e(wire, face); e.More(); e.Next()) appendEdge(e.Current(), face, loop.uv);
    if (loop.uv.empty())  // the wire explorer gives up on non-manifold wires: take stored edge order
      for (TopExp_Explorer e(wire, TopAbs_EDGE); e.More(); e.Next())
        appendEdge(TopoDS::Edge(e.Current()), face, loop.uv);
    if (loop.uv.size() < 3) continue;
    if ((signedArea(loop.uv) > 0.0) != loop.outer) std::reverse(loop.uv.begin(), loop.uv.end());
    loops.push_back(std::move(loop));
  }
  if (loops.size() == 1 && onRectangleBoundary(loops[0].uv, r)) loops.clear();
  return loops;
}

// Clamps the face's bounds into the surface's own range in directions that are not periodic (bounds
// from pcurve boxes can overshoot it slightly).
Rect clampedBounds(const TopoDS_Face& face, const Geom_Surface& basis) {
  Rect r{};
  BRepTools::UVBounds(face, r.u0, r.u1, r.v0, r.v1);
  double a0, a1, b0, b1;
  basis.Bounds(a0, a1, b0, b1);
  if (!basis.IsUPeriodic()) r.u0 = std::max(r.u0, a0), r.u1 = std::min(r.u1, a1);
  if (!basis.IsVPeriodic()) r.v0 = std::max(r.v0, b0), r.v1 = std::min(r.v1, b1);
  // In periodic directions, a start a rounding error off a whole period and a range a rounding error
  // over one period are both snapped: the conversions reject ranges over a period.
  auto snap = [](double& lo, double& hi, double period) {
    const double eps = 1e-9 * period, whole = std::round(lo / period) * period + 0.0;  // + 0.0: no -0
    const double range = std::min(hi - lo, hi - lo > period + eps ? hi - lo : period);
    if (std::abs(lo - whole) <= eps) lo = whole;
    hi = lo + range;
  };
  if (basis.IsUPeriodic()) snap(r.u0, r.u1, basis.UPeriod());
  if (basis.IsVPeriodic()) snap(r.v0, r.v1, basis.VPeriod());
  return r;
}

// The surface turned about its axis by `angle`, so that its native u = angle is its new u = 0, or null
// when it is not a periodic surface of revolution. Needed because OpenCASCADE converts a trimmed full
// circle by cutting its periodic conversion (spans from u = 0 in steps of 2 pi / 3) at the trim, which
// leaves spans that the half-angle map cannot describe; from u = 0 every span is a whole arc.
Handle(Geom_Surface) turnedToStart(const Handle(Geom_Surface) & basis, double angle) {
  if (auto e = Handle(Geom_ElementarySurface)::DownCast(basis); !e.IsNull() && e->IsUPeriodic()) {
    Handle(Geom_ElementarySurface) c = Handle(Geom_ElementarySurface)::DownCast(e->Copy());
    gp_Ax3 ax = c->Position();
    ax.Rotate(ax.Axis(), ax.Direct() ? angle : -angle);  // u runs from X towards Y, whichever way Y points
    c->SetPosition(ax);
    return c;
  }
  if (auto r = Handle(Geom_SurfaceOfRevolution)::DownCast(basis); !r.IsNull()) {
    Handle(Geom_SurfaceOfRevolution) c = Handle(Geom_SurfaceOfRevolution)::DownCast(r->Copy());
    c->SetBasisCurve(Handle(Geom_Curve)::DownCast(r->BasisCurve()->Rotated(r->Axis(), angle)));
    return c;
  }
  return {};
}

// A surface that is not an offset in native parameters over r, or null with `why`.
std::shared_ptr<const Surface> convertBasis(const Handle(Geom_Surface) & located, const Rect& r, bool& angular,
                                            std::string& why) {
  const Handle(Geom_Surface) basis = withoutTrim(located);
  Handle(Geom_BSplineSurface) b = Handle(Geom_BSplineSurface)::DownCast(basis);
  double du = 0.0, dv = 0.0;
  if (b.IsNull()) {
    // Trimmed to the face first: the conversion then covers exactly the face's range. A periodic trim is
    // normalized into the first period, so its start tells the shift back to the face's parameters.
    const Handle(Geom_Surface) turned = turnedToStart(basis, r.u0);
    const double uStart = turned.IsNull() ? r.u0 : 0.0;
    Handle(Geom_RectangularTrimmedSurface) trimmed = new Geom_RectangularTrimmedSurface(
        turned.IsNull() ? basis : turned, uStart, uStart + (r.u1 - r.u0), r.v0, r.v1);
    double a0, a1, b0, b1;
    trimmed->Bounds(a0, a1, b0, b1);
    du = r.u0 - a0;
    dv = r.v0 - b0;
    b = GeomConvert::SurfaceToBSplineSurface(trimmed);
    // A full circle comes back periodic over exactly the trimmed range.
    if (b->IsUPeriodic()) b->SetUNotPeriodic();
    if (b->IsVPeriodic()) b->SetVNotPeriodic();
  } else {
    double su = 0.0, sv = 0.0;
    b = unrollDirection(b, true, r.u0, r.u1, su);
    if (!b.IsNull()) b = unrollDirection(b, false, r.v0, r.v1, sv);
    if (b.IsNull()) {
      why = "face bounds span more than one period of the periodic surface";
      return nullptr;
    }
    du = su;
    dv = sv;
  }
  double mismatch = 0.0;
  std::shared_ptr<const Surface> s = matchParameterization(*basis, toNurbs(*b, du, dv), r, angular, mismatch);
  if (!s) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "its NURBS form does not reproduce the surface in native (u,v) (relative "
                  "deviation %.3g; GeomConvert approximates or reparameterizes it)",
                  mismatch);
    why = buf;
  }
  return s;
}

// Surface in native parameters over r, or null with `why`. An offset (Geom_OffsetSurface, nested ones and
// rectangular trims between them included: their distances add up) becomes an OffsetSurface of its basis's exact
// conversion, evaluated exactly from the basis (kernels/offset_eval.h), never GeomConvert's approximation.
std::shared_ptr<const Surface> convertSurface(const Handle(Geom_Surface) & located, const Rect& r, bool& angular,
                                              std::string& why) {
  Handle(Geom_Surface) basis = withoutTrim(located);
  double distance = 0.0;
  bool offset = false;
  while (auto o = Handle(Geom_OffsetSurface)::DownCast(basis)) {
    distance += o->Offset();
    basis = withoutTrim(o->BasisSurface());
    offset = true;
  }
  if (!offset) return convertBasis(located, r, angular, why);
  std::shared_ptr<const Surface> inner = convertBasis(basis, r, angular, why);
  if (!inner) {
    why = "the basis (" + surfaceTypeName(basis) + ") of the offset surface: " + why;
    return nullptr;
  }
  auto s = std::make_shared<OffsetSurface>(std::move(inner), distance);
  const double mismatch = relativeMismatch(*withoutTrim(located), *s, r, true);
  if (std::isnan(mismatch)) {
    why = "the basis of the offset surface has no normal at any sample (Su x Sv = 0)";
    return nullptr;
  }
  if (!(mismatch <= kMatchTolerance)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the offset of its basis surface deviates from OpenCASCADE's by %.3g (relative)",
                  mismatch);
    why = buf;
    return nullptr;
  }
  return s;
}

}  // namespace

std::string surfaceTypeName(const Handle(Geom_Surface) & surface) {
  const Handle(Geom_Surface) s = withoutTrim(surface);
  if (s.IsNull()) return "none";
  if (s->IsKind(STANDARD_TYPE(Geom_BSplineSurface))) return "bspline";
  if (s->IsKind(STANDARD_TYPE(Geom_BezierSurface))) return "bezier";
  if (s->IsKind(STANDARD_TYPE(Geom_Plane))) return "plane";
  if (s->IsKind(STANDARD_TYPE(Geom_CylindricalSurface))) return "cylinder";
  if (s->IsKind(STANDARD_TYPE(Geom_ConicalSurface))) return "cone";
  if (s->IsKind(STANDARD_TYPE(Geom_SphericalSurface))) return "sphere";
  if (s->IsKind(STANDARD_TYPE(Geom_ToroidalSurface))) return "torus";
  if (s->IsKind(STANDARD_TYPE(Geom_SurfaceOfRevolution))) return "revolution";
  if (s->IsKind(STANDARD_TYPE(Geom_SurfaceOfLinearExtrusion))) return "extrusion";
  if (s->IsKind(STANDARD_TYPE(Geom_OffsetSurface))) return "offset";
  return s->DynamicType()->Name();
}

Handle(Geom_Surface) locatedSurface(const TopoDS_Face& face) {
  TopLoc_Location loc;
  const Handle(Geom_Surface) s = BRep_Tool::Surface(face, loc);
  if (s.IsNull() || loc.IsIdentity()) return s;
  return Handle(Geom_Surface)::DownCast(s->Transformed(loc.Transformation()));
}

FaceConversion convertFace(const TopoDS_Face& face) {
  FaceConversion out;
  try {
    const Handle(Geom_Surface) located = locatedSurface(face);
    out.type = surfaceTypeName(located);
    if (located.IsNull()) {
      out.skipReason = "the face has no surface";
      return out;
    }
    const Rect r = clampedBounds(face, *withoutTrim(located));
    out.face.domain = {r.u0, r.u1, r.v0, r.v1};
    if (!(r.u1 > r.u0 && r.v1 > r.v0)) {
      out.skipReason = "empty UV bounds";
      return out;
    }
    out.face.surface = convertSurface(located, r, out.angular, out.skipReason);
    if (out.face.surface) out.face.trims = boundaryLoops(face, r);
  } catch (const Standard_Failure& e) {
    out.face.surface = nullptr;
    out.skipReason = std::string("OpenCASCADE: ") + e.GetMessageString();
  } catch (const std::exception& e) {  // NurbsSurface rejects e.g. degrees above kMaxNurbsDegree
    out.face.surface = nullptr;
    out.skipReason = e.what();
  }
  return out;
}

}  // namespace ab::cad
