// blocks.frag: gathers the interpolated data and its screen-space gradients into a FragmentInput and lets
// the shared shadeFragment (kernels/attribute_blocks.h) decide the colour, exactly as the CPU renderer does.
in vec3 vToEye;
in vec3 vNormal;
in vec2 vSt;
in vec2 vUv;
in vec3 vBary;
flat in int vFace;
flat in ivec3 vTri;
#if defined(AB_CORNER_VALUES) && AB_CORNER_VALUES != 0
flat in vec4 vCornerValues[3 * kMaxSlots / 4];  // blocks.vert

vec3 cornerValues(int slot) {
  int q = slot >> 2, k = slot & 3;
  vec4 a = q == 0 ? vCornerValues[0] : q == 1 ? vCornerValues[1] : vCornerValues[2];
  vec4 b = q == 0 ? vCornerValues[3] : q == 1 ? vCornerValues[4] : vCornerValues[5];
  vec4 c = q == 0 ? vCornerValues[6] : q == 1 ? vCornerValues[7] : vCornerValues[8];
  return vec3(a[k], b[k], c[k]);
}
#endif

#if defined(AB_VALUES_PASS) && AB_VALUES_PASS != 0
// The values pass of GlRenderer's value cache: every slot's value, slot s in target s / 4, component s % 4.
layout(location = 0) out vec4 outValues0;
layout(location = 1) out vec4 outValues1;
layout(location = 2) out vec4 outValues2;
#else
layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outData;  // packPixelData (kernels/gpu_layout.h)
#endif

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
#if defined(AB_VALUES_PASS) && AB_VALUES_PASS != 0
  float v[kMaxSlots];
  allSlotValues(f, v);
  outValues0 = vec4(v[0], v[1], v[2], v[3]);
  outValues1 = vec4(v[4], v[5], v[6], v[7]);
  outValues2 = vec4(v[8], v[9], v[10], v[11]);
#else
  int slot;
  float value;
  vec4 color = shadeFragment(f, slot, value);
  if (color.a == 0.0) discard;
  outColor = color;
  outData = packPixelData(value, vUv, vFace, slot);
#endif
}
