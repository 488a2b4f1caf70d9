// blocks.vert: pulls the triangle corners from storage buffers (no vertex arrays), so each corner knows
// its barycentric coordinate for the analytic polygon-edge overlay while vertices stay shared. RenderVertex
// and the binding numbers are those of kernels/gpu_layout.h.
layout(std430, binding = kBindingVertices) readonly buffer VerticesBuffer { RenderVertex abVertices[]; };
layout(std430, binding = kBindingIndices) readonly buffer IndicesBuffer { uint abIndices[]; };
layout(std430, binding = kBindingTriangleSpans) readonly buffer TriangleSpansBuffer { ivec2 abTriangleSpans[]; };

uniform mat4 uClipFromWorld;
uniform vec3 uEye;

// The value cache's two passes (gl_renderer.h) must rasterize the same fragments.
invariant gl_Position;

out vec3 vToEye;
out vec3 vNormal;
out vec2 vSt;
out vec2 vUv;
out vec3 vBary;
flat out int vFace;
flat out ivec3 vTri;
flat out ivec2 vSpan;  // the triangle's knot spans (FragmentInput::span)
#if defined(AB_CORNER_VALUES) && AB_CORNER_VALUES != 0
// Every slot's value at the triangle's three corners: corner c, slot s in [3 c + s / 4][s % 4] (cornerValues in
// blocks.frag).
flat out vec4 vCornerValues[3 * kMaxSlots / 4];
// The shared kernels declare it for the fragment stage; this stage shades nothing but links them too.
vec3 cornerValues(int slot) { return vec3(0.0); }
#endif

#if defined(AB_FLAT_SPAN) && AB_FLAT_SPAN != 0
// The triangle's control block: control point (spanU - p + k, spanV - q + l) in [l (AB_MAX_DEGREE + 1) + k]
// (spanControlPoint in blocks.frag; the kernels declare it for both stages).
flat out dvec4 vSpanCps[(AB_MAX_DEGREE + 1) * (AB_MAX_DEGREE + 1)];
dvec4 spanControlPoint(int i) { return dvec4(0.0); }
#endif

void main() {
  uint vi = abIndices[gl_VertexID];
  RenderVertex v = abVertices[vi];
  int corner = gl_VertexID % 3;
  vBary = vec3(corner == 0 ? 1.0 : 0.0, corner == 1 ? 1.0 : 0.0, corner == 2 ? 1.0 : 0.0);
  vToEye = uEye - v.position;
  vNormal = v.normal;
  vSt = v.st;
  vUv = v.uv;
  vFace = v.face;
  int first = gl_VertexID - corner;
  vTri = ivec3(abIndices[first], abIndices[first + 1], abIndices[first + 2]);
  vSpan = abTriangleSpans[gl_VertexID / 3];
#if defined(AB_FLAT_SPAN) && AB_FLAT_SPAN != 0
  FaceParams fp = abFaces[v.face];
  int p = fp.degreeU, q = fp.degreeV;
  int base = fp.firstControlPoint + (vSpan.y - q) * fp.countU + vSpan.x - p;
  bool nurbs = fp.kind == kFaceNurbs && vSpan.x >= 0 && vSpan.y >= 0;
  for (int l = 0; l <= AB_MAX_DEGREE; ++l)
    for (int k = 0; k <= AB_MAX_DEGREE; ++k)
      vSpanCps[l * (AB_MAX_DEGREE + 1) + k] =
          nurbs && k <= p && l <= q ? abControlPoints[base + l * fp.countU + k] : dvec4(0.0);
#endif
  gl_Position = uClipFromWorld * vec4(v.position, 1.0);
#if defined(AB_CORNER_VALUES) && AB_CORNER_VALUES != 0
  int n = abParams.slotCount;
  for (int c = 0; c < 3; ++c)
    for (int s = 0; s < kMaxSlots; ++s) vCornerValues[3 * c + (s >> 2)][s & 3] = s < n ? abValues[vTri[c] * n + s] : 0.0;
#endif
}
