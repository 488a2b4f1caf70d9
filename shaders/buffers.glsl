// buffers.glsl: the buffer blocks behind the accessor macros of kernels/glsl_compat.h (the C++ side reads the
// same data through ab::shared::Context). Included after kernels/gpu_layout.h, whose binding numbers it uses.
// Parameters and ramps are a uniform block (std140): the same for every pixel of a frame, and llvmpipe loads
// them directly where each storage buffer load is a per-lane loop.
layout(std140, binding = kBindingParams) uniform ParamsBuffer {
  BlockParams abParams;
  RampParams abRamps[kMaxSlots];
};
layout(std430, binding = kBindingFaces) readonly buffer FacesBuffer { FaceParams abFaces[]; };
layout(std430, binding = kBindingBreaks) readonly buffer BreaksBuffer { float abBreaks[]; };
layout(std430, binding = kBindingKnots) readonly buffer KnotsBuffer { double abKnots[]; };
layout(std430, binding = kBindingControlPoints) readonly buffer ControlPointsBuffer { dvec4 abControlPoints[]; };
layout(std430, binding = kBindingValues) readonly buffer ValuesBuffer { float abValues[]; };
layout(std430, binding = kBindingBandLines) readonly buffer BandLinesBuffer { BandLine abBandLines[]; };
layout(std430, binding = kBindingBandSamples) readonly buffer BandSamplesBuffer { float abBandSamples[]; };
layout(std430, binding = kBindingPatchFaces) readonly buffer PatchFacesBuffer { PatchFace abPatchFaces[]; };
layout(std430, binding = kBindingSubPatches) readonly buffer SubPatchesBuffer { SubPatch abSubPatches[]; };
