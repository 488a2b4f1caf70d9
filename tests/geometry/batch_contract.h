#pragma once
// The batch evaluator's contract for tests of product outputs (tessellation vertices, exports), which go
// through NurbsBatchEvaluator, against the point-by-point reference NurbsSurface::evaluate +
// computeAttributes: agreement to 1e-14 relative, not bits (the kernels contract into FMA and multiply by
// reciprocals). tests/geometry/nurbs/nurbs_batch_test.cpp holds the kernels to it field by field with the scale
// spelled out; here, for the unit-sized example models, a value agrees when |got - want| <= 1e-14 |want|
// + 1e-12 (a value that cancels to about zero keeps the rounding of its order-one terms), plus one
// rounding to float where the output is a float. NaN agrees with NaN only.
#include <cmath>

namespace ab::test {

inline constexpr double kBatchRelative = 1e-14, kBatchFloor = 1e-12;

inline bool agreesWithReference(double got, double want) {
  if (std::isnan(got) || std::isnan(want)) return std::isnan(got) && std::isnan(want);
  return std::abs(got - want) <= kBatchRelative * std::abs(want) + kBatchFloor;
}

inline bool floatAgreesWithReference(float got, double want) {
  if (std::isnan(got) || std::isnan(want)) return std::isnan(got) && std::isnan(want);
  return std::abs(static_cast<double>(got) - want) <= (0x1p-24 + kBatchRelative) * std::abs(want) + kBatchFloor;
}

}  // namespace ab::test
