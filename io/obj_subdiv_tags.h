#pragma once
// OpenSubdiv's tag lines in OBJ control meshes (the format of its regression shapes):
//   t NAME NI/NF[/NS] INT... FLOAT... STRING...
// with 0-based vertex (or face) indices. Read into a ControlMesh:
//   crease 2k/1 or 2k/k   V0 V1 [V2 V3 ...] S...  edges (V0,V1), (V2,V3), ... with one sharpness for all or each
//   corner n/1 or n/n     V... S...               sharp vertices
//   hole n/0              F...                    faces without a limit surface
//   interpolateboundary 1/0 N                     0 none, 1 edges and corners, 2 edges only (Sdc numbering)
//   creasemethod 0/0/1 normal|chaikin             chaikin: a warning, uniform creasing is evaluated (see .cpp)
//   smoothtriangles 0/0/1 catmark|smooth          smooth: a warning, Catmark triangles are evaluated
// Tags that do not change the limit surface of the vertices (face-varying options) and unknown tags are
// reported once per name as warnings; malformed tags are InputErrors naming the line.
#include "geometry/subdiv/subdiv_surface.h"

#include <string>
#include <vector>

namespace ab {

struct ObjTagLine {
  int line = 0;
  std::string text;  // the whole line, comment stripped
};

struct ObjTagReport {
  int creases = 0;  // crease edges read
  int corners = 0;  // corner vertices read
  int holes = 0;
  bool boundaryGiven = false;
  std::vector<std::string> warnings;  // "FILE:LINE: ..." one per unsupported tag name
};

// Applies the tags to `mesh` (whose points and faces are read). Throws InputError(file, line, ...) on a
// malformed tag or an index out of range.
ObjTagReport applyObjSubdivTags(const std::vector<ObjTagLine>& tags, const std::string& file, ControlMesh& mesh);

const char* boundaryInterpolationName(BoundaryInterpolation b);

}  // namespace ab
