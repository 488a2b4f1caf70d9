#include "geometry/model/surface.h"

#include "geometry/model/gpu_encoding.h"

#include <limits>

namespace ab {

SurfaceDerivatives derivativesFromSample(const SurfaceSample& s) {
  SurfaceDerivatives out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto& row : out.d)
    for (glm::dvec3& x : row) x = glm::dvec3(nan);
  out.d[0][0] = s.p;
  out.d[1][0] = s.su;
  out.d[0][1] = s.sv;
  out.d[2][0] = s.suu;
  out.d[1][1] = s.suv;
  out.d[0][2] = s.svv;
  out.order = 2;
  return out;
}

SurfaceDerivatives Surface::evaluateSided(double u, double v, ParamSide, ParamSide) const {
  return derivativesFromSample(evaluate(u, v));
}

std::vector<ParamSegment> Surface::boundarySegments(const ParamDomain& d) const {
  return {{d.u0, d.v0, d.u1, d.v0}, {d.u1, d.v0, d.u1, d.v1}, {d.u1, d.v1, d.u0, d.v1}, {d.u0, d.v1, d.u0, d.v0}};
}

int Surface::encodeForGpu(const ParamDomain&, GpuFaceEncoder&) const { return shared::kFaceInterpolated; }

bool Surface::evaluateBatch(std::span<const double> u, std::span<const double> v,
                            std::span<GeometricAttributes> out) const {
  const std::unique_ptr<BatchAttributeEvaluator> batch = batchEvaluator();
  if (batch) batch->evaluate(u, v, out);
  return batch != nullptr;
}

}  // namespace ab
