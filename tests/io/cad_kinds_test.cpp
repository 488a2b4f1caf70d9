// CAD surface kinds against OpenCASCADE: B-splines of every degree OCCT reads (1..25), offset surfaces (exact
// offsets of their basis), surfaces of revolution and extrusion and Bezier patches, in memory and through STEP
// and IGES files; the comparison itself is tests/io/cad_occt_compare.h.
#include "base/input_error.h"
#include "geometry/model/attributes.h"
#include "geometry/nurbs/reparam_nurbs_surface.h"
#include "io/cad_face.h"
#include "io/cad_reader.h"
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

}  // namespace
}  // namespace ab
