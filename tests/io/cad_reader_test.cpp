// IGES/STEP import: shapes built with OpenCASCADE, written with its writers, read with readCadFile, and
// every face compared with OpenCASCADE's own evaluation (GeomLProp_SLProps on BRep_Tool::Surface of the
// same face of the same file, re-read with OCCT's reader) in world coordinates: bounds, point,
// derivative magnitudes, normal, K, H, k1, k2 to 1e-9 relative. In-memory faces test the conversion
// cases a file round trip cannot produce (periodic B-splines, faces across a seam).
#include "io/cad_reader.h"
#include "base/input_error.h"
#include "geometry/model/attributes.h"
#include "geometry/nurbs/reparam_nurbs_surface.h"
#include "io/cad_face.h"
#include "io/model_loader.h"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_OffsetSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_SurfaceOfLinearExtrusion.hxx>
#include <Geom_SurfaceOfRevolution.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Ax1.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Pln.hxx>
#include <gp_Torus.hxx>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <vector>

namespace ab {
namespace {

namespace fs = std::filesystem;

// OCCT's writers report to stdout through the default messenger; keep test output readable.
const bool kQuiet = [] {
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  return true;
}();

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
std::string writeIges(const TopoDS_Shape& shape, const fs::path& path, int mode = 1) {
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
void expectNear(double a, double b, double scale, const std::string& what, double tol = 1e-9) {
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
int compareFace(const ModelFace& ours, const TopoDS_Face& face, const std::string& label) {
  const auto nurbs = ours.surface->nurbsData();
  const bool high = nurbs && std::max(nurbs->surface->degreeU(), nurbs->surface->degreeV()) > kOcctAccurateDegree;
  const double tol = high ? kHighDegreeTolerance : 1e-9;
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

void compareModel(const SurfaceModel& model, const std::string& path) {
  const std::vector<TopoDS_Face> faces = occtFaces(path);
  ASSERT_EQ(model.faces.size(), faces.size());
  for (size_t i = 0; i < faces.size(); ++i)
    EXPECT_GT(compareFace(model.faces[i], faces[i], path + " face " + std::to_string(i)), 0);
  for (const auto& [key, value] : model.properties) EXPECT_NE(key, "skipped faces") << value;
}

const std::string* property(const SurfaceModel& m, const std::string& key) {
  for (const auto& [k, v] : m.properties)
    if (k == key) return &v;
  return nullptr;
}

// A rational bicubic patch on [0,2] x [1,3] with interior knots, weights != 1: the "trimmed rational
// B-spline face" once a cylinder has cut a hole into it.
Handle(Geom_BSplineSurface) rationalPatch() {
  TColgp_Array2OfPnt poles(1, 5, 1, 4);
  TColStd_Array2OfReal weights(1, 5, 1, 4);
  for (int i = 1; i <= 5; ++i)
    for (int j = 1; j <= 4; ++j) {
      poles(i, j) = gp_Pnt(i * 2.0, j * 2.5, std::sin(i * 1.3) * std::cos(j * 0.7) * 2.0);
      weights(i, j) = 1.0 + 0.3 * ((i + 2 * j) % 3);
    }
  TColStd_Array1OfReal ku(1, 3), kv(1, 2);
  TColStd_Array1OfInteger mu(1, 3), mv(1, 2);
  ku(1) = 0.0, ku(2) = 0.8, ku(3) = 2.0, mu(1) = 4, mu(2) = 1, mu(3) = 4;
  kv(1) = 1.0, kv(2) = 3.0, mv(1) = 4, mv(2) = 4;
  return new Geom_BSplineSurface(poles, weights, ku, kv, mu, mv, 3, 3);
}

TopoDS_Shape trimmedRationalFace() {
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(rationalPatch(), 1e-7);
  const TopoDS_Shape tool = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(5, 6, -10), gp::DZ()), 1.5, 20.0).Shape();
  return BRepAlgoAPI_Cut(face, tool).Shape();
}

// Several solids (planes, cylinders, cones, spheres, tori) in one compound, some of them moved by a
// rotation and translation so their faces carry a location.
TopoDS_Shape analyticShapes() {
  gp_Trsf move;
  move.SetRotation(gp_Ax1(gp_Pnt(1, 2, 3), gp_Dir(1, 1, 0.5)), 0.7);
  gp_Trsf shift;
  shift.SetTranslation(gp_Vec(10, -4, 2));
  move = shift * move;
  TopoDS_Compound c;
  BRep_Builder b;
  b.MakeCompound(c);
  b.Add(c, BRepPrimAPI_MakeBox(gp_Pnt(-1, -2, -3), 2.0, 3.0, 4.0).Shape());
  b.Add(c, BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(5, 0, 0), gp_Dir(0, 1, 1)), 1.5, 4.0).Shape().Moved(move));
  b.Add(c, BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(-5, 0, 0), gp::DZ()), 2.0, 0.5, 3.0, 4.0).Shape());
  b.Add(c, BRepPrimAPI_MakeSphere(gp_Pnt(0, 8, 0), 2.5).Shape().Moved(move));
  b.Add(c, BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(0, -8, 0), gp::DX()), 3.0, 1.0, 5.0).Shape());
  return c;
}

TEST(CadReader, StepTrimmedRationalBSplineFace) {
  const std::string path = writeStep(trimmedRationalFace(), scratch() / "patch.step");
  const SurfaceModel m = readCadFile(path);
  ASSERT_EQ(m.faces.size(), 1u);
  const std::optional<NurbsData> data = m.faces[0].surface->nurbsData();
  ASSERT_TRUE(data);
  EXPECT_TRUE(data->mapBreaksU.empty() && data->mapBreaksV.empty());  // copied, not reparameterized
  const NurbsSurface* n = data->surface;
  EXPECT_TRUE(n->isRational());
  EXPECT_EQ(n->degreeU(), 3);
  EXPECT_EQ(n->countU(), 5);
  EXPECT_EQ(n->knotsU(), (std::vector<double>{0, 0, 0, 0, 0.8, 2, 2, 2, 2}));
  ASSERT_EQ(m.faces[0].trims.size(), 2u);  // outer boundary and the hole
  EXPECT_NE(m.faces[0].trims[0].outer, m.faces[0].trims[1].outer);
  EXPECT_EQ(m.faces[0].name, "bspline");
  EXPECT_EQ(m.lengthUnit, "mm");
  compareModel(m, path);
}

TEST(CadReader, IgesTrimmedRationalBSplineFace) {
  const std::string path = writeIges(trimmedRationalFace(), scratch() / "patch.igs");
  const SurfaceModel m = readCadFile(path);
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_EQ(m.faces[0].trims.size(), 2u);
  EXPECT_EQ(*property(m, "format"), "IGES");
  compareModel(m, path);
}

TEST(CadReader, IgesKeepsC0BSplineSurfacesWhole) {
  // A full-multiplicity interior knot (C0 in the representation, smooth in the geometry) must come back
  // as written, through IGES trimmed-surface entities (144 over 128).
  Handle(Geom_BSplineSurface) s = rationalPatch();
  s->IncreaseUMultiplicity(2, 3);
  const std::string path = writeIges(BRepBuilderAPI_MakeFace(s, 1e-7).Face(), scratch() / "c0.igs", 0);
  const SurfaceModel m = readCadFile(path);
  ASSERT_EQ(m.faces.size(), 1u);
  ASSERT_TRUE(m.faces[0].surface->nurbsData());
  const NurbsSurface* n = m.faces[0].surface->nurbsData()->surface;
  EXPECT_EQ(n->knotsU(), (std::vector<double>{0, 0, 0, 0, 0.8, 0.8, 0.8, 2, 2, 2, 2}));
  compareModel(m, path);
}

TEST(CadReader, StepAndIgesAnalyticSolidsWithLocations) {
  const fs::path dir = scratch();
  for (const std::string& path :
       {writeStep(analyticShapes(), dir / "solids.stp"), writeIges(analyticShapes(), dir / "solids.iges")}) {
    SCOPED_TRACE(path);
    const SurfaceModel m = loadModel(path);
    EXPECT_EQ(m.faces.size(), 6u + 3u + 5u + 1u + 3u);  // box, cylinder, cone and torus sectors, sphere
    EXPECT_NE(property(m, "angular parameters"), nullptr);
    compareModel(m, path);
  }
}

// IGES trimmed surfaces (the writer's face mode 0: entities 144, no topology) carry no shared edges; the
// reader sews them (file resolution as tolerance) and must recover the edge sharing that the STEP file of
// the same solids states explicitly.
TEST(CadReader, IgesIsSewnToTheTopologyOfTheSameStep) {
  const fs::path dir = scratch();
  const SurfaceModel step = loadModel(writeStep(analyticShapes(), dir / "solids.stp"));
  const SurfaceModel iges = loadModel(writeIges(analyticShapes(), dir / "solids.iges", 0));
  ASSERT_NE(property(step, "shared edges"), nullptr);
  ASSERT_NE(property(iges, "shared edges"), nullptr);
  ASSERT_NE(property(iges, "sewing"), nullptr);
  EXPECT_EQ(property(step, "sewing"), nullptr);
  const int shared = std::stoi(*property(step, "shared edges"));
  EXPECT_GE(shared, 12);  // the box alone has 12 edges between two faces
  EXPECT_EQ(std::stoi(*property(iges, "shared edges")), shared) << *property(iges, "shared edges");
  const std::string& sewing = *property(iges, "sewing");
  EXPECT_EQ(sewing.substr(sewing.rfind(' ') + 1), "0") << "trimmed surfaces share nothing before sewing: " << sewing;
  EXPECT_NE(sewing.find("tolerance "), std::string::npos) << sewing;
}

// tests/data/cad_sample.{step,igs}: a trimmed rational B-spline face, a box with a cylindrical hole, a
// located sphere and a torus sector. Rewrite them with --gtest_also_run_disabled_tests.
TopoDS_Shape sampleShape() {
  TopoDS_Compound c;
  BRep_Builder b;
  b.MakeCompound(c);
  b.Add(c, trimmedRationalFace());
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, -8), 6.0, 4.0, 3.0).Shape();
  b.Add(c, BRepAlgoAPI_Cut(box, BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(3, 2, -10), gp::DZ()), 1.0, 10.0).Shape()));
  gp_Trsf move;
  move.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 1, 1)), 0.4);
  b.Add(c, BRepPrimAPI_MakeSphere(gp_Pnt(-6, 0, 0), 2.0).Shape().Moved(move));
  b.Add(c, BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(0, -8, 0), gp::DY()), 3.0, 0.8, 4.0).Shape());
  return c;
}

TEST(CadReader, DISABLED_WriteSampleFiles) {
  writeStep(sampleShape(), fs::path(AB_TEST_DATA_DIR) / "cad_sample.step");
  writeIges(sampleShape(), fs::path(AB_TEST_DATA_DIR) / "cad_sample.igs");
}

TEST(CadReader, ShippedSamplesMatchOcct) {
  for (const char* name : {"cad_sample.step", "cad_sample.igs"}) {
    const std::string path = (fs::path(AB_TEST_DATA_DIR) / name).string();
    SCOPED_TRACE(path);
    const SurfaceModel m = loadModel(path);
    EXPECT_EQ(m.faces.size(), 1u + 7u + 1u + 3u);
    ASSERT_NE(property(m, "surface types"), nullptr);
    EXPECT_EQ(*property(m, "surface types"), "bspline 1, cylinder 1, plane 8, sphere 1, torus 1");
    compareModel(m, path);
  }
}

// Real-world files not made by us (shared/data: OCCT's screw.step, pythonocc's sample part): every face
// against OCCT's own evaluation of the same face.
TEST(CadReader, RealFilesMatchOcctOnEveryFace) {
  for (const char* name : {"screw.step", "face_recognition_sample_part.stp"}) {
    const std::string path = (fs::path(AB_TEST_DATA_DIR) / name).string();
    SCOPED_TRACE(path);
    const SurfaceModel m = loadModel(path);
    EXPECT_GE(m.faces.size(), 10u);
    compareModel(m, path);
  }
}

TEST(CadReader, KeepsTheFilesLengthUnit) {
  // The writer converts from OCCT's millimetres to the file's inches: a 25.4 mm box is a 1 inch box.
  STEPControl_Controller::Init();  // registers write.step.unit
  ASSERT_TRUE(Interface_Static::SetCVal("write.step.unit", "INCH"));
  const std::string path = writeStep(BRepPrimAPI_MakeBox(25.4, 50.8, 76.2).Shape(), scratch() / "inch.step");
  Interface_Static::SetCVal("write.step.unit", "MM");
  const SurfaceModel m = readCadFile(path);
  EXPECT_EQ(m.lengthUnit, "inch");
  double hi = 0.0;
  for (const ModelFace& f : m.faces)
    for (double s : {0.0, 1.0})
      for (double t : {0.0, 1.0}) {
        const glm::dvec3 p =
            f.surface
                ->evaluate(f.domain.u0 + s * (f.domain.u1 - f.domain.u0), f.domain.v0 + t * (f.domain.v1 - f.domain.v0))
                .p;
        hi = std::max({hi, p.x, p.y, p.z});
      }
  EXPECT_NEAR(hi, 3.0, 1e-9);
  EXPECT_EQ(std::string(Interface_Static::CVal("xstep.cascade.unit")), "MM");  // restored
}

// A Bezier-knotted B-spline of degrees p x q (OCCT reads 1..25) with a wavy height and weights != 1.
Handle(Geom_BSplineSurface) highDegreePatch(int p, int q) {
  TColgp_Array2OfPnt poles(1, p + 1, 1, q + 1);
  TColStd_Array2OfReal weights(1, p + 1, 1, q + 1);
  for (int i = 1; i <= p + 1; ++i)
    for (int j = 1; j <= q + 1; ++j) {
      poles(i, j) = gp_Pnt(3.0 * i / p, 2.0 * j / q, 0.4 * std::sin(1.7 * i) * std::cos(0.9 * j));
      weights(i, j) = 1.0 + 0.2 * ((i + j) % 3);
    }
  TColStd_Array1OfReal ku(1, 2), kv(1, 2);
  TColStd_Array1OfInteger mu(1, 2), mv(1, 2);
  ku(1) = kv(1) = 0.0, ku(2) = kv(2) = 1.0, mu(1) = mu(2) = p + 1, mv(1) = mv(2) = q + 1;
  return new Geom_BSplineSurface(poles, weights, ku, kv, mu, mv, p, q);
}

TEST(CadReader, EveryDegreeOcctReadsConvertsAndMatchesOcct) {
  // No public file has degree 25: built here, written through both writers, read back through ours.
  TopoDS_Compound c;
  BRep_Builder b;
  b.MakeCompound(c);
  for (auto [p, q] : {std::pair{11, 3}, std::pair{12, 12}, std::pair{25, 7}, std::pair{25, 25}})
    b.Add(c, BRepBuilderAPI_MakeFace(highDegreePatch(p, q), 1e-7).Face());
  const fs::path dir = scratch();
  for (const std::string& path : {writeStep(c, dir / "degrees.step"), writeIges(c, dir / "degrees.igs")}) {
    SCOPED_TRACE(path);
    const SurfaceModel m = loadModel(path);
    ASSERT_EQ(m.faces.size(), 4u);
    EXPECT_EQ(m.faces[3].surface->nurbsData()->surface->degreeU(), 25);
    compareModel(m, path);
    // The corner (u, v) = (0, 1) of the 25 x 25 patch: Sv = q w_{1,q} / w_{1,q+1} (P_{1,q+1} - P_{1,q}), from
    // the poles and weights as the file holds them (IGES rounds them).
    const Handle(Geom_BSplineSurface) patch =
        Handle(Geom_BSplineSurface)::DownCast(BRep_Tool::Surface(occtFaces(path)[3]));
    ASSERT_FALSE(patch.IsNull());
    const gp_Vec chord(patch->Pole(1, 25), patch->Pole(1, 26));
    const double sv = 25.0 * patch->Weight(1, 25) / patch->Weight(1, 26) * chord.Magnitude();
    EXPECT_NEAR(computeAttributes(m.faces[3].surface->evaluate(0.0, 1.0)).sv, sv, 1e-12 * sv);
  }
}

// Public exports with B-spline faces of degree 8 to 13 (tests/data/README.md: OpenCASCADE's test data). Each
// was refused in part before degrees above 10 were read ("degree in v is 11, must be 1..10"; the degree-12 torus
// as "face bounds span more than one period").
TEST(CadReader, HighDegreeRealFilesMatchOcctOnEveryFace) {
  for (const char* name : {"trj3_t2-db-214.stp", "OCC26138_Torus.igs", "BUC50025.igs", "PRO20359-L15.igs"}) {
    const std::string path = (fs::path(AB_TEST_DATA_DIR) / name).string();
    SCOPED_TRACE(path);
    const SurfaceModel m = loadModel(path);
    int highest = 0;
    for (const ModelFace& f : m.faces)
      if (const auto n = f.surface->nurbsData())
        highest = std::max({highest, n->surface->degreeU(), n->surface->degreeV()});
    EXPECT_GE(highest, 9);
    compareModel(m, path);
  }
}

// Offsets of B-splines (a trimmed one too), of an offset (OCCT adds the distances) and of a cylinder (the
// basis through the half-angle map) are OffsetSurfaces of their basis's exact conversion, equal to OCCT's
// Geom_OffsetSurface to 1e-9 through both writers.
TEST(CadReader, OffsetSurfacesAreExactOffsetsOfTheirBasis) {
  TopoDS_Compound c;
  BRep_Builder b;
  b.MakeCompound(c);
  const Handle(Geom_Surface) patch = highDegreePatch(3, 3);
  b.Add(c, BRepBuilderAPI_MakeFace(new Geom_OffsetSurface(patch, 0.3), 1e-7).Face());
  b.Add(c,
        BRepBuilderAPI_MakeFace(new Geom_OffsetSurface(new Geom_OffsetSurface(highDegreePatch(5, 4), 0.1), -0.25), 1e-7)
            .Face());
  b.Add(c,
        BRepBuilderAPI_MakeFace(
            new Geom_OffsetSurface(new Geom_RectangularTrimmedSurface(highDegreePatch(11, 2), 0.1, 0.8, 0.2, 0.9), 0.2),
            1e-7)
            .Face());
  b.Add(c, BRepBuilderAPI_MakeFace(new Geom_OffsetSurface(new Geom_CylindricalSurface(gp_Ax3(), 2.0), 0.5), 0.3, 2.9,
                                   -1.0, 1.0, 1e-7)
               .Face());
  const fs::path dir = scratch();
  for (const std::string& path : {writeStep(c, dir / "offsets.step"), writeIges(c, dir / "offsets.igs")}) {
    SCOPED_TRACE(path);
    const SurfaceModel m = loadModel(path);
    std::string kinds;
    for (const ModelFace& f : m.faces) kinds += f.surface->kind() + "; ";
    // OCCT's IGES writer leaves the offset cylinder out (STEP keeps it: the half-angle basis).
    const bool iges = path.ends_with(".igs");
    ASSERT_EQ(m.faces.size(), iges ? 3u : 4u) << kinds;
    if (!iges) {
      EXPECT_NE(m.faces[3].surface->kind().find("angular"), std::string::npos) << kinds;
    }
    for (const ModelFace& f : m.faces) {
      EXPECT_EQ(f.surface->kind().rfind("offset of ", 0), 0u) << f.surface->kind();
      ASSERT_TRUE(f.surface->nurbsData());
      EXPECT_NE(f.surface->nurbsData()->offset, 0.0);
    }
    EXPECT_NEAR(m.faces[1].surface->nurbsData()->offset, -0.15, 1e-12);
    compareModel(m, path);
  }
}

// The kinds the other tests do not build: a surface of revolution and a linear extrusion of a rational B-spline
// curve, a rational Bezier patch (in memory: the writers make it a B-spline), and offsets of the first two. Each face
// equals OCCT's at its grid and random points (GeomLProp_SLProps, 1e-9), through both writers; with the tests above
// every kind of docs/cad-import.md is held to OCCT: plane, cylinder, cone, sphere, torus (analytic solids), B-spline of
// every degree, offset.
TEST(CadReader, RevolutionExtrusionAndBezierMatchOcct) {
  TColgp_Array1OfPnt poles(1, 4);
  poles(1) = gp_Pnt(2.0, 0.0, 0.0), poles(2) = gp_Pnt(3.0, 0.0, 1.0), poles(3) = gp_Pnt(2.5, 0.0, 2.0);
  poles(4) = gp_Pnt(3.5, 0.0, 3.0);
  TColStd_Array1OfReal weights(1, 4), knots(1, 2);
  TColStd_Array1OfInteger mults(1, 2);
  weights(1) = 1.0, weights(2) = 0.7, weights(3) = 1.3, weights(4) = 1.0;
  knots(1) = 0.0, knots(2) = 1.0, mults(1) = mults(2) = 4;
  const Handle(Geom_BSplineCurve) curve = new Geom_BSplineCurve(poles, weights, knots, mults, 3);
  const Handle(Geom_Surface) revolution = new Geom_SurfaceOfRevolution(curve, gp::OZ());
  const Handle(Geom_Surface) extrusion = new Geom_SurfaceOfLinearExtrusion(curve, gp_Dir(0.2, 1.0, 0.1));
  TColgp_Array2OfPnt net(1, 4, 1, 3);
  TColStd_Array2OfReal netWeights(1, 4, 1, 3);
  for (int i = 1; i <= 4; ++i)
    for (int j = 1; j <= 3; ++j) {
      net(i, j) = gp_Pnt(i, j, 0.3 * std::sin(1.3 * i + j));
      netWeights(i, j) = 1.0 + 0.25 * ((i * j) % 3);
    }
  TopoDS_Compound c;
  BRep_Builder b;
  b.MakeCompound(c);
  b.Add(c, BRepBuilderAPI_MakeFace(revolution, 0.2, 4.5, 0.0, 1.0, 1e-7).Face());
  b.Add(c, BRepBuilderAPI_MakeFace(extrusion, 0.0, 1.0, -1.0, 2.0, 1e-7).Face());
  b.Add(c, BRepBuilderAPI_MakeFace(new Geom_BezierSurface(net, netWeights), 1e-7).Face());
  b.Add(c, BRepBuilderAPI_MakeFace(new Geom_OffsetSurface(revolution, 0.4), 0.2, 4.5, 0.0, 1.0, 1e-7).Face());
  b.Add(c, BRepBuilderAPI_MakeFace(new Geom_OffsetSurface(extrusion, -0.3), 0.0, 1.0, -1.0, 2.0, 1e-7).Face());
  const fs::path dir = scratch();
  for (const std::string& path : {writeStep(c, dir / "kinds.step"), writeIges(c, dir / "kinds.igs")}) {
    SCOPED_TRACE(path);
    const SurfaceModel m = loadModel(path);
    EXPECT_GE(m.faces.size(), 4u);
    ASSERT_NE(property(m, "surface types"), nullptr);
    EXPECT_EQ(*property(m, "surface types"), "bspline 1, extrusion 1, offset 2, revolution 1");
    compareModel(m, path);
  }
  // Both writers turn the Bezier patch into a B-spline: the in-memory face goes through our Bezier conversion.
  const TopoDS_Face bezier = BRepBuilderAPI_MakeFace(new Geom_BezierSurface(net, netWeights), 1e-7).Face();
  const cad::FaceConversion converted = cad::convertFace(bezier);
  ASSERT_NE(converted.face.surface, nullptr) << converted.skipReason;
  EXPECT_EQ(converted.type, "bezier");
  EXPECT_GT(compareFace(converted.face, bezier, "bezier"), 0);
}

// OpenCASCADE's bug23171_tube_surf.igs (tests/data/README.md): a tube of two offset surfaces of surfaces of
// revolution, each face exact and equal to OCCT.
TEST(CadReader, OffsetTubeIsExactOnEveryFace) {
  const std::string path = (fs::path(AB_TEST_DATA_DIR) / "bug23171_tube_surf.igs").string();
  const SurfaceModel m = loadModel(path);
  ASSERT_EQ(m.faces.size(), 2u);
  for (const ModelFace& f : m.faces) {
    EXPECT_EQ(f.surface->kind().rfind("offset of ", 0), 0u) << f.surface->kind();
    EXPECT_NE(f.surface->nurbsData()->offset, 0.0);
  }
  compareModel(m, path);
}

// Every kind converts exactly now (offsets included). What stays unconvertible is a face whose file is broken as a
// fuzzing mutant broke tests/data/cad_skipped_face.step: its ADVANCED_FACE lists no bound, so OCCT reads an
// unbounded plane (UV bounds +-2e100). Writes `faces` unit squares (the first `broken` of them broken) and a box.
std::string stepWithBrokenFaces(const fs::path& path, int faces, int broken, bool box) {
  TopoDS_Compound c;
  BRep_Builder b;
  b.MakeCompound(c);
  for (int i = 0; i < faces; ++i)
    b.Add(c, BRepBuilderAPI_MakeFace(gp_Pln(gp_Pnt(0, 0, i), gp_Dir(0, 0, 1)), 0, 1, 0, 1));
  if (box) b.Add(c, BRepPrimAPI_MakeBox(1, 1, 1).Shape());
  writeStep(c, path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  std::size_t at = 0;
  for (int i = 0; i < broken; ++i) {
    at = s.find("ADVANCED_FACE('',(#", at);
    EXPECT_NE(at, std::string::npos);
    // ADVANCED_FACE('',(#bounds),#surface,...): an empty bound list.
    const std::size_t from = at + 18, to = s.find(')', from);
    s.erase(from, to - from);
    at = from;
  }
  std::ofstream(path) << s;
  return path.string();
}

TEST(CadReader, NoConvertibleFaceIsOneInputError) {
  const std::string path = stepWithBrokenFaces(scratch() / "unconvertible.step", 2, 2, false);
  try {
    (void)loadModel(path);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(std::string(e.what()).find(path + ": no face could be converted: face 0 (plane): "), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("(and 1 more face)"), std::string::npos) << e.what();
  }
}

TEST(CadReader, UnconvertibleFaceKeepsItsIndexAndIsReported) {
  const std::string path = stepWithBrokenFaces(scratch() / "unconvertible_and_box.step", 1, 1, true);
  const SurfaceModel m = readCadFile(path);
  ASSERT_EQ(m.faces.size(), 7u);
  std::size_t skipped = m.faces.size();
  for (std::size_t i = 0; i < m.faces.size(); ++i)
    if (m.faces[i].surface->kind() == "unconverted") {
      EXPECT_EQ(skipped, m.faces.size()) << "one face only";
      skipped = i;
    } else {
      EXPECT_TRUE(m.faces[i].surface->nurbsData().has_value());
    }
  ASSERT_LT(skipped, m.faces.size());
  EXPECT_TRUE(std::isnan(m.faces[skipped].surface->evaluate(0.5, 0.5).p.x));
  ASSERT_NE(property(m, "skipped faces"), nullptr);
  EXPECT_EQ(property(m, "skipped faces")->rfind("1 (faces " + std::to_string(skipped) + ";", 0), 0u)
      << *property(m, "skipped faces");
}

// Conversion of in-memory faces, compared with OCCT on the same face.
void expectConverts(const TopoDS_Face& face, const std::string& label, bool angular) {
  const cad::FaceConversion c = cad::convertFace(face);
  ASSERT_NE(c.face.surface, nullptr) << label << ": " << c.skipReason;
  EXPECT_EQ(c.angular, angular) << label;
  EXPECT_GT(compareFace(c.face, face, label), 0);
}

Handle(Geom_BSplineSurface) periodicTube() {
  // Periodic in u with 6 poles on a wobbly circle, clamped cubic in v.
  TColgp_Array2OfPnt poles(1, 6, 1, 4);
  for (int i = 1; i <= 6; ++i)
    for (int j = 1; j <= 4; ++j) {
      const double a = i * M_PI / 3.0, r = 2.0 + 0.4 * (i % 2) + 0.1 * j;
      poles(i, j) = gp_Pnt(r * std::cos(a), r * std::sin(a), 1.5 * j);
    }
  TColStd_Array1OfReal ku(1, 7), kv(1, 2);
  TColStd_Array1OfInteger mu(1, 7), mv(1, 2);
  for (int i = 1; i <= 7; ++i) ku(i) = 0.5 * (i - 1), mu(i) = 1;
  kv(1) = 0.0, kv(2) = 1.0, mv(1) = mv(2) = 4;
  return new Geom_BSplineSurface(poles, ku, kv, mu, mv, 3, 3, true, false);
}

TEST(CadFace, PeriodicBSplineIsUnrolledWithoutReparameterizing) {
  const Handle(Geom_BSplineSurface) tube = periodicTube();
  ASSERT_TRUE(tube->IsUPeriodic());
  expectConverts(BRepBuilderAPI_MakeFace(tube, 1e-7), "whole tube", false);
  expectConverts(BRepBuilderAPI_MakeFace(tube, 0.4, 2.1, 0.0, 1.0, 1e-7), "inside the first period", false);
  expectConverts(BRepBuilderAPI_MakeFace(tube, 3.4, 5.1, 0.2, 0.9, 1e-7), "one period on", false);
  expectConverts(BRepBuilderAPI_MakeFace(tube, 2.2, 4.1, 0.0, 1.0, 1e-7), "across the seam", false);
}

TEST(CadFace, FullCirclesStartingAnywhere) {
  // A full turn from u = 2: OCCT's conversion of such a trim alone would leave cut spans (see turnedToStart).
  const gp_Cylinder cyl(gp_Ax3(gp_Pnt(1, 2, 3), gp_Dir(0.2, 0.3, 0.9)), 1.7);
  expectConverts(BRepBuilderAPI_MakeFace(cyl, 2.0, 2.0 + 2 * M_PI, -1.0, 2.0), "cylinder from 2", true);
  expectConverts(BRepBuilderAPI_MakeFace(cyl, -0.7, 1.9, -1.0, 2.0), "cylinder arc", true);
  gp_Ax3 left(gp_Pnt(0, 0, 0), gp::DZ(), gp::DX());
  left.YReverse();  // an indirect frame: u turns the other way
  expectConverts(BRepBuilderAPI_MakeFace(gp_Cylinder(left, 2.0), 1.0, 1.0 + 2 * M_PI, 0.0, 1.0), "indirect", true);
  const gp_Torus torus(gp_Ax3(gp_Pnt(0, 0, 0), gp::DY()), 3.0, 1.0);
  expectConverts(BRepBuilderAPI_MakeFace(torus, 1.0, 3.0, 0.5, 2.5), "torus patch", true);
  expectConverts(BRepBuilderAPI_MakeFace(torus, 4.0, 4.0 + 2 * M_PI, 0.0, 2 * M_PI), "whole torus from 4", true);
}

TEST(CadReader, BadFilesAreInputErrors) {
  const fs::path dir = scratch();
  const std::string good = writeIges(BRepPrimAPI_MakeBox(1, 2, 3).Shape(), dir / "good.igs");
  std::ifstream in(good);
  std::stringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  auto write = [&](const std::string& name, const std::string& content) {
    std::ofstream(dir / name) << content;
    return (dir / name).string();
  };
  const std::string truncated = write("truncated.igs", all.substr(0, all.size() / 3));
  std::string step =
      "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('x'),'2;1');\nENDSEC;\nDATA;\n"
      "#1 = CARTESIAN_POINT('',(0.,0.,0.);\n#2 = ((;\nENDSEC;\nEND-ISO-10303-21;\n";
  const std::string syntax = write("syntax.step", step);
  const std::string notCad = write("notes.stp", "These are my notes, not a STEP file.\n");
  const std::string empty = write("empty.iges", "");
  for (const std::string& path : {truncated, syntax, notCad, empty}) {
    SCOPED_TRACE(path);
    try {
      (void)loadModel(path);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      // An empty file is caught before the CAD reader runs, for every file type alike.
      const char* expected = path == empty ? "empty file" : "reader failure";
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ab
