#pragma once
// readCadFile: IGES (.igs, .iges) and STEP (.stp, .step) models through OpenCASCADE's readers. All roots
// are transferred into one shape; its faces, in TopExp_Explorer(shape, TopAbs_FACE) order, become the
// model's faces 0..n-1. Each face keeps its native (u,v): B-spline surfaces are copied exactly (periodic
// ones unrolled), analytic and swept surfaces are converted by GeomConvert and, where that conversion
// runs a direction with the half-angle parameter (circles), evaluated through the inverse map
// (ReparamNurbsSurface). Domain = the face's UV bounds; trims = its wires' pcurves as UV polylines, left
// empty when the only loop is the domain rectangle. The file's length unit is kept (no conversion to mm).
// A face that cannot be converted keeps its index with a placeholder that evaluates to NaN; it is named
// in model.warnings and model.properties. See docs/cad-import.md.
//
// OpenCASCADE's readers crash, hang or exhaust memory on some malformed files, so readCadFile runs the
// reading, transfer and conversion in a child process (io/isolated_call.h) under memory and time limits
// and receives the converted model as bytes (io/cad_model_codec.h); OpenCASCADE never runs in our process.
#include "geometry/model/surface_model.h"
#include "io/isolated_call.h"

#include <cstdint>
#include <string>

namespace ab {

// Reads by extension (.igs/.iges: IGES, .stp/.step: STEP, any case). Throws InputError(path, 0, ...) when
// the reader fails, the file holds nothing transferable, or the shape has no faces, and when the reader
// crashes ("OpenCASCADE's STEP reader crashed (signal 11)"), runs out of memory or takes too long.
SurfaceModel readCadFile(const std::string& path);
SurfaceModel readCadFile(const std::string& path, const IsolationLimits& limits);

// The limits readCadFile uses for a file of `fileBytes`: memory max(2 GiB, 1 GiB + 256 x file size) and
// wall time 120 s + 60 s per MB, at most 3/4 of physical memory; the environment variables
// AB_CAD_MEMORY_MB and AB_CAD_SECONDS replace them.
IsolationLimits defaultCadReadLimits(std::uint64_t fileBytes);

// The same reading in this process, unprotected: what the child runs. Tests use it to compare.
SurfaceModel readCadFileInProcess(const std::string& path);

// True for the extensions readCadFile accepts (lower-case, with the dot).
bool isCadExtension(const std::string& lowerExtension);

}  // namespace ab
