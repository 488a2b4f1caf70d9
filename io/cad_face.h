#pragma once
// Private to io/ (OpenCASCADE types): one TopoDS_Face becomes one ModelFace: its surface as a NURBS in the
// face's native (u,v), its UV bounds and its boundary loops in UV. Used by cad_reader.cpp and its tests.
#include "geometry/model/surface_model.h"

#include <Geom_Surface.hxx>
#include <TopoDS_Face.hxx>

#include <string>

namespace ab::cad {

struct FaceConversion {
  ModelFace face;          // face.surface is null when the surface could not be converted
  std::string type;        // surface type as in the file ("bspline", "cylinder", ...)
  std::string skipReason;  // why face.surface is null
  bool angular = false;    // some direction evaluates through the half-angle map
};

// Short lower-case name of a surface's type, looking through rectangular trims: "bspline", "bezier",
// "plane", "cylinder", "cone", "sphere", "torus", "revolution", "extrusion", "offset"; else OCCT's class.
std::string surfaceTypeName(const Handle(Geom_Surface) & surface);

// BRep_Tool::Surface of the face with the face's location applied (a transformed copy when located).
Handle(Geom_Surface) locatedSurface(const TopoDS_Face& face);

// Converts the face. Never throws: failures come back as skipReason.
FaceConversion convertFace(const TopoDS_Face& face);

}  // namespace ab::cad
