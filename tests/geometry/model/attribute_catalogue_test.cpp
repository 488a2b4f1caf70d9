// The attribute catalogue (geometry/model/attribute_catalogue.h): one row per code of
// kernels/attribute_codes.h, names that round-trip, families that agree with the kernels' predicates; and
// the derived attributes of kernels/attribute_formulas.h: the draft angle against std::asin(N.d / |d|) and
// the radii against 1 / |k1|, 1 / |k2| at random points of random rational NURBS, and both against the
// closed forms of the sphere and the cylinder.
#include "geometry/model/attribute_catalogue.h"
#include "geometry/model/attributes.h"
#include "kernels/attribute_formulas.h"
#include "tests/geometry/test_surfaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

namespace ab {
namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

TEST(AttributeCatalogue, OneRowPerCodeWithUniqueNames) {
  std::set<int> codes;
  std::set<std::string_view> names;
  for (const AttributeRow& r : attributeCatalogue()) {
    EXPECT_TRUE(codes.insert(r.code).second) << r.name;
    EXPECT_TRUE(names.insert(r.name).second) << r.name;
    EXPECT_FALSE(r.description.empty()) << r.name;
    EXPECT_EQ(catalogueRow(r.code), &r);
    EXPECT_EQ(catalogueRow(r.name), &r);
    EXPECT_EQ(shared::isSurfaceCode(r.code), r.family == AttributeFamily::Surface) << r.name;
    EXPECT_EQ(shared::isHighlightCode(r.code), r.family == AttributeFamily::Highlight) << r.name;
    EXPECT_EQ(shared::isLineCode(r.code), r.family == AttributeFamily::Line) << r.name;
  }
  for (int code = 0; code < shared::kSurfaceAttributeEnd; ++code) {
    ASSERT_NE(catalogueRow(code), nullptr) << code;
    const Attribute a = static_cast<Attribute>(code);
    EXPECT_EQ(attributeFromName(attributeName(a)), a);
  }
  for (int code = shared::kAttrC1Jump; code <= shared::kAttrContinuityClass; ++code)
    EXPECT_NE(catalogueRow(code), nullptr) << code;
  EXPECT_EQ(catalogueNames(AttributeFamily::Highlight), "zebra isophotes");
  EXPECT_EQ(catalogueRow("nothing"), nullptr);
  EXPECT_FALSE(attributeFromName("zebra").has_value());  // a highlight, not a surface attribute
}

// Draft against std::asin and the radii against the principal curvatures, at random points of random
// rational NURBS and random pull directions of any length.
TEST(DerivedAttributes, DraftAndRadiiAtRandomPointsOfRandomSurfaces) {
  std::mt19937_64 rng(27);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  int checked = 0;
  for (int k = 0; k < 120; ++k) {
    test::RandomSurfaceSpec spec;
    spec.degreeU = 1 + k % 4;
    spec.degreeV = 1 + (k / 4) % 4;
    spec.rational = k % 3 != 0;
    const NurbsSurface s = test::makeRandomSurface(2700 + k, spec);
    for (const auto& [u, v] : test::randomParameters(s.domain(), 10, 500 + k)) {
      const GeometricAttributes a = computeAttributes(s.evaluate(u, v));
      if (std::isnan(a.normal.x)) continue;
      const glm::dvec3 d(coordinate(rng), coordinate(rng), coordinate(rng));
      const double want = kDegrees * std::asin(std::clamp(glm::dot(a.normal, d) / glm::length(d), -1.0, 1.0));
      const double draft = a.value(Attribute::Draft, glm::dvec4(d, 0.0));
      EXPECT_NEAR(draft, want, 1e-12 * 90.0) << "surface " << k << " at (" << u << ", " << v << ")";
      EXPECT_LE(std::abs(draft), 90.0);
      const double big = std::max(std::abs(a.k1), std::abs(a.k2)), small = std::min(std::abs(a.k1), std::abs(a.k2));
      EXPECT_DOUBLE_EQ(a.value(Attribute::Rmin), 1.0 / big);
      EXPECT_DOUBLE_EQ(a.value(Attribute::Rmax), 1.0 / small);
      EXPECT_LE(a.value(Attribute::Rmin), a.value(Attribute::Rmax));
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

// asin over [-1, 1] (the series and its reduction above 1/2) against the standard library.
TEST(DerivedAttributes, SeriesAsinMatchesTheStandardLibrary) {
  for (int i = -2000; i <= 2000; ++i) {
    const double x = i / 2000.0;
    EXPECT_NEAR(shared::asinDouble(x), std::asin(x), 1e-15) << x;  // a few ulp
  }
  EXPECT_TRUE(std::isnan(shared::asinDouble(1.5)));
}

TEST(DerivedAttributes, SphereClosedForms) {
  const NurbsSurface sphere = test::makeUnitSphere();
  const glm::dvec3 pull(0.0, 0.0, 2.5);  // any length
  for (const auto& [u, v] : test::randomParameters(sphere.domain(), 200, 9)) {
    const GeometricAttributes a = computeAttributes(sphere.evaluate(u, v));
    if (std::isnan(a.normal.x)) continue;
    // Outward normal = the point: the draft is the latitude.
    const double latitude = kDegrees * std::asin(std::clamp(a.point.z / glm::length(a.point), -1.0, 1.0));
    EXPECT_NEAR(a.value(Attribute::Draft, glm::dvec4(pull, 0.0)), latitude, 2e-6);  // asin's slope near 90
    EXPECT_NEAR(a.value(Attribute::Rmin), 1.0, 1e-9);
    EXPECT_NEAR(a.value(Attribute::Rmax), 1.0, 1e-9);
  }
}

TEST(DerivedAttributes, CylinderClosedForms) {
  const double radius = 2.0;
  const NurbsSurface cylinder = test::makeCylinder(radius, 3.0);
  for (const auto& [u, v] : test::randomParameters(cylinder.domain(), 200, 10)) {
    const GeometricAttributes a = computeAttributes(cylinder.evaluate(u, v));
    const double theta = std::atan2(a.point.y, a.point.x);
    // Walls along the axis: no draft against it; against +x the draft is the angle to the wall's normal.
    EXPECT_NEAR(a.value(Attribute::Draft, glm::dvec4(0.0, 0.0, 1.0, 0.0)), 0.0, 1e-9);
    EXPECT_NEAR(a.value(Attribute::Draft, glm::dvec4(4.0, 0.0, 0.0, 0.0)), kDegrees * std::asin(std::cos(theta)), 2e-6);
    EXPECT_NEAR(a.value(Attribute::Rmin), radius, 1e-9);
    // Straight along the axis: k1 is 0 up to round-off, the largest radius infinite or beyond 1e8.
    EXPECT_GT(a.value(Attribute::Rmax), 1e8);
  }
}

}  // namespace
}  // namespace ab
