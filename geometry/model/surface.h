#pragma once
// Surface: one parametric patch S(u,v) that can be evaluated with derivatives up to order two.
// Implementations are NurbsSurface (exact rational tensor-product B-splines) and SubdivFace (one base
// face of a subdivision control mesh, evaluated on its limit surface). Evaluation never throws and never
// allocates, so it can sit in hot loops; queries outside the domain are the caller's business (the CLI
// checks them against ParamDomain first).
#include "kernels/nurbs_basis.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ab {

// Where on a model: face index and the face's native parameters (NURBS knot values; for a subdivision
// face its local (s,t) in [0,1]^2).
struct SurfaceLocation {
  int face = 0;
  double u = 0.0;
  double v = 0.0;
};

// A closed rectangle [u0,u1] x [v0,v1] in parameter space.
struct ParamDomain {
  double u0 = 0.0, u1 = 1.0, v0 = 0.0, v1 = 1.0;

  // Tolerance is relative to the domain's extent, so that values printed with %.17g round-trip inside.
  bool contains(double u, double v, double relTol = 1e-12) const {
    double tu = relTol * (u1 - u0 > 0 ? u1 - u0 : 1.0), tv = relTol * (v1 - v0 > 0 ? v1 - v0 : 1.0);
    return u >= u0 - tu && u <= u1 + tu && v >= v0 - tv && v <= v1 + tv;
  }
};

// What was evaluated at one (u,v): position and partial derivatives up to order two (p, su, sv, suu, suv,
// svv, zero-initialized). The struct of the shared kernels, so geometry and the shaders pass the same type.
using SurfaceSample = shared::SurfaceDerivs;

// Which side of a parameter break (knot line, span boundary) an evaluation takes: the span below the
// value (limits from the left) or the one above it (from the right; also what evaluate() does).
enum class ParamSide { Below, Above };

// All partial derivatives up to order three at one (u,v): d[k][l] = d^(k+l) S / du^k dv^l for k + l <= 3
// (d[0][0] is the point). Entries above `order` are NaN.
struct SurfaceDerivatives {
  static constexpr int kMaxOrder = 3;
  glm::dvec3 d[kMaxOrder + 1][kMaxOrder + 1];
  int order = 0;
};

// One interior knot line of a face: the iso-parameter line direction = value (direction 0: u = value, the
// line runs along v; 1: v = value), the knot's multiplicity and the degree in that direction, so that the
// surface is C^(degree - multiplicity) across it in its own parameterization.
struct KnotLine {
  int direction = 0;
  double value = 0.0;
  int multiplicity = 1;
  int degree = 1;
};

// A straight piece of a face's boundary in its parameter plane, from (u0,v0) to (u1,v1); the face lies
// to the left of the direction of travel in the (u,v) plane.
struct ParamSegment {
  double u0, v0, u1, v1;
};

class NurbsSurface;

// How a patch's whole domain splits into spans: break values along u and v, domain ends included (NURBS: the
// distinct knots; a subdivision n-gon: Bfr's sub-face tiles; otherwise just the ends).
struct SpanLayout {
  std::vector<double> breaksU, breaksV;
  // The parameterization jumps at the interior breaks (sub-face tiles): each side belongs to its own tile.
  bool seams = false;
};

// The NURBS behind a patch, for exact per-pixel evaluation and knot listings: the surface in its own
// parameters and the breaks of the native -> NURBS half-angle maps (empty: identity; see
// geometry/nurbs/reparam_nurbs_surface.h). offset != 0: the patch is not that surface but its offset S + offset N
// (geometry/nurbs/offset_surface.h), which shares its knots and parameters.
struct NurbsData {
  const NurbsSurface* surface = nullptr;
  std::vector<double> mapBreaksU, mapBreaksV;
  double offset = 0.0;
};

// The control-mesh face a limit patch belongs to: the mesh's identity and the face's corner vertices in
// order, so that a tessellation can cut shared edges of neighbouring faces alike. Empty for other patches.
struct ControlFace {
  const void* mesh = nullptr;
  std::vector<int> corners;
  // The mesh's index of edge k (corner k to corner k + 1), one per corner, where the mesh numbers its edges
  // (subdivision meshes: OpenSubdiv's base level); empty where it does not (then shared edges are found by corners).
  std::vector<int> edges;
};

struct GpuFaceEncoder;
struct GeometricAttributes;

// Geometric attributes (geometry/model/attributes.h) of many points of one surface at once: out[i] at (u[i],
// v[i]). Safe to call from several threads at once.
class BatchAttributeEvaluator {
 public:
  virtual ~BatchAttributeEvaluator() = default;
  virtual void evaluate(std::span<const double> u, std::span<const double> v,
                        std::span<GeometricAttributes> out) const = 0;
};

// What consumers ask a patch is answered here (span layout, triangle or not, NURBS data, control face), so
// no consumer needs to know which implementation it holds.
class Surface {
 public:
  virtual ~Surface() = default;
  // The parameter rectangle on which the surface is defined.
  virtual ParamDomain domain() const = 0;
  // P and all partial derivatives up to order two at (u,v); (u,v) should lie in domain().
  virtual SurfaceSample evaluate(double u, double v) const = 0;
  // P alone at (u,v), bit for bit evaluate(u, v).p; surfaces that can skip the derivatives do (NURBS: about
  // a third of the work). For code that only measures distances (the mesher's chordal checks).
  virtual glm::dvec3 position(double u, double v) const { return evaluate(u, v).p; }
  // The degree of the one polynomial patch the surface is in each parameter (a regular Catmull-Clark face: 3),
  // 0 where it is not one (or cannot say). NURBS say more through nurbsData(). The tessellation samples such a
  // surface like a NURBS span of that degree instead of as densely as a face around an extraordinary vertex.
  virtual int polynomialPatchDegree() const { return 0; }
  // A box [lo, hi] that holds every point of the surface over its whole domain (the box of control points
  // whose basis functions are non-negative and sum to one, so the surface lies in their convex hull); false
  // where the surface cannot say (the default). Lets `info` skip the faces that cannot widen its bounding box.
  virtual bool controlHullBox(glm::dvec3& lo, glm::dvec3& hi) const {
    (void)lo, (void)hi;
    return false;
  }
  // evaluate() on the tensor grid us x vs, bit for bit: out[a + b * us.size()] = evaluate(us[a], vs[b]).
  // NURBS compute each parameter's basis once (a grid of k x k points costs about 2k basis evaluations
  // instead of 2k^2). out.size() must be us.size() * vs.size().
  virtual void evaluateGrid(std::span<const double> us, std::span<const double> vs,
                            std::span<SurfaceSample> out) const {
    for (std::size_t b = 0; b < vs.size(); ++b)
      for (std::size_t a = 0; a < us.size(); ++a) out[a + b * us.size()] = evaluate(us[a], vs[b]);
  }
  // Short human-readable kind, e.g. "nurbs" or "catmark".
  virtual std::string kind() const = 0;

  // Continuity queries (geometry/analysis/continuity.h). The interior knot lines inside the surface's domain;
  // none for surfaces that are one smooth piece.
  virtual std::vector<KnotLine> knotLines() const { return {}; }
  // Highest derivative order evaluateSided() gives (the default: the two of evaluate()).
  virtual int sidedDerivativeOrder() const { return 2; }
  // One-sided partial derivatives up to sidedDerivativeOrder() at (u,v), taking the span below or above
  // u and v where they sit on a break. The default, for surfaces smooth inside, is evaluate().
  virtual SurfaceDerivatives evaluateSided(double u, double v, ParamSide sideU, ParamSide sideV) const;
  // The boundary of the part `inUse` of the parameter plane as straight segments, counter-clockwise: by
  // default the four sides of the rectangle; faces parameterized over other shapes say so.
  virtual std::vector<ParamSegment> boundarySegments(const ParamDomain& inUse) const;
  // Span breaks over the whole domain (ends included) and whether the parameterization has seams.
  virtual SpanLayout spanLayout() const {
    const ParamDomain d = domain();
    return {{d.u0, d.u1}, {d.v0, d.v1}, false};
  }
  // Only s + t <= 1 of the domain is on the surface (Loop triangles).
  virtual bool isTriangular() const { return false; }
  // The NURBS for exact evaluation, or none.
  virtual std::optional<NurbsData> nurbsData() const { return std::nullopt; }
  // The control-mesh face of a subdivision limit patch, or an empty one.
  virtual ControlFace controlFace() const { return {}; }
  // Whether (u,v) of the domain is on the surface: false in the unused sub-face tiles of an n-gon and
  // beyond s + t = 1 of a Loop triangle (evaluation gives NaN there).
  virtual bool coversParameter(double, double) const { return true; }
  // Exact per-pixel evaluation (geometry/model/gpu_encoding.h): writes what the kind's GPU evaluator reads for
  // the face whose domain in use is `inUse` and returns its kernels/gpu_layout.h tag, kFaceNurbs or
  // kFacePatches; kFaceInterpolated (the default, writing nothing) where the kind has no exact GPU form.
  virtual int encodeForGpu(const ParamDomain& inUse, GpuFaceEncoder& out) const;
  // An evaluator of the geometric attributes of many points of this surface faster than evaluate() and
  // computeAttributes point by point (NURBS: the SIMD batch kernels, to 1e-14 relative), or none.
  virtual std::unique_ptr<BatchAttributeEvaluator> batchEvaluator() const { return nullptr; }
  // What batchEvaluator()->evaluate(u, v, out) writes, without making the evaluator where the kind can
  // (subdivision: one on the stack; the bulk paths meet a million faces a few points each); false where the
  // kind has no batch evaluator (nothing written).
  virtual bool evaluateBatch(std::span<const double> u, std::span<const double> v,
                             std::span<GeometricAttributes> out) const;
  // A hint that this face is evaluated at (u,v) soon: a kind whose faces share large per-mesh arrays
  // (subdivision) asks the CPU to fetch what that evaluation reads, so a walk over a million faces waits for
  // several cache misses at once instead of one after the other. evaluateAttributes gives each point stages
  // 0, 1, 2 in turn, a few points ahead, each stage reading what the one before fetched (subdivision: the
  // face's entries, then its patch, then the patch's control points). Changes no result.
  virtual void prefetch(int /*stage*/, double /*u*/, double /*v*/) const {}
};

// Copies the order-two partials of a sample into derivatives (third order NaN).
SurfaceDerivatives derivativesFromSample(const SurfaceSample& s);

}  // namespace ab
