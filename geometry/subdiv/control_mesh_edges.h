#pragma once
// The undirected edges of a ControlMesh, for checks that name an edge (crease tags, the subdivision build).
#include "geometry/subdiv/subdiv_surface.h"

#include <set>
#include <utility>

namespace ab {

// Every edge of every face as (smaller, larger) vertex index. Faces must index valid vertices.
std::set<std::pair<int, int>> controlMeshEdges(const ControlMesh& mesh);

}  // namespace ab
