#include "render/attribute_display.h"

#include "render/ramps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ab {

ResolvedRange manualRange(double lo, double hi) {
  ResolvedRange r;
  r.lo = lo;
  r.hi = std::max(lo, hi);
  r.rule = RangeRule::Manual;
  return r;
}

ResolvedRange AttributeDisplay::range() const {
  if (!manual) return resolved;
  ResolvedRange r = manualRange(manual->lo, manual->hi);
  if (!(r.lo < r.hi)) r.hi = r.lo + std::max(1e-12, 1e-6 * std::abs(r.lo));
  return r;
}

shared::RampParams AttributeDisplay::ramp(const AttributeSpec& spec) const {
  const ResolvedRange r = range();
  return makeRampParams(spec, r.lo, r.hi, rampAttributeCode(spec));
}

std::string AttributeDisplay::summary() const {
  const ResolvedRange r = range();
  char buf[64];
  if (r.rule == RangeRule::Flat)
    std::snprintf(buf, sizeof buf, " %.4g", r.flatValue);
  else
    std::snprintf(buf, sizeof buf, " [%.4g, %.4g]", r.lo, r.hi);
  return rangeRuleLabel(r) + buf;
}

}  // namespace ab
