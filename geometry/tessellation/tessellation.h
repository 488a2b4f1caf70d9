#pragma once
// Tessellation: a SurfaceModel as one triangle mesh whose vertices remember where on the surface they lie
// (face, native u, v), with the exact normal and one float value per requested attribute, filled by
// computeAttributes (the code `probe` uses). Every face is cut at its knot-span breaks (NURBS) or is one
// span (other surfaces), and each face gets a tensor grid whose lines include every span break, so knot
// lines are exactly mesh edges and edges carry a tag (patch boundary, span boundary, interior). Density
// follows a chordal tolerance and a maximum edge length, under a cap on the triangle count; the strategy
// is described in docs/architecture.md, section "Tessellation". Faces with trim loops keep the triangles
// that reach into the trimmed region, with their outside corners moved onto the loops. Vertices are not
// shared between faces.
//
// The mesh is an OpenMesh TriMesh inside (tessellation.cpp); this header shows plain arrays only, indexed
// by vertex (positions .. attributeValues) or by triangle (3 indices each, counter-clockwise seen from
// the side Su x Sv points to). Construction is multithreaded and deterministic: the same model and
// options give the same arrays for any thread count.
#include "base/input_error.h"
#include "geometry/model/attribute_sampler.h"
#include "geometry/model/attributes.h"
#include "geometry/model/scalar_field.h"
#include "geometry/model/surface_model.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ab {

struct FaceGrid;
class Progress;

struct TessellationOptions {
  // Largest allowed distance between a triangle and the surface point at the same (u,v), in model units
  // (estimated from sampled second derivatives, see docs). <= 0: 1e-3 of the bounding-box diagonal.
  double chordalTolerance = 0.0;
  // Largest edge length in model units (estimated from sampled first derivatives); 0: no limit.
  double maxEdgeLength = 0.0;
  // Upper bound on the triangle count: when the tolerance asks for more, all faces are coarsened by the
  // same factor. Every knot span keeps at least one cell (two triangles): when even that exceeds the cap,
  // the constructor throws GeometryError (a cap is a cap, never silently exceeded).
  std::size_t maxTriangles = 4'000'000;
  // Worker threads; 0: hardwareThreads() (base/parallel_for.h).
  int threads = 0;
  // Grids to reuse instead of planning new ones (one per face, from an earlier tessellation of faces with
  // the same span breaks, e.g. before a control point moved): the viewer's edits keep the triangles where
  // the surface did not change. The tolerance options are then not used.
  const std::vector<FaceGrid>* grids = nullptr;
  // How vertices are evaluated (geometry/model/attribute_sampler.h): the batch evaluator for plain NURBS faces, or
  // point by point. Both give the same bits; the choice is for tests and benchmarks.
  EvaluationPath evaluation = EvaluationPath::Batch;
  // Parameters of each requested attribute, in request order (AttributeSpec::params; GeometricAttributes::value);
  // missing entries: the catalogue's defaults (geometry/model/attribute_catalogue.h).
  std::vector<glm::dvec4> attributeParams;
  // Memory budget: the planned grids' estimated footprint (vertices, triangles, OpenMesh connectivity)
  // is checked against it before anything is allocated. 0: half of the physical memory.
  std::size_t maxBytes = 0;
  // Tessellation::edges(), and OpenMesh's connectivity that tags them. false (the render's preparation, which
  // reads no edge): neither is built, and the triangles keep the candidates as chosen (where OpenMesh cannot link
  // a triangle, at a corner that trimming left pinched, it would get copies of its vertices: same locations and
  // values); a vertex without an exact normal then averages its neighbours' through the triangle list.
  bool edges = true;
  // Phases "tessellating: planning" (knot spans sampled), "tessellating: vertices" and "tessellating: meshing"
  // (base/progress.h); null: not reported.
  Progress* progress = nullptr;
};

// Thrown before tessellating when the planned mesh would not fit a limit: the triangle cap
// (TessellationOptions::maxTriangles, also when the mesh would outgrow 32-bit indices) or the memory
// budget. The layer that knows which option or scene key set the limit names it.
class TessellationLimitError : public GeometryError {
 public:
  enum class Limit { Triangles, Memory };
  TessellationLimitError(Limit limit, const std::string& what) : GeometryError(what), limit_(limit) {}
  Limit limit() const { return limit_; }

 private:
  Limit limit_;
};

// A tessellation refusal as a user reads it: the memory budget's message as it is, a triangle cap's after
// `capName` (the option or scene key that set the cap, e.g. "--max-triangles: "), any other after
// "tessellation: ".
std::string tessellationRefusal(const GeometryError& e, std::string_view capName = "tessellation: ");

enum class EdgeTag : std::uint8_t {
  Interior,       // inside a knot span
  SpanBoundary,   // on a knot line (interior span break) of a face
  PatchBoundary,  // on the boundary of a face: its domain rectangle, or a trim boundary
};

struct TessellationEdge {
  std::uint32_t a = 0, b = 0;  // vertex indices, a < b
  EdgeTag tag = EdgeTag::Interior;
};

// The tensor grid of one face: parameter values of its grid lines (increasing, first and last are the
// domain ends) and which of them are span breaks. Where the parameterization jumps (the sub-face tiles of
// a subdivision n-gon) a break appears twice, as the largest double below it and as itself, so that each
// side is evaluated on its own tile; the zero-width cells in between are not triangulated.
struct FaceGrid {
  std::vector<double> u, v;
  std::vector<bool> uIsBreak, vIsBreak;  // same sizes as u and v; true at the domain ends too
};

class Tessellation {
 public:
  // Throws GeometryError for a model without faces or a face without a surface.
  Tessellation(const SurfaceModel& model, std::vector<Attribute> attributes, const TessellationOptions& options = {});
  ~Tessellation();
  Tessellation(Tessellation&&) noexcept;
  Tessellation& operator=(Tessellation&&) noexcept;

  std::size_t vertexCount() const;
  std::size_t triangleCount() const;

  // Per vertex.
  const std::vector<glm::dvec3>& positions() const;
  // Exact unit normals along Su x Sv; NaN where undefined (poles, collapsed edges).
  const std::vector<glm::dvec3>& normals() const;
  // Finite unit normals for shading: the exact normal where defined, otherwise the average of the
  // neighbouring vertices' normals (or of the adjacent triangles' normals).
  const std::vector<glm::vec3>& shadingNormals() const;
  const std::vector<std::int32_t>& faceIds() const;
  const std::vector<double>& u() const;
  const std::vector<double>& v() const;
  SurfaceLocation location(std::size_t vertex) const;

  // The requested attributes in request order and their values per vertex (NaN where undefined).
  const std::vector<Attribute>& attributes() const;
  const std::vector<float>& attributeValues(std::size_t attributeIndex) const;
  // The parameters attribute i was evaluated with (TessellationOptions::attributeParams or the defaults).
  const glm::dvec4& attributeParams(std::size_t attributeIndex) const;
  // Index into attributes() or nullopt when the attribute was not requested.
  std::optional<std::size_t> attributeIndex(Attribute a) const;

  // Non-geometric attributes (geometry/model/scalar_field.h): addField evaluates `field` at every vertex (its
  // location and position; threads as TessellationOptions) and keeps the values as one more vertex property
  // named `name`; returns its index into fieldNames(). `modelFaces` maps the tessellated model's face indices
  // to those the field knows (a tessellation of some faces of a larger model); empty: the same.
  std::size_t addField(const std::string& name, const ScalarField& field, std::span<const int> modelFaces = {},
                       int threads = 0);
  const std::vector<std::string>& fieldNames() const;
  const std::vector<float>& fieldValues(std::size_t fieldIndex) const;

  // 3 vertex indices per triangle.
  const std::vector<std::uint32_t>& triangles() const;
  // Every mesh edge once, with its tag.
  const std::vector<TessellationEdge>& edges() const;

  // Grid of face f. On trimmed faces, cells outside the loops are not in the mesh and grid points just
  // outside are moved onto the loops, so their (u,v) are not grid values.
  const FaceGrid& faceGrid(int face) const;
  int faceCount() const;

  // The chordal tolerance actually aimed at (after the default and the triangle cap were applied) and
  // whether the cap coarsened the mesh.
  double effectiveTolerance() const;
  bool capped() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ab
