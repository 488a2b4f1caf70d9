#pragma once
// ScalarField: a non-geometric attribute, one scalar per surface location, computed from its own inputs
// (scattered samples, a reference surface) rather than from the surface's derivatives. Callers pass the
// location and the surface point there (they have evaluated it already for the geometric attributes), so
// the same call serves tessellation vertices, probe queries and picking. Implementations are thread-safe.
#include "geometry/model/surface.h"

#include <glm/vec3.hpp>

#include <string>

namespace ab {

class ScalarField {
 public:
  virtual ~ScalarField() = default;
  // NaN where the field is undefined there.
  virtual double evaluate(const SurfaceLocation& where, const glm::dvec3& point) const = 0;
};

// A field with the name it has in a scene (the key and column of every output).
struct NamedField {
  std::string name;
  const ScalarField* field = nullptr;
};

}  // namespace ab
