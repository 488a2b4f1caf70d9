#pragma once
// readCadFile: IGES (.igs, .iges) and STEP (.stp, .step) models through OpenCASCADE's readers. All roots
// are transferred into one shape; its faces, in TopExp_Explorer(shape, TopAbs_FACE) order, become the
// model's faces 0..n-1. Each face keeps its native (u,v): B-spline surfaces are copied exactly (periodic
// ones unrolled), analytic and swept surfaces are converted by GeomConvert and, where that conversion
// runs a direction with the half-angle parameter (circles), evaluated through the inverse map
// (ReparamNurbsSurface). Domain = the face's UV bounds; trims = its wires' pcurves as UV polylines, left
// empty when the only loop is the domain rectangle. The file's length unit is kept (no conversion to mm).
// A face that cannot be converted keeps its index with a placeholder that evaluates to NaN; it is named
// in a warning on stderr and in model.properties. See docs/cad-import.md.
#include "geometry/surface_model.h"

#include <string>

namespace ab {

// Reads by extension (.igs/.iges: IGES, .stp/.step: STEP, any case). Throws InputError(path, 0, ...) when
// the reader fails, the file holds nothing transferable, or the shape has no faces.
SurfaceModel readCadFile(const std::string& path);

// True for the extensions readCadFile accepts (lower-case, with the dot).
bool isCadExtension(const std::string& lowerExtension);

}  // namespace ab
