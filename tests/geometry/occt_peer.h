#pragma once
// The OpenCASCADE twin of a NurbsSurface, for differential tests and benchmarks: the same poles,
// weights and knots built as a Geom_BSplineSurface, which OCCT evaluates with its own code (BSplSLib),
// so agreement is evidence rather than a restatement. OCCT types stay inside tests and benchmarks.
#include "geometry/nurbs/nurbs_surface.h"

#include <Geom_BSplineSurface.hxx>

namespace ab::test {

// Poles (i,j) with i along u, weights (omitted when the surface is not rational), distinct knots with
// multiplicities taken from our flat knot vectors. OCCT accepts unclamped non-periodic knot vectors
// the same way: its parameter range then runs from flat knot `degree` to flat knot `count`, as ours.
Handle(Geom_BSplineSurface) toOcctSurface(const NurbsSurface& surface);

}  // namespace ab::test

namespace ab::test {

// The other way: an OCCT B-spline surface (e.g. after OCCT's own knot insertion) as a NurbsSurface.
NurbsSurface fromOcctSurface(const Geom_BSplineSurface& surface);

}  // namespace ab::test
