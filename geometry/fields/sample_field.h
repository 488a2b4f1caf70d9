#pragma once
// SampleField: a non-geometric attribute given by scattered samples (measured temperature, strain) that
// lie on a model, interpolated anywhere by inverse-distance weighting (Shepard): the weighted mean of the
// k nearest samples with weights 1 / d^p. The distance is measured in space, between the evaluated
// surface point and the sample's projected point (the default), or in the parameter plane of one face
// (`parameter` space: only samples on the same face count). Exact at a sample and bounded by the samples'
// minimum and maximum, as every Shepard interpolant is. Thread-safe after construction.
#include "geometry/model/scalar_field.h"
#include "geometry/model/surface.h"

#include <glm/vec3.hpp>

#include <memory>
#include <vector>

namespace ab {

// One sample, already on the model: where it lies, the surface point there and its value.
struct SurfaceDatum {
  SurfaceLocation location;
  glm::dvec3 point{0.0};
  double value = 0.0;
};

enum class IdwSpace { Space, Parameter };

struct IdwOptions {
  double power = 2.0;
  int neighbours = 0;  // <= 0: all samples when there are fewer than 256, else 32
  IdwSpace space = IdwSpace::Space;
};

class SampleField final : public ScalarField {
 public:
  // Throws GeometryError when there are no samples or the power is not positive.
  SampleField(std::vector<SurfaceDatum> samples, IdwOptions options = {});
  ~SampleField();
  SampleField(const SampleField&) = delete;
  SampleField& operator=(const SampleField&) = delete;

  // The interpolated value at a surface location whose point is `point`. NaN when no sample can be
  // weighed (parameter space on a face without samples).
  double evaluate(const SurfaceLocation& where, const glm::dvec3& point) const override;

  int neighbours() const { return k_; }  // the resolved k
  double minimum() const { return lo_; }
  double maximum() const { return hi_; }
  const std::vector<SurfaceDatum>& samples() const { return samples_; }

 private:
  struct Index;
  std::vector<SurfaceDatum> samples_;
  IdwOptions options_;
  int k_ = 0;
  double lo_ = 0, hi_ = 0;
  std::unique_ptr<Index> index_;
};

// The same interpolant by brute force over all samples (O(N) per query): the reference for tests.
double shepardBruteForce(const std::vector<SurfaceDatum>& samples, const SurfaceLocation& where,
                         const glm::dvec3& point, const IdwOptions& options);

}  // namespace ab
