#pragma once
// Test surfaces shared by the geometry tests and the benchmarks: exact rational quadrics whose
// curvatures are known in closed form, and seeded random rational NURBS for differential tests
// (finite differences, OpenCASCADE). Everything here is deterministic for a given seed.
#include "geometry/nurbs/nurbs_surface.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace ab::test {

// Torus about the z axis, major radius R, minor radius r, as an exact rational biquadratic NURBS
// (9 x 9 control net, weights 1 and 1/sqrt2, knots 0,0,0,1/4,1/4,1/2,1/2,3/4,3/4,1,1,1 in u and v),
// the same construction as scripts/make_examples.py writes to examples/torus.obj. u runs around the z
// axis from +x, v around the tube from the outer equator upwards; Su x Sv points outward.
NurbsSurface makeTorus(double majorRadius = 3.0, double minorRadius = 1.0);

// Unit sphere about the z axis (9 x 5 control net, as examples/sphere.obj): u around the axis from +x,
// v from the south pole (v=0) to the north pole (v=1). Su x Sv points outward; Su vanishes at the poles.
NurbsSurface makeUnitSphere();

// Cylinder about the z axis of radius r from z = 0 to z = height (9 x 3 control net, the profile a straight
// line as a quadratic): u around the axis from +x, v upwards. Su x Sv points outward; k1 = 0 along the axis,
// k2 = -1/r around it.
NurbsSurface makeCylinder(double radius = 2.0, double height = 3.0);

// Closed-form differential geometry of the torus at a point on it, for the outward normal.
struct TorusClosedForm {
  double phi = 0;  // tube angle, 0 on the outer equator, pi on the inner one
  glm::dvec3 point{0.0}, normal{0.0};
  double K = 0, H = 0, k1 = 0, k2 = 0;
};
// `onSurface` is any point of the torus (only its direction around z and its tube angle are used, so
// the returned point is the exact projection of `onSurface` onto the torus).
TorusClosedForm torusClosedForm(const glm::dvec3& onSurface, double majorRadius = 3.0, double minorRadius = 1.0);

// What makeRandomSurface builds. Counts of 0 pick degree + 1 + (0..4) control points at random.
struct RandomSurfaceSpec {
  int degreeU = 3, degreeV = 3;
  int countU = 0, countV = 0;
  bool rational = true;       // weights uniform in [0.5, 2], else all 1
  bool clamped = true;        // end knots of multiplicity degree + 1, else strictly unclamped ends
  double domainStart = 0.0;   // knot value at the start of the domain (u and v)
  double domainLength = 1.0;  // extent of the domain (u and v)
  int maxMultiplicity = -1;   // largest interior knot multiplicity; -1: the degree
};

// Random non-decreasing knot vector for `count` control points: distinct values with random gaps and
// random interior multiplicities up to maxMultiplicity (about one knot in four repeated), scaled so that
// the domain [knots[degree], knots[count]] is [start, start + length].
std::vector<double> makeRandomKnots(std::mt19937_64& rng, int degree, int count, bool clamped, double start,
                                    double length, int maxMultiplicity);

// A seeded random NURBS: a jittered grid over [-1,1]^2 with random heights in [-0.5,0.5] (a grid keeps
// Su x Sv away from zero so that curvatures stay moderate), random weights and knots per spec.
NurbsSurface makeRandomSurface(std::uint64_t seed, const RandomSurfaceSpec& spec);

// `count` seeded uniform random parameter pairs inside the domain.
std::vector<std::pair<double, double>> randomParameters(const ParamDomain& domain, int count, std::uint64_t seed);

// |a - b| / max(|b|, floor): relative where the reference is large, absolute (scaled by floor) near 0.
inline double relativeError(const glm::dvec3& a, const glm::dvec3& b, double floor = 1.0) {
  return glm::length(a - b) / std::max(glm::length(b), floor);
}
inline double relativeError(double a, double b, double floor = 1.0) {
  return std::abs(a - b) / std::max(std::abs(b), floor);
}

}  // namespace ab::test
