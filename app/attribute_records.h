#pragma once
// The records that `probe`, `pick` and the viewer's pick panel print: one exact evaluation at a surface
// location with the keys face,u,v,point,normal,su,sv,suv,suu,svv,n,K,H,k1,k2 (JSON object or CSV row), so
// every command reports an attribute the same way.
#include "geometry/model/attributes.h"
#include "geometry/model/surface_model.h"

#include <nlohmann/json.hpp>

#include <string>

namespace ab {

// Exact attributes at `loc` (face index into `model`, checked by the caller); (u,v) are clamped into the
// face's domain first, so rounding at a domain edge cannot step outside it.
GeometricAttributes evaluateAttributes(const SurfaceModel& model, const SurfaceLocation& loc);

// Appends face, u, v, point, normal and the attributes (JSON: NaN becomes null) to `record`.
void addAttributeRecord(nlohmann::ordered_json& record, const SurfaceLocation& loc, const GeometricAttributes& a);

// CSV: "face,u,v,x,y,z,nx,ny,nz,su,...,k2" and the matching fields of one record (no newline).
std::string attributeCsvHeader();
std::string attributeCsvFields(const SurfaceLocation& loc, const GeometricAttributes& a);

}  // namespace ab
