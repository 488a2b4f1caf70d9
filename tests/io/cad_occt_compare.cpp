#include "tests/io/cad_occt_compare.h"

#include "geometry/model/attributes.h"
#include "geometry/nurbs/nurbs_surface.h"

#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <GeomLProp_SLProps.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

namespace ab::cad_test {

namespace fs = std::filesystem;

namespace {

// OCCT's writers report to stdout through the default messenger; keep test output readable.
const bool kQuiet = [] {
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  return true;
}();

}  // namespace

fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir =
      fs::temp_directory_path() / "ab_cad_tests" / (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string writeStep(const TopoDS_Shape& shape, const fs::path& path) {
  STEPControl_Writer w;
  EXPECT_EQ(w.Transfer(shape, STEPControl_AsIs), IFSelect_RetDone);
  EXPECT_EQ(w.Write(path.string().c_str()), IFSelect_RetDone);
  return path.string();
}

// mode 1: BRep (faces as entities 510/508); mode 0: trimmed surfaces (entity 144 over 128).
std::string writeIges(const TopoDS_Shape& shape, const fs::path& path, int mode) {
  IGESControl_Controller::Init();
  IGESControl_Writer w("MM", mode);
  EXPECT_TRUE(w.AddShape(shape));
  w.ComputeModel();
  EXPECT_TRUE(w.Write(path.string().c_str()));
  return path.string();
}

// The faces of the file as OpenCASCADE itself reads them (xstep.cascade.unit MM; our test files are mm).
std::vector<TopoDS_Face> occtFaces(const std::string& path) {
  const bool iges = path.ends_with(".igs") || path.ends_with(".iges");
  TopoDS_Shape shape;
  if (iges) {
    IGESControl_Reader r;
    // As io/cad_reader.cpp reads them: B-spline surfaces as written. With the default (1) the reader may
    // remove C0 knots within its tolerance, and the faces compared would not be the file's (pythonocc's
    // surf114.igs: its points move by 1e-5).
    Interface_Static::SetIVal("read.iges.bspline.continuity", 0);
    EXPECT_EQ(r.ReadFile(path.c_str()), IFSelect_RetDone);
    r.TransferRoots();
    shape = r.OneShape();
  } else {
    STEPControl_Reader r;
    EXPECT_EQ(r.ReadFile(path.c_str()), IFSelect_RetDone);
    r.TransferRoots();
    shape = r.OneShape();
  }
  std::vector<TopoDS_Face> faces;
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) faces.push_back(TopoDS::Face(e.Current()));
  return faces;
}

glm::dvec3 vec(const gp_XYZ& v) { return {v.X(), v.Y(), v.Z()}; }

// |a - b| within 1e-9 of max(|b|, scale): relative where the value is large, against the face's natural
// scale where it is near zero (a plane's curvature, the normal's small components).
void expectNear(double a, double b, double scale, const std::string& what, double tol) {
  EXPECT_LE(std::abs(a - b), tol * std::max(std::abs(b), scale)) << what << ": ours " << a << ", OCCT " << b;
}

// OpenCASCADE's own D1/D2 of a B-spline (BSplSLib) lose digits at high degree: at degree 25 its D2 point
// differs from its D0 point by 3e-9 relative (ours equals D0 to 1e-16) and its |Sv| at a corner misses the
// closed form q w_{q-1} / w_q |P_q - P_{q-1}| by 1.3e-6 (ours: 1e-12, EveryDegreeOcctReads... below). Above
// degree 12 the point is held to D0 at 1e-9 and the derivatives and curvatures to OCCT at kHighDegreeTolerance;
// the basis itself is held to the Cox-de Boor recursion at every degree (tests/geometry/nurbs).
constexpr int kOcctAccurateDegree = 12;
constexpr double kHighDegreeTolerance = 1e-4;

// Compares our face with OCCT's on a grid and at seeded random points inside the face's UV bounds. Returns the number
// of samples.
int compareFace(const ModelFace& ours, const TopoDS_Face& face, const std::string& label, double tolerance) {
  const auto nurbs = ours.surface->nurbsData();
  const bool high = nurbs && std::max(nurbs->surface->degreeU(), nurbs->surface->degreeV()) > kOcctAccurateDegree;
  const double tol = high ? kHighDegreeTolerance : tolerance;
  const Handle(Geom_Surface) s = BRep_Tool::Surface(face);  // location applied by OCCT
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  const double du = u1 - u0, dv = v1 - v0;
  EXPECT_NEAR(ours.domain.u0, u0, 1e-12 * std::max(1.0, du)) << label;
  EXPECT_NEAR(ours.domain.u1, u1, 1e-12 * std::max(1.0, du)) << label;
  EXPECT_NEAR(ours.domain.v0, v0, 1e-12 * std::max(1.0, dv)) << label;
  EXPECT_NEAR(ours.domain.v1, v1, 1e-12 * std::max(1.0, dv)) << label;
  int samples = 0;
  // A grid with the bounds, then seeded random points.
  std::vector<std::pair<double, double>> at;
  for (double fu : {0.0, 0.21, 0.5, 0.83, 1.0})
    for (double fv : {0.0, 0.34, 0.77, 1.0}) at.emplace_back(fu, fv);
  std::mt19937 rng(static_cast<unsigned>(std::hash<std::string>{}(label)));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 12; ++k) at.emplace_back(unit(rng), unit(rng));
  for (const auto& [fu, fv] : at) {
    const double u = u0 + du * fu, v = v0 + dv * fv;
    GeomLProp_SLProps p(s, u, v, 2, 1e-12);
    if (!p.IsNormalDefined() || !p.IsCurvatureDefined()) continue;  // poles: both sides give NaN/undefined
    const GeometricAttributes a = computeAttributes(ours.surface->evaluate(u, v));
    const std::string at = label + " at (" + std::to_string(u) + ", " + std::to_string(v) + ")";
    const glm::dvec3 pt = vec(p.Value().XYZ());
    const double size = std::max(glm::length(pt), 1.0);
    const glm::dvec3 p0 = vec(s->Value(u, v).XYZ());
    for (int k = 0; k < 3; ++k) expectNear(a.point[k], high ? p0[k] : pt[k], size, at + " point");
    const double d1 = std::max(p.D1U().Magnitude(), p.D1V().Magnitude());
    expectNear(a.su, p.D1U().Magnitude(), d1, at + " su", tol);
    expectNear(a.sv, p.D1V().Magnitude(), d1, at + " sv", tol);
    const double d2 = std::max({p.D2U().Magnitude(), p.D2V().Magnitude(), p.DUV().Magnitude(), d1});
    expectNear(a.suu, p.D2U().Magnitude(), d2, at + " suu", tol);
    expectNear(a.svv, p.D2V().Magnitude(), d2, at + " svv", tol);
    expectNear(a.suv, p.DUV().Magnitude(), d2, at + " suv", tol);
    for (int k = 0; k < 3; ++k) expectNear(a.normal[k], vec(p.Normal().XYZ())[k], 1.0, at + " normal", tol);
    const double kScale = std::max(std::abs(p.MaxCurvature()), std::abs(p.MinCurvature())) + 1.0 / size;
    expectNear(a.K, p.GaussianCurvature(), kScale * kScale, at + " K", tol);
    expectNear(a.H, p.MeanCurvature(), kScale, at + " H", tol);
    expectNear(a.k1, p.MaxCurvature(), kScale, at + " k1", tol);
    expectNear(a.k2, p.MinCurvature(), kScale, at + " k2", tol);
    ++samples;
  }
  return samples;
}

void compareModel(const SurfaceModel& model, const std::string& path, double tol) {
  const std::vector<TopoDS_Face> faces = occtFaces(path);
  ASSERT_EQ(model.faces.size(), faces.size());
  for (size_t i = 0; i < faces.size(); ++i)
    EXPECT_GT(compareFace(model.faces[i], faces[i], path + " face " + std::to_string(i), tol), 0);
  for (const auto& [key, value] : model.properties) EXPECT_NE(key, "skipped faces") << value;
}

const std::string* property(const SurfaceModel& m, const std::string& key) {
  for (const auto& [k, v] : m.properties)
    if (k == key) return &v;
  return nullptr;
}

}  // namespace ab::cad_test
