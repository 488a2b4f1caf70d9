#pragma once
// What `info` reports about a surface file, as one record: faces, unit, the reader's properties, the sampled
// bounding box and, per face, kind, degrees, control point counts, domain, trims and knots. `info` prints it
// as text and the Python module hands it over as a dict, so the two cannot differ.
#include "geometry/model/surface_model.h"

#include <nlohmann/json.hpp>

#include <string>

namespace ab {

// Keys: file, faces (count), unit, properties {key: value}, bounding_box [[lo], [hi]], and face_list (one
// object per face: face, name, kind, degree [du, dv] and control_points [nu, nv] for NURBS faces, domain
// [u0, u1, v0, v1], trim_loops, knots_u and knots_v when `knots`), or null for a control mesh with more than
// 16 faces, whose listing is omitted (face_list_note says so).
nlohmann::ordered_json modelInfo(const std::string& file, const SurfaceModel& model, bool knots);

// The text `info` prints for such a record.
std::string modelInfoText(const nlohmann::ordered_json& info);

}  // namespace ab
