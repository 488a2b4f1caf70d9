#pragma once
// evaluateAttributes: geometric attributes at many locations of a model, for the product's bulk paths
// (tessellation vertices, `export --grid`, the automatic-range samples of a scene). Runs of consecutive
// locations on one face go through the face's batch evaluator where its kind has one
// (Surface::batchEvaluator; plain NURBS: NurbsBatchEvaluator, the fast structure-of-arrays path, the scalar
// reference's values to 1e-14 relative: tests/geometry/nurbs/nurbs_batch_test.cpp); other faces
// (subdivision, reparameterized CAD faces, unconverted faces) are evaluated point by point through
// Surface::evaluate.
#include "geometry/model/attributes.h"
#include "geometry/model/surface_model.h"

#include <cstddef>
#include <functional>
#include <span>

namespace ab {

// Receives one block of results: values[i] belongs to where[first + i]. Blocks never overlap and arrive
// from worker threads, so a sink that writes only the slots of its block is safe.
using AttributeSink = std::function<void(std::size_t first, std::span<const GeometricAttributes> values)>;

enum class EvaluationPath {
  Batch,   // Surface::batchEvaluator where the face's kind has one (the default)
  Scalar,  // Surface::evaluate + computeAttributes everywhere (the reference; benchmarks compare the two)
};

// threads <= 0: hardware concurrency.
void evaluateAttributes(const SurfaceModel& model, std::span<const SurfaceLocation> where, int threads,
                        const AttributeSink& sink, EvaluationPath path = EvaluationPath::Batch);

}  // namespace ab
