#pragma once
// Shared by tests/io/watertight_test.cpp and benchmarks/tessellation_bench.cpp: crack measure of a
// triangle soup, and the same faces meshed by OpenCASCADE's BRepMesh_IncrementalMesh.
#include <glm/vec3.hpp>

#include <TopoDS_Face.hxx>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ab::test {

struct Soup {
  std::vector<glm::dvec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// Welds points closer than eps and returns the total length of the edges that exactly one
// non-degenerate triangle uses (naked edges: cracks and the model's open boundary).
double nakedEdgeLength(const Soup& soup, double eps);

// The faces of a STEP or IGES file as attrblocks' reader sees them (IGES sewn with the reader's tolerance).
std::vector<TopoDS_Face> readOcctFaces(const std::string& path);

// Bounding-box diagonal of the faces.
double facesDiagonal(const std::vector<TopoDS_Face>& faces);

// BRepMesh_IncrementalMesh of the faces with use[k] at `deflection` (angular 0.5, as its default), one
// soup; `mesh` false only collects an existing triangulation.
Soup brepMeshSoup(const std::vector<TopoDS_Face>& faces, const std::vector<bool>& use, double deflection,
                  bool mesh = true);

}  // namespace ab::test
