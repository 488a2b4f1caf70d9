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
#include "tests/io/cad_occt_compare.h"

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

using namespace cad_test;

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

// pythonocc's surf114.igs: an apple of four IGES 114 spline surfaces whose poles are collapsed edges, with
// |Su| down to 2e-8 beside control points 60-100 from the origin. Every face against OCCT at 1e-8: summed
// relative to the span block (kernels/nurbs_basis.h), ours is 1e-9 off OCCT's K there; summed from the points
// themselves it was 2e-7 off (and 3e-7 off k2 of a 50-digit evaluation).
TEST(CadReader, NearCollapsedEdgesMatchOcct) {
  const std::string path = (fs::path(AB_TEST_DATA_DIR) / "surf114.igs").string();
  const SurfaceModel m = loadModel(path);
  ASSERT_EQ(m.faces.size(), 4u);
  compareModel(m, path, 1e-8);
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
