#pragma once
// Newton refinements on one face's exact surface, in double precision, inside the face's domain and trims:
// the point of the face nearest to a point in space (from a seed, e.g. a tessellation triangle) and the
// point where a ray meets the face (from a seed, e.g. a ray-triangle hit). Both are local: the seed picks
// the basin, callers pick the seeds (ClosestPointFinder, the picker). Never throw.
#include "geometry/model/surface_model.h"

#include <glm/vec3.hpp>

namespace ab {

struct ClosestPoint {
  SurfaceLocation location;
  glm::dvec3 point{0.0};
  double distance = 0.0;
  int iterations = 0;      // Newton steps taken
  bool converged = false;  // stopping criterion met (else: iteration cap or precision limit)
};

// Local minimum of |S(u,v) - x| over the face's domain starting at (u,v). Damped Newton on |S - x|^2 / 2
// (Gauss-Newton where the Hessian is not positive definite), steps clamped to the domain; a parameter at
// a domain edge whose gradient points out of the domain is held there. Stops when the tangential residuals
// |Su.(S-x)| / |Su| and |Sv.(S-x)| / |Sv| (of the free parameters) are below 1e-12 * modelSize, when no
// step decreases the distance any more (precision limit) or after 40 steps. On a trimmed face a result
// outside the trimmed region is moved to the nearest point of the trim loops' image (1D Newton along the
// loop segments nearest in space), so the result never lies in a hole.
ClosestPoint refineClosestPoint(const ModelFace& face, int faceIndex, double u, double v, const glm::dvec3& x,
                                double modelSize);

struct RayFaceHit {
  SurfaceLocation location;
  glm::dvec3 point{0.0};
  double t = 0.0;         // ray parameter: point = origin + t * direction
  double residual = 0.0;  // |S(u,v) - (origin + t direction)|
  bool refined = false;   // residual below 1e-12 * modelSize inside the domain and trims
};

// Newton on S(u,v) - (origin + t direction) = 0 for (u, v, t) from the seed (u, v, t), clamped to the
// face's domain, at most 30 steps. When it does not converge inside the trimmed domain the seed is
// returned with refined = false (point: S at the seed). A seed near the seam of a closed face is tried
// again from the seam's other side. `trimSlack` > 0 also accepts a converged point
// outside the trim loops (inside the domain) whose ray parameter is within trimSlack / |direction| of the
// seed's: the seed lies on a mesh triangle whose boundary follows the B-rep edges' discretisation rather
// than the trim polylines, and the exact point under the same pixel is then as valid as the triangle.
RayFaceHit refineRayHit(const ModelFace& face, int faceIndex, double u, double v, double t, const glm::dvec3& origin,
                        const glm::dvec3& direction, double modelSize, double trimSlack = 0.0);

}  // namespace ab
