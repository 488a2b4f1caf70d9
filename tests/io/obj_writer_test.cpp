// OBJ free-form writer: what it writes reads back to the same bits (control points, weights, knots,
// face domains) for random rational and non-rational, clamped and unclamped surfaces, after edits, and
// with several faces in one file; the text lists every knot with 17 significant digits.
#include "geometry/nurbs/nurbs_edit.h"
#include "io/obj_freeform.h"
#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

namespace ab {
namespace {

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

SurfaceModel roundTrip(const SurfaceModel& m, std::string* text = nullptr) {
  std::ostringstream out;
  writeObjFreeform(out, m, "test\nsecond line");
  if (text) *text = out.str();
  std::istringstream in(out.str());
  return readObjFreeform(in, "roundtrip.obj");
}

void expectSame(const ModelFace& a, const ModelFace& b) {
  const auto& x = static_cast<const NurbsSurface&>(*a.surface);
  const auto& y = static_cast<const NurbsSurface&>(*b.surface);
  EXPECT_EQ(x.degreeU(), y.degreeU());
  EXPECT_EQ(x.degreeV(), y.degreeV());
  EXPECT_EQ(x.isRational(), y.isRational());
  EXPECT_TRUE(sameBits(x.knotsU(), y.knotsU()));
  EXPECT_TRUE(sameBits(x.knotsV(), y.knotsV()));
  EXPECT_TRUE(sameBits(x.points(), y.points()));
  EXPECT_TRUE(sameBits(x.homogeneousControlPoints(), y.homogeneousControlPoints()));
  EXPECT_EQ(std::memcmp(&a.domain, &b.domain, sizeof(ParamDomain)), 0);
}

TEST(ObjWriter, RandomSurfacesRoundTripBitwise) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    test::RandomSurfaceSpec spec;
    spec.degreeU = 1 + static_cast<int>(seed % 5);
    spec.degreeV = 1 + static_cast<int>((seed / 5) % 3);
    spec.rational = seed % 2 == 0;
    spec.clamped = seed % 3 != 0;
    spec.domainStart = -1.0 / 3.0;
    spec.domainLength = 0.1 * (1 + static_cast<double>(seed));
    auto s = std::make_shared<NurbsSurface>(test::makeRandomSurface(seed, spec));
    SurfaceModel m;
    m.addFace(s);
    SurfaceModel r = roundTrip(m);
    ASSERT_EQ(r.faces.size(), 1u);
    expectSame(m.faces[0], r.faces[0]);
  }
}

TEST(ObjWriter, EditedSurfacesAndSeveralFacesRoundTripBitwise) {
  NurbsSurface s = test::makeRandomSurface(4, {.degreeU = 3, .degreeV = 3, .countU = 5, .countV = 6});
  NurbsSurface e = withKnotInserted(withWeight(withControlPointsMoved(s, {{0, 0}}, {0.1, 0.2, 1.0 / 3.0}), 1, 1, 0.7),
                                    ParamDirection::U, 0.123456789);
  SurfaceModel m;
  m.addFace(std::make_shared<NurbsSurface>(e));
  m.addFace(std::make_shared<NurbsSurface>(test::makeRandomSurface(5, {.rational = false})));
  m.faces[1].domain.u0 += 0.25 * (m.faces[1].domain.u1 - m.faces[1].domain.u0);  // a restricted surf range
  std::string text;
  SurfaceModel r = roundTrip(m, &text);
  ASSERT_EQ(r.faces.size(), 2u);
  expectSame(m.faces[0], r.faces[0]);
  expectSame(m.faces[1], r.faces[1]);
  EXPECT_EQ(text.rfind("# test\n# second line\n", 0), 0u);
  EXPECT_NE(text.find("cstype rat bspline"), std::string::npos);
  EXPECT_NE(text.find("\ncstype bspline\n"), std::string::npos);
  // Every knot listed: parm u of face 0 has countU + degreeU + 1 values.
  std::istringstream lines(text);
  int parmU = 0;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("parm u ", 0) == 0 && parmU++ == 0) {
      std::istringstream values(line.substr(7));
      int n = 0;
      for (double x; values >> x;) ++n;
      EXPECT_EQ(n, e.countU() + e.degreeU() + 1);
    }
  EXPECT_EQ(parmU, 2);
}

TEST(ObjWriter, RefusesFacesThatAreNotNurbs) {
  SurfaceModel m;
  struct Plane : Surface {
    ParamDomain domain() const override { return {}; }
    SurfaceSample evaluate(double, double) const override { return {}; }
    std::string kind() const override { return "plane"; }
  };
  m.addFace(std::make_shared<Plane>());
  std::ostringstream out;
  EXPECT_THROW(writeObjFreeform(out, m), std::invalid_argument);
}

}  // namespace
}  // namespace ab
