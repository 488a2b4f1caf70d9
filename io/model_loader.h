#pragma once
// loadModel: reads any supported surface file into a SurfaceModel, choosing the reader by extension and,
// for .obj, by content (`surf` blocks: free-form NURBS; only `f` faces: a subdivision control mesh).
// Throws InputError (file and line) on bad input.
#include "geometry/model/surface_model.h"
#include "geometry/subdiv/subdiv_surface.h"

#include <optional>
#include <string>

namespace ab {

class Progress;

struct LoadOptions {
  std::optional<SubdivScheme> scheme;  // overrides the automatic choice for control meshes
  Progress* progress = nullptr;        // phases "reading FILE" and "refining FILE" (base/progress.h); may be null
};

SurfaceModel loadModel(const std::string& path, const LoadOptions& options = {});

}  // namespace ab
