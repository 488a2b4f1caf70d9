#pragma once
// maximizeAlongLine: the maximum of a scalar function along one parameter interval, for the continuity
// measures (geometry/analysis/continuity.h) that report the worst value along a knot line or a shared edge. A coarse
// scan (every break plus a few points between breaks, since the measures are smooth inside a span and may
// kink at breaks) brackets the maximum; Brent's method (parabolic steps with golden-section fallback)
// then refines it inside the bracket to a relative parameter tolerance, so the result does not depend on
// a sample count. NaN values (undefined measures, e.g. at a pole) never win.
#include <functional>
#include <vector>

namespace ab {

struct LineMaximum {
  double t = 0.0;      // where
  double value = 0.0;  // f(t); NaN when f is NaN everywhere it was evaluated
};

// breaks: increasing values whose first and last are the interval's ends (at least two). perInterval:
// scan points strictly between consecutive breaks.
LineMaximum maximizeAlongLine(const std::function<double(double)>& f, const std::vector<double>& breaks,
                              int perInterval = 6);

}  // namespace ab
