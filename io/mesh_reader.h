#pragma once
// readControlMesh: polygon meshes (OBJ with `f` faces, OFF, PLY, STL) read through OpenMesh into a plain
// ControlMesh, the input of buildSubdivModel. OpenMesh only says "failed", so the file is first scanned
// lightly (OBJ lines, OFF/PLY headers, STL size) to turn failures into one-line InputErrors with a reason
// and, for OBJ, the line. Faces OpenMesh cannot connect (non-manifold edges, flipped neighbours) would be
// split off silently by duplicating their vertices; that changes the limit surface, so it is an error too.
// OpenMesh parses coordinates as float; for OBJ the exact double values of the `v` lines are kept. An OBJ whose
// faces form an oriented 2-manifold (no edge of three faces, no flipped neighbours, no pinched vertex, no
// repeated corner) is the pre-scan's faces without OpenMesh's halfedge build: OpenMesh would connect it as
// given, and the result is the same control mesh; any other goes through OpenMesh and its checks.
#include "geometry/subdiv/subdiv_surface.h"
#include "io/obj_subdiv_tags.h"

#include <string>

namespace ab {

// Throws InputError naming the file (and the line where there is one). OBJ `t` lines (OpenSubdiv's creases,
// corners, holes, boundary interpolation; io/obj_subdiv_tags.h) go into the mesh; what they held is
// reported in `tags` when given.
ControlMesh readControlMesh(const std::string& path, ObjTagReport* tags = nullptr);

// Whether readControlMesh handles the extension (".obj", ".off", ".ply", ".stl", any case).
bool isPolygonMeshExtension(const std::string& extension);

}  // namespace ab
