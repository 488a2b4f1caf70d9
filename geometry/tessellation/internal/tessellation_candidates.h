#pragma once
// Private to the tessellation's sources: the candidate vertices (grid points that kept triangles use, and the
// vertices of B-rep face meshes), what is evaluated at them, and the triangles over them, steps 1 to 3 of
// Tessellation::Tessellation. They are shared because the constructor (tessellation.cpp) runs them and the
// mesh building (tessellation_mesh.cpp) reads their results, while tessellation_candidates.cpp makes them.
#include "geometry/tessellation/internal/brep_face_mesh.h"
#include "geometry/tessellation/tessellation.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace ab {
namespace tessellation_detail {

// A grid vertex that some kept triangle uses, with what was evaluated there.
struct Candidate {
  std::int32_t face;
  std::uint32_t a, b;  // grid indices along u and v; kFree for vertices of B-rep faces (brep_face_mesh.h)
  double u, v;         // the grid point, or for trimmed faces its snap onto the trim loop when outside
};
constexpr std::uint32_t kFree = std::numeric_limits<std::uint32_t>::max();

struct Evaluated {
  std::vector<glm::dvec3> position, normal;
  std::vector<float> values;  // candidate-major, attributeCount per candidate
};

// Step 1: the kept triangles of every face and the grid vertices they use, face by face, in grid order.
// Faces meshed by meshBrepFace keep no grid triangles; their vertices follow as free candidates.
struct CandidateSet {
  std::vector<std::vector<char>> keep;                 // per face, keptTriangles
  std::vector<std::vector<std::int64_t>> candidateOf;  // per face: grid vertex -> candidate or -1
  std::vector<Candidate> candidates;
  std::vector<std::vector<std::uint32_t>> brepTriangles;            // per face, candidate indices
  std::vector<std::pair<std::uint32_t, std::uint32_t>> knotPairs;   // B-rep faces' knot-line edges, sorted
  std::vector<std::pair<std::uint32_t, glm::dvec3>> edgePositions;  // candidates on B-rep edges
  // Per candidate, B-rep faces' vertex positions as meshBrepFace computed them (NaN for grid candidates).
  std::vector<glm::dvec3> brepPoints;
  bool allBrep = true;  // every face meshed by meshBrepFace
};

CandidateSet gatherCandidates(const SurfaceModel& model, const std::vector<FaceGrid>& grids, int threads,
                              const std::vector<BrepFaceMesh>& brep);

// Step 2: position, exact normal and attribute values of every candidate, in parallel, each slot written once.
// `ev` is resized (no allocation when the caller sized it).
void evaluateCandidates(const SurfaceModel& model, const std::vector<Candidate>& candidates,
                        const std::vector<Attribute>& attributes, const std::vector<glm::dvec4>& params,
                        const TessellationOptions& options, Evaluated& ev);

// Step 3: the triangles (candidate indices) and which candidates they reference.
std::vector<std::uint32_t> collectTriangles(const SurfaceModel& model, const std::vector<FaceGrid>& grids,
                                            const CandidateSet& set, const std::vector<glm::dvec3>& position,
                                            double bboxDiagonal, std::vector<char>& referenced);

}  // namespace tessellation_detail
}  // namespace ab
