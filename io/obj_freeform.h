#pragma once
// Reader for Wavefront OBJ free-form surfaces (cstype [rat] bspline, deg, surf, parm, end). Control points
// are `v x y z [w]`, u index fastest; indices may be negative (relative) and carry /vt/vn parts; `\` at the
// end of a line continues it. Every surf block becomes one NurbsSurface face.
#include "geometry/model/surface_model.h"

#include <istream>
#include <ostream>
#include <string>

namespace ab {

// True when the stream holds at least one `surf` statement (read from the current position to the end).
bool objHasFreeformSurfaces(std::istream& in);

// fileName is used in error messages only. Throws InputError with the line of the offending statement.
SurfaceModel readObjFreeform(std::istream& in, const std::string& fileName);

// Writes every face as one `cstype [rat] bspline` / `deg` / `surf s0 s1 t0 t1 ...` / `parm u` / `parm v`
// / `end` block after its control points (`v x y z` or, for rational faces, `v x y z w`), numbers with
// 17 significant digits and every knot listed, so readObjFreeform gives back the same bits (control
// points, weights, knots, face domains). `header` lines go first as comments. Throws
// std::invalid_argument when a face is not a plain NurbsSurface (OBJ has no other surface kind here);
// trimming loops are not written.
void writeObjFreeform(std::ostream& out, const SurfaceModel& model, const std::string& header = {});

}  // namespace ab
