#include "geometry/analysis/internal/line_maximum.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace ab {
namespace {

// f with NaN mapped to -infinity, so comparisons never pick an undefined value.
double orLowest(double x) { return std::isnan(x) ? -std::numeric_limits<double>::infinity() : x; }

// Brent's minimisation of g on [a, b] (Brent 1973, "Algorithms for Minimization without Derivatives",
// procedure localmin), started from the interior point x with known g(x).
std::pair<double, double> brentMinimize(const std::function<double(double)>& g, double a, double b, double x,
                                        double gx) {
  constexpr double kGolden = 0.3819660112501051;  // (3 - sqrt 5) / 2
  // Near a smooth extremum g is flat to second order, so locations better than sqrt(machine epsilon) are
  // not resolvable; the value then is accurate to rounding.
  const double eps = 1.5e-8, tol0 = 1e-12 * (b - a) + 1e-300;
  double w = x, v = x, fw = gx, fv = gx, d = 0.0, e = 0.0;
  for (int iter = 0; iter < 100; ++iter) {
    const double m = 0.5 * (a + b), tol = eps * std::abs(x) + tol0, t2 = 2.0 * tol;
    if (std::abs(x - m) <= t2 - 0.5 * (b - a)) break;
    double p = 0.0, q = 0.0, r = 0.0;
    if (std::abs(e) > tol) {  // try a parabola through x, w, v
      r = (x - w) * (gx - fv);
      q = (x - v) * (gx - fw);
      p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0)
        p = -p;
      else
        q = -q;
      r = e;
      e = d;
    }
    if (std::abs(p) < std::abs(0.5 * q * r) && p > q * (a - x) && p < q * (b - x)) {
      d = p / q;
      const double u = x + d;
      if (u - a < t2 || b - u < t2) d = x < m ? tol : -tol;
    } else {
      e = (x < m ? b : a) - x;
      d = kGolden * e;
    }
    const double u = x + (std::abs(d) >= tol ? d : (d > 0.0 ? tol : -tol));
    const double fu = g(u);
    if (fu <= gx) {
      (u < x ? b : a) = x;
      v = w, fv = fw, w = x, fw = gx, x = u, gx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return {x, gx};
}

}  // namespace

LineMaximum maximizeAlongLine(const std::function<double(double)>& f, const std::vector<double>& breaks,
                              int perInterval) {
  std::vector<double> ts, fs;
  for (size_t i = 0; i + 1 < breaks.size(); ++i)
    for (int k = 0; k <= perInterval; ++k)
      ts.push_back(breaks[i] + (breaks[i + 1] - breaks[i]) * k / (perInterval + 1));
  ts.push_back(breaks.back());
  size_t best = 0;
  for (size_t i = 0; i < ts.size(); ++i) {
    fs.push_back(orLowest(f(ts[i])));
    if (fs[i] > fs[best]) best = i;
  }
  LineMaximum out{ts[best], fs[best]};
  if (std::isinf(out.value)) return {ts[best], std::numeric_limits<double>::quiet_NaN()};
  // Refine on both neighbouring scan intervals (the maximum may sit on either side of the best sample).
  const auto g = [&f](double t) { return -orLowest(f(t)); };
  for (int side = -1; side <= 1; side += 2) {
    const long j = static_cast<long>(best) + side;
    if (j < 0 || j >= static_cast<long>(ts.size())) continue;
    const double a = std::min(ts[best], ts[static_cast<size_t>(j)]), b = std::max(ts[best], ts[static_cast<size_t>(j)]);
    const double mid = 0.5 * (a + b);
    const auto [t, gt] = brentMinimize(g, a, b, mid, g(mid));
    if (-gt > out.value) out = {t, -gt};
  }
  return out;
}

}  // namespace ab
