// Continuity across the shared B-rep edges of real STEP files (geometry/analysis/continuity_brep.cpp) against
// OpenCASCADE on the same file: one record per shared edge (the count of OCCT's edge/face map), and at the
// point each g1angle and g2jump maximum is reported, OCCT's LocalAnalysis_SurfaceContinuity built from the
// edge's own pcurves at the edge parameter of that point (G1Angle, folded to [0, 90] as OCCT does), the
// angle of OCCT's oriented face normals (which checks our orientation from the loops) and the normal
// curvatures across the edge from GeomLProp's principal curvatures (Euler's formula).
#include "geometry/analysis/continuity.h"
#include "io/cad_reader.h"

#include <gtest/gtest.h>
#include <BRepAdaptor_Curve.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <GeomAbs_Shape.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <LocalAnalysis_SurfaceContinuity.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>

#include <glm/geometric.hpp>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace ab {
namespace {

const std::string kData = AB_TEST_DATA_DIR;

glm::dvec3 toGlm(const gp_XYZ& v) { return {v.X(), v.Y(), v.Z()}; }

struct OcctFile {
  std::vector<TopoDS_Face> faces;  // TopExp_Explorer order: the model's face indices
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
};

OcctFile readOcct(const std::string& path) {
  STEPControl_Reader reader;
  EXPECT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
  reader.TransferRoots();
  const TopoDS_Shape shape = reader.OneShape();
  OcctFile f;
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) f.faces.push_back(TopoDS::Face(e.Current()));
  TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, f.edgeFaces);
  return f;
}

int faceIndex(const OcctFile& f, const TopoDS_Shape& face) {
  for (size_t i = 0; i < f.faces.size(); ++i)
    if (f.faces[i].IsSame(face)) return static_cast<int>(i);
  return -1;
}

// Pairs of face sides OCCT says share a non-degenerate edge: two distinct faces, or a seam (an edge closed
// on its face).
int occtSharedEdgePairs(const OcctFile& f) {
  int pairs = 0;
  for (int i = 1; i <= f.edgeFaces.Extent(); ++i) {
    const TopoDS_Edge& edge = TopoDS::Edge(f.edgeFaces.FindKey(i));
    if (BRep_Tool::Degenerated(edge)) continue;
    std::vector<int> faces;
    for (TopTools_ListOfShape::Iterator it(f.edgeFaces(i)); it.More(); it.Next()) {
      const int k = faceIndex(f, it.Value());
      if (std::find(faces.begin(), faces.end(), k) == faces.end()) faces.push_back(k);
    }
    for (int k : faces)
      if (BRep_Tool::IsClosed(edge, f.faces[static_cast<size_t>(k)])) ++pairs;
    pairs += static_cast<int>(faces.size() * (faces.size() - 1) / 2);
  }
  return pairs;
}

// The OCCT edge between faces a and b nearest to x, and its curve parameter there.
struct EdgeAt {
  TopoDS_Edge edge;
  double t = 0.0, distance = 1e300;
};

EdgeAt edgeNear(const OcctFile& f, int a, int b, const glm::dvec3& x) {
  EdgeAt best;
  for (TopExp_Explorer e(f.faces[static_cast<size_t>(a)], TopAbs_EDGE); e.More(); e.Next()) {
    const TopoDS_Edge& edge = TopoDS::Edge(e.Current());
    if (BRep_Tool::Degenerated(edge)) continue;
    const TopTools_ListOfShape& faces = f.edgeFaces.FindFromKey(edge);
    bool onB = false;
    for (TopTools_ListOfShape::Iterator it(faces); it.More(); it.Next()) onB = onB || it.Value().IsSame(f.faces[b]);
    if (!onB || (a == b && !BRep_Tool::IsClosed(edge, f.faces[static_cast<size_t>(a)]))) continue;
    double first = 0.0, last = 0.0;
    const Handle(Geom_Curve) c = BRep_Tool::Curve(edge, first, last);
    GeomAPI_ProjectPointOnCurve proj(gp_Pnt(x.x, x.y, x.z), c, first, last);
    if (proj.NbPoints() == 0) continue;
    if (proj.LowerDistance() < best.distance) best = {edge, proj.LowerDistanceParameter(), proj.LowerDistance()};
  }
  return best;
}

// Normal curvature of an OCCT surface at (u,v) across the direction `tangent` (Euler's formula).
double crossCurvature(const Handle(Geom_Surface) & s, double u, double v, const glm::dvec3& tangent) {
  GeomLProp_SLProps props(s, u, v, 2, 1e-12);
  EXPECT_TRUE(props.IsCurvatureDefined());
  if (props.IsUmbilic()) return props.MeanCurvature();  // every direction (planes, spheres)
  gp_Dir dmax, dmin;
  props.CurvatureDirections(dmax, dmin);
  const glm::dvec3 n = toGlm(props.Normal().XYZ());
  const glm::dvec3 w = glm::normalize(glm::cross(n, tangent));
  const double c = glm::dot(w, toGlm(dmax.XYZ()));
  return props.MaxCurvature() * c * c + props.MinCurvature() * (1.0 - c * c);
}

class CadContinuity : public ::testing::TestWithParam<const char*> {};

TEST_P(CadContinuity, SharedEdgesAgreeWithOpenCascadeAtTheReportedPoints) {
  const std::string path = kData + "/" + GetParam();
  const SurfaceModel model = readCadFileInProcess(path);
  const OcctFile occt = readOcct(path);
  ASSERT_EQ(occt.faces.size(), model.faces.size());
  const std::vector<ContinuityRecord> records = analyzeContinuity(model);
  int edges = 0, checked = 0, exactPoints = 0;
  double worstAngle = 0.0, worstCurvature = 0.0, worstOffset = 0.0, worstExact = 0.0;
  for (const ContinuityRecord& r : records) {
    if (!r.sharedEdge) continue;
    ++edges;
    EXPECT_GE(r.brepEdge, 0);
    for (int m : {kG1Angle, kG2Jump}) {
      const MeasureMaximum& mm = r.measures[m];
      const ModelFace& fa = model.faces[static_cast<size_t>(r.face)];
      const glm::dvec3 x = fa.surface->evaluate(mm.where.u, mm.where.v).p;
      EdgeAt at = edgeNear(occt, r.face, r.otherFace, x);
      // Within the edge's tolerance: the file's faces meet the edge curve only that closely.
      ASSERT_LT(at.distance, 1e-6 + 2.0 * BRep_Tool::Tolerance(at.edge)) << GetParam() << " edge " << r.brepEdge;
      const TopoDS_Face &occtA = occt.faces[static_cast<size_t>(r.face)],
                        &occtB = occt.faces[static_cast<size_t>(r.otherFace)];
      const Handle(Geom_Surface) sa = BRep_Tool::Surface(occtA), sb = BRep_Tool::Surface(occtB);
      double f = 0.0, l = 0.0;
      Handle(Geom2d_Curve) ca = BRep_Tool::CurveOnSurface(at.edge, occtA, f, l);
      // A seam's second pcurve: the edge reversed on the same face.
      Handle(Geom2d_Curve) cb =
          BRep_Tool::CurveOnSurface(r.face == r.otherFace ? TopoDS::Edge(at.edge.Reversed()) : at.edge, occtB, f, l);
      ASSERT_FALSE(ca.IsNull() || cb.IsNull());
      // OCCT's points are its pcurves at the edge parameter of our maximum (ModelEdge::t is the curve's);
      // which pcurve of a seam is ours: the one nearer our (u,v).
      at.t = mm.t;
      gp_Pnt2d pa = ca->Value(at.t), pb = cb->Value(at.t);
      if (std::hypot(pa.X() - mm.where.u, pa.Y() - mm.where.v) > std::hypot(pb.X() - mm.where.u, pb.Y() - mm.where.v))
        std::swap(ca, cb), std::swap(pa, pb);
      // Our (u,v) at t are the reader's pcurve samples interpolated (6-point Lagrange): close to OCCT's
      // pcurves at t, relative to the parameter extents. The reader samples by the 3D curve's deflection
      // (1e-5 of the model size), which does not bound a pcurve's own variation: screw.step's edge 0 has
      // 8 samples while its pcurve on the cone turns by 2.8 rad, and is off by 1.1e-5 there (cad_sample:
      // 3e-11); the direction along the edge, from the same interpolation, moves g2jump by 1.7e-5 there.
      const auto extent = [&](int face) {
        const ParamDomain& d = model.faces[static_cast<size_t>(face)].domain;
        return std::max({1.0, d.u1 - d.u0, d.v1 - d.v0});
      };
      const double offA = std::hypot(pa.X() - mm.where.u, pa.Y() - mm.where.v) / extent(r.face);
      const double offB = std::hypot(pb.X() - mm.whereOther.u, pb.Y() - mm.whereOther.v) / extent(r.otherFace);
      EXPECT_LT(std::max(offA, offB), 5e-5) << GetParam() << " edge " << r.brepEdge;
      worstOffset = std::max({worstOffset, offA, offB});
      // At the same points (ours), OCCT's G1 angle and curvatures.
      const glm::dvec2 qa(mm.where.u, mm.where.v), qb(mm.whereOther.u, mm.whereOther.v);
      LocalAnalysis_SurfaceContinuity la(sa, qa.x, qa.y, sb, qb.x, qb.y, GeomAbs_G1);
      ASSERT_TRUE(la.IsDone()) << GetParam() << " edge " << r.brepEdge;
      const double g1 = la.G1Angle() * 180.0 / M_PI;
      GeomLProp_SLProps na(sa, qa.x, qa.y, 1, 1e-12), nb(sb, qb.x, qb.y, 1, 1e-12);
      const double signA = occtA.Orientation() == TopAbs_REVERSED ? -1.0 : 1.0;
      const double signB = occtB.Orientation() == TopAbs_REVERSED ? -1.0 : 1.0;
      const double oriented =
          std::acos(std::clamp(signA * signB * na.Normal().Dot(nb.Normal()), -1.0, 1.0)) * 180.0 / M_PI;
      if (m == kG1Angle) {
        const double ours = mm.value;
        EXPECT_NEAR(std::min(ours, 180.0 - ours), g1, 1e-8) << GetParam() << " edge " << r.brepEdge;
        EXPECT_NEAR(ours, oriented, 1e-8) << GetParam() << " edge " << r.brepEdge;
        worstAngle = std::max(worstAngle, std::abs(ours - oriented));
        // And at OCCT's exact pcurve points: the interpolation moves the angle by little.
        // (OCCT refuses a parameter just outside a pcurve's range, e.g. at an edge's end.)
        LocalAnalysis_SurfaceContinuity exact(ca, cb, at.t, sa, sb, GeomAbs_G1);
        if (exact.IsDone()) {
          const double off = std::abs(std::min(ours, 180.0 - ours) - exact.G1Angle() * 180.0 / M_PI);
          EXPECT_LT(off, 1e-3) << GetParam() << " edge " << r.brepEdge;
          worstExact = std::max(worstExact, off);
          ++exactPoints;
        }
      } else {
        // The direction along the edge: OCCT's curve tangent at t, into each side's tangent plane.
        gp_Pnt p;
        gp_Vec d1;
        BRepAdaptor_Curve(at.edge).D1(at.t, p, d1);
        const glm::dvec3 tangent = glm::normalize(toGlm(d1.XYZ()));
        // Curvatures signed against the oriented normals, as ours are.
        const double jump =
            std::abs(signA * crossCurvature(sa, qa.x, qa.y, tangent) - signB * crossCurvature(sb, qb.x, qb.y, tangent));
        EXPECT_NEAR(mm.value, jump, 1e-3 * (1.0 + jump)) << GetParam() << " edge " << r.brepEdge;
        worstCurvature = std::max(worstCurvature, std::abs(mm.value - jump) / (1.0 + jump));
      }
      ++checked;
    }
  }
  EXPECT_EQ(edges, occtSharedEdgePairs(occt)) << GetParam();
  EXPECT_GT(checked, 10);
  EXPECT_GT(exactPoints, edges / 2);
  std::printf(
      "%s: %d shared edges; worst |g1angle - OCCT oriented normals| %.3g deg, |g2jump - OCCT| / (1 + |jump|) %.3g; "
      "(u,v) off OCCT's pcurves %.3g of the extent, g1angle off OCCT at its pcurve points %.3g deg\n",
      GetParam(), edges, worstAngle, worstCurvature, worstOffset, worstExact);
}

INSTANTIATE_TEST_SUITE_P(StepFiles, CadContinuity,
                         ::testing::Values("screw.step", "cad_sample.step", "face_recognition_sample_part.stp"));

}  // namespace
}  // namespace ab
