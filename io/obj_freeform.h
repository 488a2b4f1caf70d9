#pragma once
// Reader for Wavefront OBJ free-form surfaces (cstype [rat] bspline, deg, surf, parm, end). Control points
// are `v x y z [w]`, u index fastest; indices may be negative (relative) and carry /vt/vn parts; `\` at the
// end of a line continues it. Every surf block becomes one NurbsSurface face.
#include "geometry/model/surface_model.h"
#include "geometry/nurbs/nurbs_surface.h"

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

// One face's control points (`v`), `cstype`, `deg`, `surf` over `domain` and `parm u` / `parm v`, without
// the closing `end`. The surf's indices are absolute from firstIndex (1-based) when it is positive, else
// relative (-N .. -1: the points just written).
void writeObjSurfaceBlock(std::ostream& out, const NurbsSurface& s, const ParamDomain& domain, long firstIndex);

// Copies the OBJ text `original` to `out` with its free-form surface number `face` (0-based, in file order)
// replaced by `surface` over `domain`: every other statement is written as it was (vertices, the other
// surfaces, curv/curv2/vp, faces, groups, comments), and so are the face's own trim, hole, scrv and sp
// statements. The new control points go just before the face's block, with relative indices; later vertex
// references (f, l, p, surf, curv) are renumbered to point at the same vertices, and the cstype and deg in
// effect after the block are restated when they differ. `header` lines go first as comments.
void rewriteObjFace(std::istream& original, std::ostream& out, int face, const NurbsSurface& surface,
                    const ParamDomain& domain, const std::string& header = {});

}  // namespace ab
