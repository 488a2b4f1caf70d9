#include "io/cad_topology.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GCPnts_TangentialDeflection.hxx>
#include <Geom2d_Curve.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>

namespace ab::cad {

std::vector<TopoDS_Face> shapeFaces(const TopoDS_Shape& shape) {
  std::vector<TopoDS_Face> faces;
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) faces.push_back(TopoDS::Face(e.Current()));
  return faces;
}

SewingTolerance sewingTolerance(const TopoDS_Shape& shape, double fileResolution) {
  double edges = 0.0;
  for (TopExp_Explorer e(shape, TopAbs_EDGE); e.More(); e.Next())
    edges = std::max(edges, BRep_Tool::Tolerance(TopoDS::Edge(e.Current())));
  double floor = 0.0;
  Bnd_Box box;
  BRepBndLib::Add(shape, box);
  if (!box.IsVoid()) floor = 1e-6 * std::sqrt(box.SquareExtent());
  SewingTolerance t{fileResolution, "file resolution"};
  if (edges > t.value) t = {edges, "largest edge tolerance"};
  if (floor > t.value) t = {floor, "1e-6 of the bounding box"};
  if (!(t.value > 0.0)) t = {1e-6, "OCCT default"};
  return t;
}

std::vector<TopoDS_Face> sewFaces(const std::vector<TopoDS_Face>& faces, double tolerance) {
  try {
    BRepBuilderAPI_Sewing sewing(tolerance);
    for (const TopoDS_Face& f : faces) sewing.Add(f);
    sewing.Perform();
    std::vector<TopoDS_Face> out;
    out.reserve(faces.size());
    for (const TopoDS_Face& f : faces) {
      // Modified() gives the sewn face (same surface, merged edges); a face it could not place stays.
      const TopoDS_Shape m = sewing.IsModified(f) ? sewing.Modified(f) : f;
      out.push_back(m.ShapeType() == TopAbs_FACE ? TopoDS::Face(m) : f);
    }
    return out;
  } catch (const Standard_Failure&) {
    return faces;
  }
}

EdgeSharing countSharedEdges(const std::vector<TopoDS_Face>& faces) {
  TopoDS_Compound compound;
  BRep_Builder builder;
  builder.MakeCompound(compound);
  for (const TopoDS_Face& f : faces) builder.Add(compound, f);
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
  TopExp::MapShapesAndAncestors(compound, TopAbs_EDGE, TopAbs_FACE, edgeFaces);
  EdgeSharing s;
  s.total = edgeFaces.Extent();
  for (int i = 1; i <= edgeFaces.Extent(); ++i) {
    const TopTools_ListOfShape& list = edgeFaces(i);
    bool shared = false;
    for (TopTools_ListOfShape::Iterator a(list); a.More() && !shared; a.Next())
      for (TopTools_ListOfShape::Iterator b(list); b.More() && !shared; b.Next()) shared = !a.Value().IsSame(b.Value());
    s.shared += shared ? 1 : 0;
    bool seam = false;
    for (TopTools_ListOfShape::Iterator a(list); a.More() && !shared && !seam; a.Next())
      seam = BRep_Tool::IsClosed(TopoDS::Edge(edgeFaces.FindKey(i)), TopoDS::Face(a.Value()));
    s.seams += seam ? 1 : 0;
  }
  return s;
}

namespace {

// Samples of the edge's 3D curve: parameters and points, ends moved onto the B-rep vertices.
bool sampleEdge(const TopoDS_Edge& edge, double deflection, ModelEdge& out) {
  double f = 0.0, l = 0.0;
  out.degenerate = BRep_Tool::Degenerated(edge);
  TopoDS_Vertex first, last;
  TopExp::Vertices(edge, first, last);  // orientation-independent: along the curve's parameter
  if (out.degenerate || BRep_Tool::Curve(edge, f, l).IsNull()) {
    if (first.IsNull()) return false;
    // No 3D curve: its place is its vertex; the pcurve is sampled evenly (tessellation picks among them).
    BRep_Tool::Range(edge, f, l);
    const gp_Pnt p = BRep_Tool::Pnt(first);
    constexpr int kSegments = 64;
    for (int i = 0; i <= kSegments; ++i) {
      out.t.push_back(f + (l - f) * i / kSegments);
      out.points.emplace_back(p.X(), p.Y(), p.Z());
    }
    out.degenerate = true;
    return true;
  }
  BRepAdaptor_Curve curve(edge);
  GCPnts_TangentialDeflection sampler(curve, 0.05, deflection, 8);
  const int n = sampler.NbPoints();
  if (n < 2) return false;
  for (int i = 1; i <= n; ++i) {
    const gp_Pnt p = sampler.Value(i);
    out.t.push_back(sampler.Parameter(i));
    out.points.emplace_back(p.X(), p.Y(), p.Z());
  }
  if (!first.IsNull()) {
    const gp_Pnt a = BRep_Tool::Pnt(first);
    out.points.front() = {a.X(), a.Y(), a.Z()};
  }
  if (!last.IsNull()) {
    const gp_Pnt b = BRep_Tool::Pnt(last);
    out.points.back() = {b.X(), b.Y(), b.Z()};
  }
  return true;
}

// The pcurve of `edge` (oriented as it bounds `face`) at the edge's sample parameters; nullopt without one.
std::optional<std::vector<glm::dvec2>> pcurveSamples(const TopoDS_Edge& edge, const TopoDS_Face& face,
                                                     const ModelEdge& sampled) {
  double f = 0.0, l = 0.0;
  const Handle(Geom2d_Curve) c = BRep_Tool::CurveOnSurface(edge, face, f, l);
  if (c.IsNull()) return std::nullopt;
  // Same-parameter edges (the norm after reading and sewing) share the 3D curve's parameter; otherwise
  // the ranges are mapped linearly.
  double a = f, b = l;
  if (!BRep_Tool::SameParameter(edge)) BRep_Tool::Range(edge, a, b);
  std::vector<glm::dvec2> uv;
  uv.reserve(sampled.t.size());
  for (double t : sampled.t) {
    const double s = b > a ? f + (t - a) / (b - a) * (l - f) : t;
    const gp_Pnt2d p = c->Value(std::clamp(s, std::min(f, l), std::max(f, l)));
    uv.emplace_back(p.X(), p.Y());
  }
  return uv;
}

}  // namespace

double edgeSampleDeflection(const std::vector<TopoDS_Face>& faces) {
  Bnd_Box box;
  for (const TopoDS_Face& f : faces) BRepBndLib::Add(f, box);
  const double diagonal = box.IsVoid() ? 0.0 : std::sqrt(box.SquareExtent());
  return diagonal > 0.0 ? 1e-5 * diagonal : 1e-7;
}

void buildEdgeTopology(const std::vector<TopoDS_Face>& faces, const std::vector<bool>& converted, double deflection,
                       SurfaceModel& model) {
  TopTools_IndexedMapOfShape edgeIndex;            // IsSame: orientation-independent
  std::vector<int> modelEdgeOf;                    // per edgeIndex entry: index into model.edges, -1 unusable
  std::map<std::tuple<int, int, int>, int> useOf;  // (model edge, face, orientation) -> use
  for (std::size_t k = 0; k < faces.size() && k < model.faces.size(); ++k) {
    if (!converted[k]) continue;
    const TopoDS_Face& face = faces[k];
    std::vector<std::vector<LoopEdge>> loops;
    bool complete = true;
    try {
      for (TopExp_Explorer w(face, TopAbs_WIRE); w.More() && complete; w.Next()) {
        std::vector<LoopEdge> loop;
        for (BRepTools_WireExplorer e(TopoDS::Wire(w.Current()), face); e.More(); e.Next()) {
          const TopoDS_Edge& edge = e.Current();
          const int slot = edgeIndex.Add(edge.Oriented(TopAbs_FORWARD)) - 1;
          if (slot >= static_cast<int>(modelEdgeOf.size())) {
            ModelEdge me;
            const bool ok = sampleEdge(TopoDS::Edge(edge.Oriented(TopAbs_FORWARD)), deflection, me);
            modelEdgeOf.push_back(ok ? static_cast<int>(model.edges.size()) : -1);
            if (ok) model.edges.push_back(std::move(me));
          }
          const int me = modelEdgeOf[static_cast<std::size_t>(slot)];
          if (me < 0) {
            complete = false;
            break;
          }
          const bool reversed = edge.Orientation() == TopAbs_REVERSED;
          const auto key = std::make_tuple(me, static_cast<int>(k), static_cast<int>(edge.Orientation()));
          auto it = useOf.find(key);
          if (it == useOf.end()) {
            std::optional<std::vector<glm::dvec2>> uv = pcurveSamples(edge, face, model.edges[me]);
            if (!uv) {
              complete = false;
              break;
            }
            ModelEdge& target = model.edges[static_cast<std::size_t>(me)];
            it = useOf.emplace(key, static_cast<int>(target.uses.size())).first;
            target.uses.push_back({static_cast<int>(k), std::move(*uv)});
          }
          loop.push_back({me, it->second, reversed});
        }
        if (loop.empty()) complete = false;
        loops.push_back(std::move(loop));
      }
    } catch (const Standard_Failure&) {
      complete = false;
    }
    if (complete) model.faces[k].boundary = std::move(loops);
  }
}

}  // namespace ab::cad
