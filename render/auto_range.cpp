#include "render/auto_range.h"

#include "geometry/model/attribute_catalogue.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace ab {

namespace {

using Iter = std::vector<WeightedValue>::iterator;

double weightSum(Iter first, Iter last) {
  double w = 0.0;
  for (Iter i = first; i != last; ++i) w += i->weight;
  return w;
}

}  // namespace

double weightedQuantile(std::vector<WeightedValue>& samples, double q) {
  Iter lo = samples.begin();
  Iter hi = std::partition(samples.begin(), samples.end(),
                           [](const WeightedValue& s) { return std::isfinite(s.value) && s.weight > 0.0; });
  if (lo == hi) return std::numeric_limits<double>::quiet_NaN();
  const double target = std::clamp(q, 0.0, 1.0) * weightSum(lo, hi);
  double below = 0.0;  // weight of the samples left of `lo` (all smaller than those in [lo, hi))
  // Three-way quickselect on the cumulative weight; median-of-three pivots keep sorted input linear.
  while (hi - lo > 32) {
    const double a = lo->value, b = lo[(hi - lo) / 2].value, c = (hi - 1)->value;
    const double pivot = std::max(std::min(a, b), std::min(std::max(a, b), c));
    // One pass (Dijkstra's three-way partition) that also sums the weights of the lower two parts.
    Iter m1 = lo, i = lo, m2 = hi;
    double wLess = 0.0, wEqual = 0.0;
    while (i < m2) {
      if (i->value < pivot) {
        wLess += i->weight;
        std::iter_swap(m1++, i++);
      } else if (i->value > pivot) {
        std::iter_swap(i, --m2);
      } else {
        wEqual += i->weight;
        ++i;
      }
    }
    if (below + wLess >= target && m1 != lo) {
      hi = m1;
    } else if (below + wLess + wEqual >= target) {
      return pivot;
    } else {
      below += wLess + wEqual;
      lo = m2;
    }
  }
  std::sort(lo, hi, [](const WeightedValue& x, const WeightedValue& y) { return x.value < y.value; });
  for (Iter i = lo; i != hi; ++i) {
    below += i->weight;
    if (below >= target) return i->value;
  }
  return (hi - 1)->value;
}

double attributeNoiseFloor(int code, double modelSize) {
  if (!(modelSize > 0.0) || !std::isfinite(modelSize)) return 0.0;
  const AttributeRow* row = catalogueRow(code);
  switch (row ? row->noiseFloor : NoiseFloorRule::None) {
    case NoiseFloorRule::PerLength:
      return 1e-6 / modelSize;
    case NoiseFloorRule::PerArea:
      return 1e-6 / (modelSize * modelSize);
    case NoiseFloorRule::None:
    case NoiseFloorRule::Length:
    case NoiseFloorRule::Area:
    case NoiseFloorRule::Radius:
      break;
  }
  return 0.0;
}

double attributeFlatFloor(int code, double modelSize) {
  if (!(modelSize > 0.0) || !std::isfinite(modelSize)) return 0.0;
  const AttributeRow* row = catalogueRow(code);
  switch (row ? row->noiseFloor : NoiseFloorRule::None) {
    case NoiseFloorRule::Length:
    case NoiseFloorRule::Radius:
      return 1e-6 * modelSize;
    case NoiseFloorRule::Area:
      return 1e-6 * modelSize * modelSize;
    default:
      return attributeNoiseFloor(code, modelSize);
  }
}

double attributeInfiniteAbove(int code, double modelSize) {
  const AttributeRow* row = catalogueRow(code);
  if (!row || row->noiseFloor != NoiseFloorRule::Radius || !(modelSize > 0.0) || !std::isfinite(modelSize))
    return std::numeric_limits<double>::infinity();
  return 1e6 * modelSize;
}

namespace {

// The samples a range can use (finite, of positive weight, positive on a log scale), noise snapped to 0.
struct UsableSamples {
  std::vector<WeightedValue> v;
  double dataLo = std::numeric_limits<double>::infinity(), dataHi = -dataLo;
  bool anyZero = false;
  bool anyInfinite = false;  // samples at +inf or above attributeInfiniteAbove (left out of v)
};

UsableSamples usableSamples(const AttributeSpec& spec, const std::vector<WeightedValue>& samples, double noiseFloor,
                            double infiniteAbove) {
  UsableSamples u;
  u.v.reserve(samples.size());
  for (WeightedValue s : samples) {
    if (s.value > infiniteAbove && s.weight > 0.0) {
      u.anyInfinite = true;
      continue;
    }
    if (!std::isfinite(s.value) || !(s.weight > 0.0) || (spec.logScale && !(s.value > 0.0))) continue;
    if (std::abs(s.value) <= noiseFloor && !spec.logScale) s.value = 0.0;
    u.anyZero = u.anyZero || s.value == 0.0;
    u.dataLo = std::min(u.dataLo, s.value);
    u.dataHi = std::max(u.dataHi, s.value);
    u.v.push_back(s);
  }
  return u;
}

// A range of width 0 (relative to its ends).
bool collapsed(double a, double b) { return !(b - a > 1e-9 * std::max(std::abs(a), std::abs(b))); }

// The auto and percentile rules: area-weighted percentiles of the samples (reordered, and for auto on a
// model with planar area, cut to the curved samples).
void resolvePercentiles(ResolvedRange& r, const AttributeSpec& spec, UsableSamples& u, double noiseFloor) {
  std::vector<WeightedValue>& v = u.v;
  r.rule = spec.range.kind == RangeKind::Percentile ? RangeRule::Percentile : RangeRule::Auto;
  r.percentileLo = r.rule == RangeRule::Auto ? 2.0 : spec.range.a;
  r.percentileHi = r.rule == RangeRule::Auto ? 98.0 : spec.range.b;
  if (r.rule == RangeRule::Auto && u.anyZero && noiseFloor > 0.0) {
    // Planar (zero-curvature) area says nothing about the scale of the curved faces: on a machined part
    // it is most of the area and would make the 2-98% range [0, 0]. Take the percentiles of the curved
    // area and keep 0 inside the range.
    const auto curved = std::partition(v.begin(), v.end(), [](const WeightedValue& s) { return s.value != 0.0; });
    if (curved != v.begin()) v.erase(curved, v.end());
  }
  std::vector<WeightedValue>& work = v;  // reordered by the quantiles; v is not needed in order
  r.lo = weightedQuantile(work, r.percentileLo / 100.0);
  r.hi = weightedQuantile(work, r.percentileHi / 100.0);
  // Most of the area at one value (|Sv| = 1 on every plane of a part) while the rest varies: widen to
  // 0.5-99.5%, then to all of it, rather than call a varying attribute flat.
  if (r.rule == RangeRule::Auto && collapsed(r.lo, r.hi) && !collapsed(u.dataLo, u.dataHi)) {
    for (const auto& [qlo, qhi] : {std::pair{0.5, 99.5}, std::pair{0.0, 100.0}}) {
      r.percentileLo = qlo;
      r.percentileHi = qhi;
      r.lo = weightedQuantile(work, qlo / 100.0);
      r.hi = weightedQuantile(work, qhi / 100.0);
      if (!collapsed(r.lo, r.hi)) break;
    }
  }
  if (r.rule == RangeRule::Auto && u.anyZero && noiseFloor > 0.0) {
    r.lo = std::min(r.lo, 0.0);
    r.hi = std::max(r.hi, 0.0);
  }
}

// Symmetric about the centre of a diverging ramp, or about 0 where an auto range changes sign.
void symmetrize(ResolvedRange& r, const AttributeSpec& spec) {
  if (spec.diverging && spec.symmetric) {
    const double half = std::max(spec.center - r.lo, r.hi - spec.center);
    r.lo = spec.center - half;
    r.hi = spec.center + half;
  } else if (r.rule == RangeRule::Auto && !spec.logScale && r.lo < 0.0 && r.hi > 0.0) {
    const double half = std::max(-r.lo, r.hi);
    r.lo = -half;
    r.hi = half;
  }
}

// Only noise or a constant: a range of width 0. The ramp still needs a span; centre the value on it
// (on the centre colour of a diverging ramp when the value is the centre).
void makeFlat(ResolvedRange& r, const AttributeSpec& spec, double noiseFloor) {
  r.rule = RangeRule::Flat;
  r.flatValue = 0.5 * (r.lo + r.hi);
  const double d = std::max({1e3 * noiseFloor, 1e-3 * std::abs(r.flatValue), 1e-12});
  const double mid = spec.diverging && std::abs(r.flatValue - spec.center) <= d ? spec.center : r.flatValue;
  r.lo = mid - d;
  r.hi = mid + d;
  if (spec.logScale && r.lo <= 0.0) r.lo = 0.5 * r.flatValue;
}

// Samples that differ by no more than the round-off of their own evaluation (kRelativeNoise of their
// magnitude, or the attribute's noise floor): a constant attribute, whatever its scale.
bool onlyNoise(const UsableSamples& u, double noiseFloor) {
  const double magnitude = std::max(std::abs(u.dataLo), std::abs(u.dataHi));
  return u.dataHi - u.dataLo <= std::max(kRelativeNoise * magnitude, noiseFloor);
}

}  // namespace

ResolvedRange resolveAttributeRange(const AttributeSpec& spec, const std::vector<WeightedValue>& samples,
                                    double noiseFloor, const std::string& sceneFile, double flatFloor,
                                    double infiniteAbove) {
  UsableSamples u = usableSamples(spec, samples, noiseFloor, infiniteAbove);
  ResolvedRange r;
  if (spec.range.kind == RangeKind::Explicit) {
    r.lo = spec.range.a;
    r.hi = spec.range.b;
    r.rule = RangeRule::Manual;
  } else if (spec.range.kind == RangeKind::Auto && !spec.stops.empty()) {
    r.lo = spec.stops.front().value;
    r.hi = spec.stops.back().value;
    r.rule = RangeRule::Stops;
  } else if (u.v.empty() && u.anyInfinite && std::isfinite(infiniteAbove)) {
    // Infinite wherever it is defined (rmax of a cylinder, rmin of a plane): every value, the round-off of a zero
    // curvature included, lies above the span and takes the ramp's top colour.
    r.rule = RangeRule::Flat;
    r.flatValue = std::numeric_limits<double>::infinity();
    r.lo = 0.5 * infiniteAbove;
    r.hi = infiniteAbove;
    r.extendHigh = true;
    return r;
  } else if (u.v.empty()) {
    if (spec.logScale)
      throw InputError(sceneFile, 0, "attribute '" + spec.name + "' has no positive values for its log scale");
    r.rule = RangeRule::Flat;
    r.flatValue = std::numeric_limits<double>::quiet_NaN();
    return r;  // nothing to show: the default [0, 1]
  } else if (onlyNoise(u, std::max(noiseFloor, flatFloor))) {
    r.lo = u.dataLo;
    r.hi = u.dataHi;
    makeFlat(r, spec, noiseFloor);
    return r;
  } else {
    if (spec.range.kind == RangeKind::Minmax) {
      r.lo = u.dataLo;
      r.hi = u.dataHi;
      r.rule = RangeRule::Minmax;
    } else {
      resolvePercentiles(r, spec, u, noiseFloor);
    }
    symmetrize(r, spec);
    if (collapsed(r.lo, r.hi)) {
      makeFlat(r, spec, noiseFloor);
      return r;
    }
  }
  const double eps = 1e-9 * (r.hi - r.lo);
  r.extendLow = !u.v.empty() && u.dataLo < r.lo - eps;
  r.extendHigh = (!u.v.empty() && u.dataHi > r.hi + eps) || u.anyInfinite;
  return r;
}

std::string rangeRuleLabel(const ResolvedRange& range) {
  auto number = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return std::string(buf);
  };
  switch (range.rule) {
    case RangeRule::Auto:
    case RangeRule::Percentile:
      return std::string(range.rule == RangeRule::Auto ? "auto " : "percentile ") + number(range.percentileLo) + "-" +
             number(range.percentileHi) + "%";
    case RangeRule::Minmax:
      return "minmax";
    case RangeRule::Manual:
      return "manual";
    case RangeRule::Stops:
      return "stops";
    case RangeRule::Flat:
      return "flat";
  }
  return "";
}

std::string rangeReport(const std::string& attributeName, const ResolvedRange& range) {
  const bool flat = range.rule == RangeRule::Flat;
  char buf[64];
  std::snprintf(buf, sizeof buf, "[%.6g, %.6g]", flat ? range.flatValue : range.lo, flat ? range.flatValue : range.hi);
  return "attribute " + attributeName + " range " + buf + " (" + rangeRuleLabel(range) + ")";
}

}  // namespace ab
