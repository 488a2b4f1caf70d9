#pragma once
// TriangleIndex: an Embree BVH over a triangle mesh, for the two spatial queries that seed exact surface
// queries: the first triangle a ray hits (picking) and the triangles nearest to a point (point inversion,
// rtcPointQuery). Positions are kept in double beside Embree's float copy, so distances and barycentric
// coordinates are computed in double; Embree only prunes. No Embree type appears here. Thread-safe queries
// after construction.
#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace ab {

struct TriangleRayHit {
  std::uint32_t triangle = 0;
  glm::dvec3 bary{1.0, 0.0, 0.0};  // weights of the triangle's three corners
  double t = 0.0;                  // ray parameter of the hit (origin + t * direction)
};

struct TriangleNear {
  std::uint32_t triangle = 0;
  glm::dvec3 bary{1.0, 0.0, 0.0};  // of the triangle's point nearest to the query
  double distance = 0.0;
};

class TriangleIndex {
 public:
  // `triangles`: 3 indices into `positions` per triangle. Throws std::runtime_error when Embree fails.
  TriangleIndex(std::vector<glm::dvec3> positions, std::vector<std::uint32_t> triangles);
  // For ray hits only (intersect: the triangle and its barycentric weights), as for visibility tests over
  // millions of triangles: neither copy is kept (triangle(), position() and nearest() are not available) and
  // Embree builds a compact BVH of medium quality (a third of the memory of the high-quality one, built faster;
  // the nearest hit is the same up to ties on shared edges).
  struct RaysOnly {};
  TriangleIndex(const std::vector<glm::dvec3>& positions, const std::vector<std::uint32_t>& triangles, RaysOnly);
  ~TriangleIndex();
  TriangleIndex(const TriangleIndex&) = delete;
  TriangleIndex& operator=(const TriangleIndex&) = delete;

  std::size_t triangleCount() const { return triangleCount_; }
  const std::uint32_t* triangle(std::uint32_t t) const { return triangles_.data() + 3 * static_cast<std::size_t>(t); }
  const glm::dvec3& position(std::uint32_t vertex) const { return positions_[vertex]; }

  // The nearest hit with t > tnear, or nothing.
  std::optional<TriangleRayHit> intersect(const glm::dvec3& origin, const glm::dvec3& direction,
                                          double tnear = 0.0) const;

  // Every triangle whose distance to x is at most (distance of the nearest triangle) + slack, nearest first.
  // Empty only for an empty mesh.
  std::vector<TriangleNear> nearest(const glm::dvec3& x, double slack) const;

 private:
  struct Embree;
  void build(const std::vector<glm::dvec3>& positions, const std::vector<std::uint32_t>& triangles, bool compact);
  std::size_t triangleCount_ = 0;
  std::vector<glm::dvec3> positions_;
  std::vector<std::uint32_t> triangles_;
  std::unique_ptr<Embree> embree_;
};

// The point of triangle abc nearest to p as barycentric weights (Ericson, Real-Time Collision Detection 5.1.5).
glm::dvec3 closestPointBarycentric(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

}  // namespace ab
