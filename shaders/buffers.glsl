// buffers.glsl: the buffer blocks behind the accessor macros of kernels/glsl_compat.h (the C++ side reads the
// same data through ab::shared::Context). Included after kernels/gpu_layout.h, whose binding numbers it uses.
// Parameters and ramps are a uniform block (std140): the same for every pixel of a frame, and llvmpipe loads
// them directly where each storage buffer load is a per-lane loop.
layout(std140, binding = kBindingParams) uniform ParamsBuffer {
  BlockParams abParams;
  RampParams abRamps[kMaxSlots];
};
// Faces, span breaks, knots and control points are uniform blocks too where the scene's arrays fit one
// (GlRenderer defines AB_UNIFORM_FACES etc. as the array lengths, 0: a storage buffer): llvmpipe gathers a
// uniform block element per lane with one vector gather, while a storage buffer element read at a per-pixel
// index (the face, the knot span) is a loop over the SIMD lanes with a branch and a bounds check per lane
// (BENCHMARKS.md). std140 puts each scalar array element in 16 bytes (GlRenderer uploads them padded).
#if defined(AB_UNIFORM_FACES) && AB_UNIFORM_FACES > 0
layout(std140, binding = kBindingFaces) uniform FacesBlock { FaceParams abFaces[AB_UNIFORM_FACES]; };
#else
layout(std430, binding = kBindingFaces) readonly buffer FacesBuffer { FaceParams abFaces[]; };
#endif
#if defined(AB_UNIFORM_BREAKS) && AB_UNIFORM_BREAKS > 0
layout(std140, binding = kBindingBreaks) uniform BreaksBlock { float abBreaks[AB_UNIFORM_BREAKS]; };
#else
layout(std430, binding = kBindingBreaks) readonly buffer BreaksBuffer { float abBreaks[]; };
#endif
#if defined(AB_UNIFORM_KNOTS) && AB_UNIFORM_KNOTS > 0
layout(std140, binding = kBindingKnots) uniform KnotsBlock { double abKnots[AB_UNIFORM_KNOTS]; };
#else
layout(std430, binding = kBindingKnots) readonly buffer KnotsBuffer { double abKnots[]; };
#endif
#if defined(AB_UNIFORM_CONTROL_POINTS) && AB_UNIFORM_CONTROL_POINTS > 0
layout(std140, binding = kBindingControlPoints) uniform ControlPointsBlock {
  dvec4 abControlPoints[AB_UNIFORM_CONTROL_POINTS];
};
#else
layout(std430, binding = kBindingControlPoints) readonly buffer ControlPointsBuffer { dvec4 abControlPoints[]; };
#endif
#if defined(AB_PATCH_TEXELS) && AB_PATCH_TEXELS != 0
// The control point buffer once more as a buffer texture, for the patch faces' per-pixel reads
// (kernels/patch_eval.h): llvmpipe fetches texels of all lanes with one gather, where a storage buffer read
// at a per-pixel index is a loop over the lanes. Float programs: one RGBA32F texel per point; double: two
// RGBA32UI texels (x, y and z, w as 2 x 32-bit words each).
// Patch control point i is the point abPatchPoints[i] (the points the patches share are stored once), the
// indices an R32I buffer texture too; with AB_PATCH_DIRECT (GlRenderer copied the points in patch order) point i.
#if defined(AB_PATCH_DIRECT) && AB_PATCH_DIRECT != 0
#define AB_PATCH_POINT_INDEX(i) (i)
#else
layout(binding = kTextureUnitPatchPoints) uniform isamplerBuffer abPatchPointTexels;
#define AB_PATCH_POINT_INDEX(i) texelFetch(abPatchPointTexels, i).x
#endif
#if defined(AB_EXACT_FLOAT) && AB_EXACT_FLOAT != 0
layout(binding = kTextureUnitControlPoints) uniform samplerBuffer abControlPointTexels;
dvec3 patchControlPoint(int i) { return texelFetch(abControlPointTexels, AB_PATCH_POINT_INDEX(i)).xyz; }
#else
layout(binding = kTextureUnitControlPoints) uniform usamplerBuffer abControlPointTexels;
dvec3 patchControlPoint(int i) {
  int k = AB_PATCH_POINT_INDEX(i);
  uvec4 xy = texelFetch(abControlPointTexels, 2 * k), zw = texelFetch(abControlPointTexels, 2 * k + 1);
  return dvec3(packDouble2x32(xy.xy), packDouble2x32(xy.zw), packDouble2x32(zw.xy));
}
#endif
#else
#if defined(AB_PATCH_DIRECT) && AB_PATCH_DIRECT != 0
dvec3 patchControlPoint(int i) { return abControlPoints[i].xyz; }
#else
layout(std430, binding = kBindingPatchPoints) readonly buffer PatchPointsBuffer { int abPatchPoints[]; };
dvec3 patchControlPoint(int i) { return abControlPoints[abPatchPoints[i]].xyz; }
#endif
#endif
layout(std430, binding = kBindingValues) readonly buffer ValuesBuffer { float abValues[]; };
layout(std430, binding = kBindingBandLines) readonly buffer BandLinesBuffer { BandLine abBandLines[]; };
layout(std430, binding = kBindingBandSamples) readonly buffer BandSamplesBuffer { float abBandSamples[]; };
layout(std430, binding = kBindingPatchFaces) readonly buffer PatchFacesBuffer { PatchFace abPatchFaces[]; };
layout(std430, binding = kBindingSubPatches) readonly buffer SubPatchesBuffer { SubPatch abSubPatches[]; };
#if defined(AB_RAMP_TABLE) && AB_RAMP_TABLE != 0
// The ramp table (kernels/attribute_blocks.h rampColor), filled by GlRenderer.
layout(binding = kTextureUnitRampTable) uniform sampler2D abRampTable;
#endif
