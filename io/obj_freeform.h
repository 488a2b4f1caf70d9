#pragma once
// Reader for Wavefront OBJ free-form surfaces (cstype [rat] bspline, deg, surf, parm, end). Control points
// are `v x y z [w]`, u index fastest; indices may be negative (relative) and carry /vt/vn parts; `\` at the
// end of a line continues it. Every surf block becomes one NurbsSurface face.
#include "geometry/surface_model.h"

#include <istream>
#include <string>

namespace ab {

// True when the stream holds at least one `surf` statement (read from the current position to the end).
bool objHasFreeformSurfaces(std::istream& in);

// fileName is used in error messages only. Throws InputError with the line of the offending statement.
SurfaceModel readObjFreeform(std::istream& in, const std::string& fileName);

}  // namespace ab
