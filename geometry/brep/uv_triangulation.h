#pragma once
// UvTriangulation: a constrained Delaunay triangulation in a face's (u,v) plane (CGAL's
// Constrained_Delaunay_triangulation_2, kept inside uv_triangulation.cpp so that only that file compiles
// CGAL). The tessellation gives it a face's boundary loops as constraints, then interior points and
// knot-line segments, and takes back the triangles of the region the loops bound (odd nesting depth counted
// across loop edges only, so holes stay out whatever the loops' orientation, and knot-line constraints do
// not cut the region), counter-clockwise in (u,v).
#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace ab {

class UvTriangulation {
 public:
  UvTriangulation();
  ~UvTriangulation();
  UvTriangulation(const UvTriangulation&) = delete;
  UvTriangulation& operator=(const UvTriangulation&) = delete;

  // Inserts a point and returns its id (ids count up from 0 in insertion order); a point at the place of
  // an existing vertex returns that vertex's id.
  std::uint32_t insertPoint(const glm::dvec2& uv);
  // Constrains the segment between two vertices (ids from insertPoint); crossing constraints are split at
  // a new vertex (see points()).
  void insertConstraint(std::uint32_t a, std::uint32_t b);
  // A closed polyline of constraints; `ids` gets the ids of its points (its storage is reused).
  void insertLoop(const std::vector<glm::dvec2>& uv, std::vector<std::uint32_t>& ids);

  // Triangles inside the constrained loops, counter-clockwise, as ids. Vertices that CGAL created where
  // constraints cross get ids after the inserted ones; points() then lists them too. `out` is overwritten
  // (its storage reused: the refinement asks once per round).
  void insideTriangles(std::vector<std::array<std::uint32_t, 3>>& out);
  // True when the segment between two vertices is a constrained edge of the triangulation.
  bool isConstrained(std::uint32_t a, std::uint32_t b) const;
  // (u,v) of every id.
  const std::vector<glm::dvec2>& points() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ab
