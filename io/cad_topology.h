#pragma once
// Private to io/ (OpenCASCADE types): the B-rep topology around the faces. IGES files often hold trimmed
// surfaces that share no edges (each face has its own copy of every boundary curve); CAD viewers sew
// them first, and so do we: BRepBuilderAPI_Sewing with the file's resolution as tolerance merges boundary
// edges that coincide, so neighbouring faces use one edge. The face order stays that of the file.
#include "geometry/model/surface_model.h"

#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>

#include <string>
#include <vector>

namespace ab::cad {

// The faces of `shape` in explorer order (the order of the file).
std::vector<TopoDS_Face> shapeFaces(const TopoDS_Shape& shape);

// The tolerance to sew with: the largest of the file's resolution (IGES global section; 0: none), the
// largest edge tolerance the reader left on the shape (how far its pcurves and 3D curves disagree) and
// 1e-6 of the bounding-box diagonal (round-off of the written coordinates); `source` says which won.
struct SewingTolerance {
  double value = 0.0;
  std::string source;
};
SewingTolerance sewingTolerance(const TopoDS_Shape& shape, double fileResolution);

// Sews `faces` with `tolerance` (model units) and returns the sewn face for each input face, in the same
// order (a face sewing left alone comes back unchanged). Never throws: on an OCCT failure the faces come
// back as given.
std::vector<TopoDS_Face> sewFaces(const std::vector<TopoDS_Face>& faces, double tolerance);

// Edge use among `faces`: edges bounding two or more distinct faces, seam edges (a closed face meets itself
// there; they bound one face twice and are not shared) and all distinct edges. `continuity` counts its
// records alike: "shared_edges" between two faces, "seams" of one.
struct EdgeSharing {
  int shared = 0;
  int seams = 0;
  int total = 0;
};
EdgeSharing countSharedEdges(const std::vector<TopoDS_Face>& faces);

// The deflection edges are sampled with: 1e-5 of the faces' bounding-box diagonal, 100 times finer than
// the default tessellation tolerance (1e-3 of the diagonal).
double edgeSampleDeflection(const std::vector<TopoDS_Face>& faces);

// Fills model.edges and each converted face's ModelFace::boundary from the wires of `faces` (face k of
// `faces` is model.faces[k]; faces with converted[k] false get no boundary and no edge uses). Each distinct
// edge (TopoDS IsSame) becomes one ModelEdge, its 3D curve sampled by GCPnts_TangentialDeflection to
// `deflection` (model units) and 0.05 rad, its ends set to its B-rep vertices' points so that every edge
// meeting at a vertex ends at the same point; each (face, orientation) in which it bounds a face is one
// EdgeUse with the pcurve evaluated at the same curve parameters. Never throws on OCCT failures: an edge
// that cannot be sampled leaves its faces without boundary (they are tessellated on their grid alone).
void buildEdgeTopology(const std::vector<TopoDS_Face>& faces, const std::vector<bool>& converted, double deflection,
                       SurfaceModel& model);

}  // namespace ab::cad
