// blocks.frag: gathers the interpolated data and its screen-space gradients into a FragmentInput and lets
// the shared shadeFragment (kernels/attribute_blocks.h) decide the colour, exactly as the CPU renderer does.
in vec3 vToEye;
in vec3 vNormal;
in vec2 vSt;
in vec2 vUv;
in vec3 vBary;
flat in int vFace;
flat in ivec3 vTri;

layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outData;  // packPixelData (kernels/gpu_layout.h)

float gradLength(float x) { return length(vec2(dFdx(x), dFdy(x))); }

void main() {
  FragmentInput f;
  f.st = vSt;
  f.uv = vUv;
  f.stGrad = vec2(gradLength(vSt.x), gradLength(vSt.y));
  f.uvGrad = vec2(gradLength(vUv.x), gradLength(vUv.y));
  f.uvDeriv = vec4(dFdx(vUv), dFdy(vUv));
  f.pixel = vec2(gl_FragCoord.x, abParams.viewportHeight - gl_FragCoord.y);
  f.normal = vNormal;
  f.toEye = vToEye;
  f.bary = vBary;
  f.baryGrad = vec3(gradLength(vBary.x), gradLength(vBary.y), gradLength(vBary.z));
  f.face = vFace;
  f.tri = vTri;
  int slot;
  float value;
  vec4 color = shadeFragment(f, slot, value);
  if (color.a == 0.0) discard;
  outColor = color;
  outData = packPixelData(value, vUv, vFace, slot);
}
