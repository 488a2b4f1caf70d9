// kernels_test.comp: evaluates every surface attribute of a face at double-precision (u,v) through the
// shared kernels (nurbs_eval.h -> nurbs_basis.h -> attribute_formulas.h), for the C++/GLSL property test of
// tests/render (kernels_property_test.cpp). One invocation per case; undefined values are flagged 0.
layout(local_size_x = 1) in;
struct EvalCase {
  dvec2 uv;
  ivec2 face;  // x: face index, y: unused
  ivec2 pad;
};
layout(std430, binding = kBindingTestInput) readonly buffer EvalCasesBuffer { EvalCase abEvalCases[]; };
layout(std430, binding = kBindingTestOutput) writeonly buffer EvalResultsBuffer { double abEvalResults[]; };
layout(std430, binding = kBindingTestFlags) writeonly buffer EvalDefinedBuffer { int abEvalDefined[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  EvalCase c = abEvalCases[i];
  SurfaceDerivs s;
  bool ok = evaluateFace(c.face.x, c.uv.x, c.uv.y, ivec2(-1), s);
  AttributeValues a = geometricAttributes(s);
  // The parameters of parameterised attributes come with ramp 0 of the uniform block.
  for (int code = 0; code < kSurfaceAttributeEnd; ++code) {
    double x = surfaceAttributeValue(a, code, dvec4(abRamps[0].attributeParams));
    abEvalResults[int(i) * kSurfaceAttributeEnd + code] = x;
    abEvalDefined[int(i) * kSurfaceAttributeEnd + code] = ok && !isnan(x) ? 1 : 0;
  }
}
