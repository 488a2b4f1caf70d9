// OBJ free-form reader: statement syntax (continuations, relative indices, /vt/vn, comments, several
// surfaces, restricted ranges) checked against NurbsSurface objects built directly from the same data.
#include "io/obj_freeform.h"
#include "base/input_error.h"
#include "geometry/nurbs/nurbs_surface.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace ab {
namespace {

SurfaceModel read(const std::string& text) {
  std::istringstream in(text);
  return readObjFreeform(in, "test.obj");
}

const char* kTwoSurfaces = R"(# two patches sharing nothing
v 0 0 0
v 1 0 0.5
v 2 0 0
v 0 1 0 2
v 1 1 1 0.5
v 2 1 0 1
cstype rat bspline
deg 2 1
surf 0 1 0.25 1 1/1/1 2/2 3//3 \
  4 5 6
parm u 0 0 0 1 1 1
parm v 0 0 1 1
end
cstype bspline
deg 1 1
surf 0 1 0 1 -6 -5 -3 -2
parm u 0 0 1 1
parm v 0 0 1 1
end
)";

TEST(ObjFreeform, ReadsSeveralSurfacesWithContinuationsAndRelativeIndices) {
  SurfaceModel m = read(kTwoSurfaces);
  ASSERT_EQ(m.faces.size(), 2u);
  ASSERT_TRUE(m.faces[0].surface->nurbsData() && m.faces[1].surface->nurbsData());
  const NurbsSurface* a = m.faces[0].surface->nurbsData()->surface;
  const NurbsSurface* b = m.faces[1].surface->nurbsData()->surface;
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->degreeU(), 2);
  EXPECT_EQ(a->degreeV(), 1);
  EXPECT_TRUE(a->isRational());
  EXPECT_FALSE(b->isRational());
  // The restricted range of the first surf narrows its face domain, not the surface's.
  EXPECT_EQ(m.faces[0].domain.v0, 0.25);
  EXPECT_EQ(a->domain().v0, 0.0);

  NurbsSurface ref(2, 1, {0, 0, 0, 1, 1, 1}, {0, 0, 1, 1}, 3, 2,
                   {{0, 0, 0}, {1, 0, 0.5}, {2, 0, 0}, {0, 1, 0}, {1, 1, 1}, {2, 1, 0}}, {1, 1, 1, 2, 0.5, 1});
  for (double u : {0.0, 0.3, 0.7, 1.0})
    for (double v : {0.25, 0.6, 1.0}) {
      SurfaceSample x = a->evaluate(u, v), y = ref.evaluate(u, v);
      EXPECT_EQ(x.p, y.p);
      EXPECT_EQ(x.suu, y.suu);
    }
  // Relative indices -6 -5 -3 -2 are vertices 1 2 4 5; a bilinear patch through them.
  SurfaceSample s = b->evaluate(1.0, 1.0);
  EXPECT_EQ(s.p, glm::dvec3(1, 1, 1));
}

// Files from CAD tools carry trimming curves (curv2, with their own cstype, one-value deg, parm and end)
// around the surfaces; they must not disturb the surfaces.
TEST(ObjFreeform, CurveBlocksAroundSurfacesAreSkipped) {
  SurfaceModel m = read(
      "vp 0 0\nvp 1 0\nvp 1 1\nvp 0 0\n"
      "cstype bezier\ndeg 1\ncurv2 1 2 3 4\nparm u 0 1 2 3\nend\n"
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
      "cstype bspline\ndeg 1 1\nsurf 0 1 0 1 1 2 3 4\nparm u 0 0 1 1\nparm v 0 0 1 1\ntrim 0 1 1\nend\n"
      "cstype bspline\ndeg 3\ncurv 0 1 1 2 3 4\nparm u 0 0 0 0 1 1 1 1\nend\n");
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_EQ(m.faces[0].surface->evaluate(1, 1).p, glm::dvec3(1, 1, 0));
}

// The specification's Example 9: special points (`sp`) inside curv and curv2 blocks are read past with
// their curves; the trimmed rational surface is the one a NurbsSurface of the same numbers gives.
TEST(ObjFreeform, SpecExample9SpecialPointsInCurveBlocks) {
  const std::string path = std::string(AB_TEST_DATA_DIR) + "/obj_spec_example9.obj";
  std::ifstream in(path);
  const SurfaceModel m = readObjFreeform(in, path);
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_EQ(m.faces[0].domain.u0, -1.0);
  EXPECT_EQ(m.faces[0].domain.v1, 2.0);
  const NurbsSurface ref(2, 2, {-1, -1, -1, 2.5, 2.5, 2.5}, {-2, -2, -2, 2, 2, 2}, 3, 3,
                         {{-1.35, -1.03, 0},
                          {0.13, -1.03, 0.432},
                          {1.48, -1.03, 0},
                          {-1.46, 0.06, 0.201},
                          {0.12, 0.06, 0.915},
                          {1.38, 0.06, 0.454},
                          {-1.48, 1.03, 0},
                          {0.12, 1.03, 0.394},
                          {1.17, 1.03, 0}},
                         {1, 7.6, 2.3, 1, 0.5, 1.5, 2.3, 6.1, 3.3});
  for (double u : {-1.0, 0.3, 2.5})
    for (double v : {-2.0, 0.1, 2.0}) EXPECT_EQ(m.faces[0].surface->evaluate(u, v).p, ref.evaluate(u, v).p);
}

TEST(ObjFreeform, UnknownCstypeNamesItsLine) {
  try {
    read("v 0 0 0\ncstype nurbs\n");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("unknown cstype 'nurbs'"), std::string::npos) << e.what();
  }
}

TEST(ObjFreeform, SurfAfterACurveDegreeNeedsTwoDegrees) {
  EXPECT_THROW(read("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\ncstype bspline\ndeg 1\nsurf 0 1 0 1 1 2 3 4\n"
                    "parm u 0 0 1 1\nparm v 0 0 1 1\nend\n"),
               InputError);
}

TEST(ObjFreeform, NonRationalIgnoresWeights) {
  SurfaceModel m = read(
      "v 0 0 0 5\nv 1 0 0 5\nv 0 1 0 1\nv 1 1 0 1\ncstype bspline\ndeg 1 1\nsurf 0 1 0 1 1 2 3 4\n"
      "parm u 0 0 1 1\nparm v 0 0 1 1\nend\n");
  EXPECT_EQ(m.faces[0].surface->evaluate(0.5, 0.5).p, glm::dvec3(0.5, 0.5, 0));
}

TEST(ObjFreeform, DetectsFreeformContent) {
  std::istringstream yes(kTwoSurfaces), no("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n# surf in a comment\n");
  EXPECT_TRUE(objHasFreeformSurfaces(yes));
  EXPECT_FALSE(objHasFreeformSurfaces(no));
}

TEST(ObjFreeform, ErrorsCarryFileAndLine) {
  try {
    read("v 0 0 0\ncstype bspline\ndeg 1 1\nsurf 0 1 0 1 1 1 1 1\nparm u 0 0 1 1\nend\n");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.obj");
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(std::string(e.what()).find("no 'parm v'"), std::string::npos) << e.what();
  }
}

TEST(ObjFreeform, RangeOutsideKnotDomainIsAnError) {
  EXPECT_THROW(read("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\ncstype bspline\ndeg 1 1\nsurf 0 2 0 1 1 2 3 4\n"
                    "parm u 0 0 1 1\nparm v 0 0 1 1\nend\n"),
               InputError);
}

TEST(ObjFreeform, SurfWithoutDegIsAnError) {
  EXPECT_THROW(read("v 0 0 0\ncstype bspline\nsurf 0 1 0 1 1\nend\n"), InputError);
}

}  // namespace
}  // namespace ab
