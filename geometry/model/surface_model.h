#pragma once
// SurfaceModel: what a file becomes once read: an ordered list of faces, each a Surface with the
// parameter rectangle that is in use (possibly narrower than the surface's own domain, e.g. an OBJ
// `surf s0 s1 t0 t1` range or a CAD face's UV bounds), optional trimming loops in UV and a name.
// The face index is the position in `faces` and is the `face` used everywhere (probe, scenes, exports).
#include "geometry/model/surface.h"

#include <glm/vec2.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ab {

// A closed polyline in a face's (u,v) parameter space. Outer loops run counter-clockwise, holes clockwise.
struct TrimLoop {
  std::vector<glm::dvec2> uv;
  bool outer = true;
};

// One use of a B-rep edge in one face's boundary: the edge's pcurve on that face, sampled at the edge's
// curve parameters (ModelEdge::t), so uv[k] on this face and ModelEdge::points[k] are the same place. A seam
// edge of a closed face has two uses in that face (its two pcurves).
struct EdgeUse {
  int face = -1;
  std::vector<glm::dvec2> uv;  // same size as ModelEdge::t
};

// A B-rep edge (CAD files): where it runs in 3D and on each face that uses it. Points are samples of the
// edge's 3D curve at increasing curve parameters t, fine enough (a small fraction of the model size, see
// docs/cad-import.md) that a tessellation picks its edge vertices among them; a degenerate edge (a pole of
// a sphere, a collapsed side) has all points equal and uses whose uv run along the collapsed side.
struct ModelEdge {
  std::vector<double> t;
  std::vector<glm::dvec3> points;
  std::vector<EdgeUse> uses;  // one per face side; two or more: the faces meet along this edge
  bool degenerate = false;
};

// One edge in a face's boundary loop, in loop order: edges[edge].uses[use] is its pcurve on this face,
// traversed from t.front() to t.back(), or backwards when reversed.
struct LoopEdge {
  int edge = -1;
  int use = -1;
  bool reversed = false;
};

struct ModelFace {
  std::shared_ptr<const Surface> surface;
  ParamDomain domain;           // the part of surface->domain() in use
  std::vector<TrimLoop> trims;  // empty: the whole domain is used
  std::string name;
  // CAD faces: the boundary as loops of model edges (SurfaceModel::edges), the outer loop and the holes,
  // also when `trims` is empty (a face bounded by its natural rectangle). Empty for faces without B-rep
  // topology (OBJ, subdivision); those are tessellated on their parameter grid alone.
  std::vector<std::vector<LoopEdge>> boundary;
};

struct SurfaceModel {
  std::vector<ModelFace> faces;
  // B-rep edges of CAD files (empty for other models). Faces refer to them in ModelFace::boundary; an edge
  // with uses on two faces is a shared edge, the tessellation discretises it once for both.
  std::vector<ModelEdge> edges;
  std::string lengthUnit;  // e.g. "mm" for CAD files; empty when the file does not say
  std::string source;      // file the model was read from
  // Reader-specific facts that `info` prints as "key: value" (e.g. scheme, control vertex count).
  std::vector<std::pair<std::string, std::string>> properties;
  // Notes for stderr (e.g. a CAD face that was skipped); the app prints them once the command succeeded,
  // so that a refusal stays one line.
  std::vector<std::string> warnings;

  // Adds a face using the surface's whole domain.
  void addFace(std::shared_ptr<const Surface> surface, std::string name = {}) {
    ModelFace f;
    f.domain = surface->domain();
    f.surface = std::move(surface);
    f.name = std::move(name);
    faces.push_back(std::move(f));
  }
};

}  // namespace ab
