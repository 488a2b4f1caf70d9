// blocks.vert: pulls the triangle corners from storage buffers (no vertex arrays), so each corner knows
// its barycentric coordinate for the analytic polygon-edge overlay while vertices stay shared. RenderVertex
// and the binding numbers are those of kernels/gpu_layout.h.
layout(std430, binding = kBindingVertices) readonly buffer VerticesBuffer { RenderVertex abVertices[]; };
layout(std430, binding = kBindingIndices) readonly buffer IndicesBuffer { uint abIndices[]; };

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
  gl_Position = uClipFromWorld * vec4(v.position, 1.0);
}
