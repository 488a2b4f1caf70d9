#include "tests/geometry/test_surfaces.h"

#include <algorithm>
#include <cmath>

namespace ab::test {
namespace {

// Control polygon of the unit circle as nine rational quadratic points (x, y, w), four quarter arcs.
struct Circle9 {
  double x, y, w;
};
const double kW = 1.0 / std::sqrt(2.0);
const Circle9 kCircle[9] = {{1, 0, 1},    {1, 1, kW}, {0, 1, 1},   {-1, 1, kW}, {-1, 0, 1},
                            {-1, -1, kW}, {0, -1, 1}, {1, -1, kW}, {1, 0, 1}};
const std::vector<double> kKnots9 = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
const std::vector<double> kKnots5 = {0, 0, 0, 0.5, 0.5, 1, 1, 1};

// Surface of revolution about z of a rational profile (radius, z, w); u runs around the axis.
NurbsSurface revolve(const std::vector<Circle9>& profile, const std::vector<double>& knotsV) {
  std::vector<glm::dvec3> points;
  std::vector<double> weights;
  for (const Circle9& pr : profile)
    for (const Circle9& c : kCircle) {
      points.emplace_back(pr.x * c.x, pr.x * c.y, pr.y);
      weights.push_back(pr.w * c.w);
    }
  return NurbsSurface(2, 2, kKnots9, knotsV, 9, static_cast<int>(profile.size()), points, weights);
}

}  // namespace

NurbsSurface makeTorus(double majorRadius, double minorRadius) {
  std::vector<Circle9> profile;
  for (const Circle9& c : kCircle) profile.push_back({majorRadius + minorRadius * c.x, minorRadius * c.y, c.w});
  return revolve(profile, kKnots9);
}

NurbsSurface makeUnitSphere() { return revolve({{0, -1, 1}, {1, -1, kW}, {1, 0, 1}, {1, 1, kW}, {0, 1, 1}}, kKnots5); }

NurbsSurface makeCylinder(double radius, double height) {
  return revolve({{radius, 0.0, 1.0}, {radius, 0.5 * height, 1.0}, {radius, height, 1.0}}, {0, 0, 0, 1, 1, 1});
}

TorusClosedForm torusClosedForm(const glm::dvec3& onSurface, double majorRadius, double minorRadius) {
  const double big = majorRadius, r = minorRadius;
  const double theta = std::atan2(onSurface.y, onSurface.x);
  const double rho = std::hypot(onSurface.x, onSurface.y);
  TorusClosedForm t;
  t.phi = std::atan2(onSurface.z, rho - big);
  const double c = std::cos(t.phi), s = std::sin(t.phi), ring = big + r * c;
  t.point = {ring * std::cos(theta), ring * std::sin(theta), r * s};
  t.normal = {c * std::cos(theta), c * std::sin(theta), s};
  t.K = c / (r * ring);
  t.H = -(big + 2.0 * r * c) / (2.0 * r * ring);
  // Outward normal: the tube circle bends away from it (-1/r), the parallel circle by -cos(phi)/ring.
  const double tube = -1.0 / r, parallel = -c / ring;
  t.k1 = std::max(tube, parallel);
  t.k2 = std::min(tube, parallel);
  return t;
}

std::vector<double> makeRandomKnots(std::mt19937_64& rng, int degree, int count, bool clamped, double start,
                                    double length, int maxMultiplicity) {
  std::uniform_real_distribution<double> gap(0.3, 1.0), unit(0.0, 1.0);
  const int maxMult = maxMultiplicity < 0 ? degree : std::min(maxMultiplicity, degree);
  const int total = count + degree + 1;
  std::vector<double> knots;
  double x = 0.0;
  auto pushRun = [&](int room) {
    int mult = 1;
    if (maxMult > 1 && unit(rng) < 0.25) mult = 2 + static_cast<int>(unit(rng) * (maxMult - 1));
    mult = std::min({mult, maxMult, room});
    for (int k = 0; k < mult; ++k) knots.push_back(x);
    x += gap(rng);
  };
  // An unclamped vector can put knots[degree] and knots[count] into one repeated run: then draw again.
  do {
    knots.clear();
    x = 0.0;
    if (clamped) {
      knots.assign(static_cast<size_t>(degree) + 1, 0.0);
      x = gap(rng);
      while (static_cast<int>(knots.size()) < count) pushRun(count - static_cast<int>(knots.size()));
      knots.resize(static_cast<size_t>(total), x);
    } else {
      // The first and last knots stay simple so that the vector is really unclamped.
      knots.push_back(x);
      x += gap(rng);
      while (static_cast<int>(knots.size()) < total - 1) pushRun(total - 1 - static_cast<int>(knots.size()));
      knots.push_back(x);
    }
  } while (!(knots[static_cast<size_t>(count)] > knots[static_cast<size_t>(degree)]));
  const double lo = knots[static_cast<size_t>(degree)], hi = knots[static_cast<size_t>(count)];
  for (double& k : knots) k = start + (k - lo) * (length / (hi - lo));
  // Pin the domain ends exactly (the affine map may round them).
  const double l0 = knots[static_cast<size_t>(degree)], l1 = knots[static_cast<size_t>(count)];
  for (double& k : knots) {
    if (k == l0) k = start;
    if (k == l1) k = start + length;
  }
  return knots;
}

NurbsSurface makeRandomSurface(std::uint64_t seed, const RandomSurfaceSpec& spec) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> extra(0, 4);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), height(-0.5, 0.5), weight(0.5, 2.0);
  const int nu = spec.countU > 0 ? spec.countU : spec.degreeU + 1 + extra(rng);
  const int nv = spec.countV > 0 ? spec.countV : spec.degreeV + 1 + extra(rng);
  std::vector<double> ku =
      makeRandomKnots(rng, spec.degreeU, nu, spec.clamped, spec.domainStart, spec.domainLength, spec.maxMultiplicity);
  std::vector<double> kv =
      makeRandomKnots(rng, spec.degreeV, nv, spec.clamped, spec.domainStart, spec.domainLength, spec.maxMultiplicity);
  std::vector<glm::dvec3> points;
  std::vector<double> weights;
  const double du = 2.0 / (nu - 1), dv = 2.0 / (nv - 1);
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      points.emplace_back(-1.0 + du * (i + jitter(rng)), -1.0 + dv * (j + jitter(rng)), height(rng));
      if (spec.rational) weights.push_back(weight(rng));
    }
  return NurbsSurface(spec.degreeU, spec.degreeV, std::move(ku), std::move(kv), nu, nv, points, weights);
}

std::vector<std::pair<double, double>> randomParameters(const ParamDomain& domain, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(domain.u0, domain.u1), v(domain.v0, domain.v1);
  std::vector<std::pair<double, double>> out;
  out.reserve(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    double a = u(rng);
    out.emplace_back(a, v(rng));
  }
  return out;
}

}  // namespace ab::test
