#pragma once
// Attribute ranges from weighted samples. The samples are what the picture can show (exact values inside
// the trims of the visible faces, away from degenerate points) and each weighs the surface area it stands
// for, so a pole or a tiny fillet with extreme curvature counts by its area, not by its vertex count.
// The rules: `auto` (area-weighted 2nd-98th percentiles, symmetric about the centre of a diverging ramp and
// about 0 where the samples change sign), `minmax` (the full sampled range), manual [min, max], area-weighted
// percentiles, a user ramp's stops. Values within a noise floor of zero count as zero; a range made only of
// noise (or a constant) is "flat".
#include "render/scene.h"

#include <limits>
#include <string>
#include <vector>

namespace ab {

enum class RangeRule { Auto, Minmax, Manual, Percentile, Stops, Flat };

struct ResolvedRange {
  double lo = 0.0, hi = 1.0;  // what the ramp spans
  RangeRule rule = RangeRule::Manual;
  bool extendLow = false, extendHigh = false;  // some samples lie below lo / above hi (they take end colours)
  double flatValue = 0.0;                      // the value of a flat range
  double percentileLo = 0.0, percentileHi = 100.0;
};

// One value and the area it stands for. NaN values are skipped.
struct WeightedValue {
  double value = 0.0;
  double weight = 0.0;
};

// The value below which a fraction q (0..1) of the total weight lies (weighted quantile, linear in the
// cumulative weight between neighbouring values). Reorders `samples`; expected O(n) (quickselect).
// NaN for no samples of positive weight.
double weightedQuantile(std::vector<WeightedValue>& samples, double q);

// Samples of a data-derived range (auto, minmax, percentile) that all lie within kRelativeNoise of their
// largest magnitude of each other, or within the attribute's noise floor, make it `flat`: an attribute that
// is constant up to round-off (|Su| of an offset surface, |Sv| = 1 of an extrusion, a constant field) shows
// one colour instead of stripes of its evaluation noise.
inline constexpr double kRelativeNoise = 1e-6;

// Values with |x| <= noise floor count as zero. Curvatures get a floor relative to the model's length scale
// (`modelSize`, e.g. its bounding-box diagonal), by the catalogue's rule (geometry/model/attribute_catalogue.h):
// 1e-6 / L for H, k1, k2; 1e-6 / L^2 for K. Other attributes and codes: 0 (flat only when constant).
double attributeNoiseFloor(int code, double modelSize);
inline double attributeNoiseFloor(Attribute a, double modelSize) {
  return attributeNoiseFloor(attributeCode(a), modelSize);
}

// The absolute spread under which a data-derived range is flat whatever its relative spread: the noise floor of
// curvatures; for lengths (|Su|, |Sv|, |Suv|, |Suu|, |Svv|, rmin, rmax) 1e-6 * L and for |N| = |Su x Sv|
// 1e-6 * L^2 (L the model size; the catalogue's NoiseFloorRule), so that an attribute that is 0 up to round-off
// (|Suv| of a tube, 1e-12) is flat too; 0 otherwise.
double attributeFlatFloor(int code, double modelSize);
inline double attributeFlatFloor(Attribute a, double modelSize) {
  return attributeFlatFloor(attributeCode(a), modelSize);
}

// The value above which a radius (rmin, rmax: the catalogue's NoiseFloorRule::Radius) is infinite: 1e6 * L, where
// the curvature it inverts is below the round-off of the model's size (a cylinder's straight direction gives
// radii of 1e15 and more that differ only by noise). +inf for other attributes and codes.
double attributeInfiniteAbove(int code, double modelSize);

// Resolves the range of `spec` from `samples` (any order; copied where a quantile needs reordering).
// `noiseFloor` as attributeNoiseFloor, `flatFloor` as attributeFlatFloor (the larger of the two counts),
// `infiniteAbove` as attributeInfiniteAbove: samples above it (and at +inf) are left out of the span and set
// extendHigh; when they are all there is, the range is flat at +inf with its span just below them, so that all
// of them take the top colour. Throws InputError (scene file) for a log scale without positive samples.
ResolvedRange resolveAttributeRange(const AttributeSpec& spec, const std::vector<WeightedValue>& samples,
                                    double noiseFloor, const std::string& sceneFile, double flatFloor = 0.0,
                                    double infiniteAbove = std::numeric_limits<double>::infinity());

// What the legend and `render -v` say about the rule: "auto 2-98%", "minmax", "manual", "percentile 1-99%",
// "stops", "flat".
std::string rangeRuleLabel(const ResolvedRange& range);

// `render -v`'s line: "attribute NAME range [LO, HI] (RULE)"; a flat range prints its value twice.
std::string rangeReport(const std::string& attributeName, const ResolvedRange& range);

}  // namespace ab
