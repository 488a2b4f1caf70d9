#pragma once
// The reference evaluation of a control mesh's limit surface through OpenSubdiv's Bfr (one Bfr::Surface and
// its patch points per face): what SubdivFace evaluated before it shared one patch table per mesh, kept as
// the independent reference the tests compare the patch-table path with. Same (face, s, t)
// parameterization as SubdivFace (subdiv_surface.h). Not for hot paths: it builds a Bfr surface per face.
#include "geometry/model/surface.h"
#include "geometry/subdiv/subdiv_surface.h"

#include <memory>

namespace ab {

class SubdivBfrReference {
 public:
  SubdivBfrReference(const ControlMesh& mesh, SubdivScheme scheme);
  ~SubdivBfrReference();
  SubdivBfrReference(const SubdivBfrReference&) = delete;
  SubdivBfrReference& operator=(const SubdivBfrReference&) = delete;

  // P and derivatives of face `face` at (s,t); NaN off the surface or without a limit surface.
  SurfaceSample evaluate(int face, double s, double t) const;
  bool hasLimitSurface(int face) const;
  bool isRegular(int face) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ab
