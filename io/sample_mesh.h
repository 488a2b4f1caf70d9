#pragma once
// The OpenMesh mesh behind SampleSet (io/sample_file.h), private to io: a vertex-only PolyMesh with double
// points, one double vertex property per value column and the placement properties. The readers fill it,
// writeSamplePly hands it to OpenMesh's PLY writer; the persistent properties are the ones a PLY carries.
#include "io/sample_file.h"

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

namespace ab {

struct SamplePointTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
};
using SamplePointMesh = OpenMesh::PolyMesh_ArrayKernelT<SamplePointTraits>;

struct SampleSet::Mesh {
  SamplePointMesh points;
  std::string file;
  Kind kind = Kind::Points;
  int headerLine = 0;
  std::vector<std::string> columns;
  std::vector<OpenMesh::VPropHandleT<double>> values;  // one per column, persistent
  OpenMesh::VPropHandleT<int> face;                    // persistent; parameter rows hold it from the start
  OpenMesh::VPropHandleT<double> u, v, distance;       // persistent
  OpenMesh::VPropHandleT<OpenMesh::Vec3d> surfacePoint;
  OpenMesh::VPropHandleT<int> line;
  bool hasPoints = true;  // false for CSV parameter rows: placement sets the point to the surface's
  bool placed = false;
};

}  // namespace ab
