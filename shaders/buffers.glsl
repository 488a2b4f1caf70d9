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
layout(std430, binding = kBindingValues) readonly buffer ValuesBuffer { float abValues[]; };
layout(std430, binding = kBindingBandLines) readonly buffer BandLinesBuffer { BandLine abBandLines[]; };
layout(std430, binding = kBindingBandSamples) readonly buffer BandSamplesBuffer { float abBandSamples[]; };
layout(std430, binding = kBindingPatchFaces) readonly buffer PatchFacesBuffer { PatchFace abPatchFaces[]; };
layout(std430, binding = kBindingSubPatches) readonly buffer SubPatchesBuffer { SubPatch abSubPatches[]; };
#if defined(AB_RAMP_TABLE) && AB_RAMP_TABLE != 0
// The ramp table (kernels/attribute_blocks.h rampColor), filled by GlRenderer.
layout(binding = kTextureUnitRampTable) uniform sampler2D abRampTable;
#endif
