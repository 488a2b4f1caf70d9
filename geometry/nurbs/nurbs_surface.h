#pragma once
// NurbsSurface: an exact rational (or non-rational) tensor-product B-spline surface of any degree 1..10
// in u and v independently, with any non-decreasing knot vectors (clamped or not, interior
// multiplicities up to the degree, domain not starting at 0). Evaluation is the one Piegl & Tiller
// evaluator of kernels/nurbs_basis.h (A2.1 span, A2.3 basis derivatives, A4.4 rational derivatives), the
// same source the shaders compile. Control points are stored homogeneously (w*x, w*y, w*z, w) with the u
// index fastest, as Wavefront OBJ lists them.
#include "geometry/model/surface.h"
#include "kernels/nurbs_basis.h"

#include <glm/vec4.hpp>

#include <vector>

namespace ab {

inline constexpr int kMaxNurbsDegree = shared::kMaxNurbsDegree;

class NurbsSurface final : public Surface {
 public:
  // controlPoints: Cartesian points, size nu*nv, u index fastest; weights: empty (all 1) or size nu*nv.
  // Throws GeometryError naming what is wrong (degree range, knot count, decreasing knots,
  // non-positive weight, degenerate domain).
  NurbsSurface(int degreeU, int degreeV, std::vector<double> knotsU, std::vector<double> knotsV, int nu, int nv,
               const std::vector<glm::dvec3>& controlPoints, const std::vector<double>& weights = {});

  // From homogeneous control points (w*x, w*y, w*z, w), as homogeneousControlPoints() returns them; the
  // same checks. Copies a surface bit for bit (the CAD reader's child process hands faces back this way).
  static NurbsSurface fromHomogeneous(int degreeU, int degreeV, std::vector<double> knotsU, std::vector<double> knotsV,
                                      int nu, int nv, std::vector<glm::dvec4> cw);

  ParamDomain domain() const override;
  SurfaceSample evaluate(double u, double v) const override;
  glm::dvec3 position(double u, double v) const override;
  void evaluateGrid(std::span<const double> us, std::span<const double> vs,
                    std::span<SurfaceSample> out) const override;
  std::string kind() const override { return rational_ ? "rational nurbs" : "nurbs"; }
  std::vector<KnotLine> knotLines() const override;
  int sidedDerivativeOrder() const override { return SurfaceDerivatives::kMaxOrder; }
  SurfaceDerivatives evaluateSided(double u, double v, ParamSide sideU, ParamSide sideV) const override;

  // All partials up to `order` (<= 3) with the polynomial pieces of the given spans (as findKnotSpan or
  // findKnotSpanSided return them): A2.3 basis derivatives and the general A4.4 quotient rule. Taking the
  // span as input is what one-sided evaluation at a knot needs; evaluate() is the unrolled order-two case.
  SurfaceDerivatives derivativesInSpan(int spanU, int spanV, double u, double v, int order) const;
  SpanLayout spanLayout() const override { return {spanBreaksU(), spanBreaksV(), false}; }
  std::optional<NurbsData> nurbsData() const override { return NurbsData{this, {}, {}}; }
  int encodeForGpu(const ParamDomain& inUse, GpuFaceEncoder& out) const override;  // nurbs_gpu.cpp
  std::unique_ptr<BatchAttributeEvaluator> batchEvaluator() const override;        // nurbs_batch.cpp

  int degreeU() const { return p_; }
  int degreeV() const { return q_; }
  int countU() const { return nu_; }
  int countV() const { return nv_; }
  bool isRational() const { return rational_; }
  const std::vector<double>& knotsU() const { return knotsU_; }
  const std::vector<double>& knotsV() const { return knotsV_; }
  // Homogeneous control point (w*x, w*y, w*z, w) at grid index (i along u, j along v).
  const glm::dvec4& controlPoint(int i, int j) const { return cw_[static_cast<size_t>(j) * nu_ + i]; }
  const std::vector<glm::dvec4>& homogeneousControlPoints() const { return cw_; }
  // The Cartesian control point and weight exactly as given to the constructor (writers use these, so a
  // written file re-reads to the same bits: w*x is recomputed from the same x and w).
  const glm::dvec3& point(int i, int j) const { return points_[static_cast<size_t>(j) * nu_ + i]; }
  double weight(int i, int j) const { return controlPoint(i, j).w; }
  const std::vector<glm::dvec3>& points() const { return points_; }
  std::vector<double> weights() const;

  // Distinct knot values inside the domain, endpoints included (the knot-span boundaries).
  std::vector<double> spanBreaksU() const;
  std::vector<double> spanBreaksV() const;

 private:
  int p_, q_, nu_, nv_;
  bool rational_;
  std::vector<double> knotsU_, knotsV_;
  std::vector<glm::dvec4> cw_;
  std::vector<glm::dvec3> points_;
};

// Span index i with knots[i] <= t < knots[i+1] restricted to the domain [knots[p], knots[n+1]] (t at the
// upper end maps to the last non-empty span). n+1 is the number of control points. (shared::findSpan.)
int findKnotSpan(const std::vector<double>& knots, int degree, int n, double t);

// findKnotSpan with the side chosen at a knot: Above is findKnotSpan; Below takes the non-empty span that
// ends at t (knots[i] < t <= knots[i+1]), so its polynomial gives the limits from the left. Outside the
// interior both give the first or last span.
int findKnotSpanSided(const std::vector<double>& knots, int degree, int n, double t, ParamSide side);

// Basis functions and their derivatives up to order `nd` (<= 3) at t in span i: ders[k][j] is the k-th
// derivative of N_{i-p+j,p}. ders must hold (nd+1) rows of kMaxNurbsDegree+1 values. (shared::basisDerivatives
// up to order two; the third from basisThirdDerivatives.)
void basisFunctionDerivatives(const std::vector<double>& knots, int span, int degree, double t, int nd,
                              double ders[][kMaxNurbsDegree + 1]);
// The third derivatives of the degree `degree` (>= 3) basis in span i, from the second derivatives of the
// degree - 1 basis that shared::basisDerivatives gives (Piegl & Tiller eq. 2.9 differentiated twice).
void basisThirdDerivatives(const std::vector<double>& knots, int span, int degree, double t,
                           double d3[kMaxNurbsDegree + 1]);

// The GPU encoding of a NURBS under its parameter maps (the NURBS kinds' Surface::encodeForGpu): kFaceNurbs, or
// kFaceOffset for the offset of one (NurbsData::offset != 0).
int encodeNurbsForGpu(const NurbsData& data, GpuFaceEncoder& out);

}  // namespace ab
