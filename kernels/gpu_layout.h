// gpu_layout.h: the one description of the CPU/GPU contract of an Attribute Blocks rendering, compiled as
// GLSL (std430 shader storage blocks, the std140 uniform block of parameters and ramps, the vertex pulled by
// blocks.vert, the data target of blocks.frag) and as C++ (what PreparedScene fills, GlRenderer uploads and
// CpuRenderer reads). Members are scalars in groups of four or 16-byte vectors (no scalar arrays), so std430
// and std140 offsets equal the C++ offsets without padding rules; the
// C++ side static_asserts the sizes. Fields have names: no consumer reads `.w` of a packed vector.
#ifndef AB_KERNELS_GPU_LAYOUT_H
#define AB_KERNELS_GPU_LAYOUT_H

#if defined(__cplusplus)
#include "kernels/attribute_codes.h"
#include "kernels/glsl_compat.h"
#endif

AB_NAMESPACE_BEGIN

AB_CONST int kMaxSlots = 12;      // attributes of one scene (the layout, the background, the legends)
AB_CONST int kMaxRampStops = 16;  // colour stops of one ramp
AB_CONST int kMaxCells = 64;      // kr * kc of the lens layout
// Texels per ramp of the ramp table (attribute_blocks.h rampColor): a continuous ramp's colour is that of
// the 1/4096 of [0,1] its position falls in, within 0.1 of an 8-bit level of the exact interpolation
// between stops for the named ramps.
AB_CONST int kRampTableSize = 4096;
// Texture unit of the ramp table (GL programs defining AB_RAMP_TABLE): RGBA32F, kRampTableSize x kMaxSlots,
// texel (i, slot).
AB_CONST int kTextureUnitRampTable = 1;
// Texture unit of the control points as a buffer texture (GL programs defining AB_PATCH_TEXELS).
AB_CONST int kTextureUnitControlPoints = 2;
// Texture unit of the patch point indices (kBindingPatchPoints) as an R32I buffer texture, with AB_PATCH_TEXELS.
AB_CONST int kTextureUnitPatchPoints = 3;

// Buffer binding points (shaders/buffers.glsl, blocks.vert, GlRenderer, the GLSL tests). kBindingParams is a
// uniform buffer binding (std140; llvmpipe loads uniform blocks directly, while every storage buffer load is
// a loop over the SIMD lanes with a bounds check each), the others shader storage buffer bindings.
AB_CONST int kBindingParams = 0;         // BlockParams + RampParams[kMaxSlots]
AB_CONST int kBindingFaces = 1;          // FaceParams per visible face
AB_CONST int kBindingBreaks = 2;         // float span breaks
AB_CONST int kBindingKnots = 3;          // double knots (and half-angle map breaks)
AB_CONST int kBindingControlPoints = 4;  // dvec4 homogeneous control points
AB_CONST int kBindingVertices = 5;       // RenderVertex
AB_CONST int kBindingValues = 6;         // float per vertex and slot
AB_CONST int kBindingIndices = 7;        // uint triangle corners
AB_CONST int kBindingTestInput = 8;      // compute-shader tests only
AB_CONST int kBindingTestOutput = 9;
AB_CONST int kBindingTestFlags = 10;
AB_CONST int kBindingBandLines = 11;    // BandLine: continuity bands on knot lines and shared edges
AB_CONST int kBindingBandSamples = 12;  // float values along the band lines
// Exact evaluation of subdivision faces that are not one polynomial patch (kernels/patch_eval.h); numbered
// apart from the others so that later additions above do not collide.
AB_CONST int kBindingPatchFaces = 16;     // PatchFace per visible face
AB_CONST int kBindingSubPatches = 17;     // SubPatch: OpenSubdiv patch table entries
AB_CONST int kBindingTriangleSpans = 18;  // ivec2 per triangle: its NURBS knot spans (PreparedScene::triangleSpans)
// int per patch control point: its index into the control points, where each point of a mesh's patch table is
// stored once (SubPatch::firstControlPoint and controlPointCount count in this array).
AB_CONST int kBindingPatchPoints = 19;

AB_CONST int kSpaceParameter = 0;  // lenses stick to the surface: blocks per face in (u,v)
AB_CONST int kSpacePixel = 1;      // lenses are screen-aligned: block size in pixels

AB_CONST int kEvalInterpolated = 0;
AB_CONST int kEvalExact = 1;

AB_CONST int kBackgroundShaded = 0;
AB_CONST int kBackgroundAttribute = 1;
AB_CONST int kBackgroundNone = 2;

AB_CONST int kRampSequential = 0;  // lo..hi over the stops
AB_CONST int kRampDiverging = 1;   // lo..center over the lower half of the stops, center..hi over the upper

AB_CONST int kScaleLinear = 0;
AB_CONST int kScaleLog = 1;

// One attribute's colour ramp.
struct RampParams {
  float lo, hi, center, below;        // range of the values; centre of a diverging ramp; see `limited`
  int kind, scale, steps, stopCount;  // kRamp*, kScale*, bands (0: continuous), stops in use
  // attribute_codes.h (kAttrNone, kAttrField: per-vertex values only); limited != 0: values below `below`
  // take the ramp's lowest colour (a limit an attribute's entry sets, e.g. the least acceptable angle).
  int attributeCode, limited, rampPad2, rampPad3;
  vec4 attributeParams;       // the attribute's parameters (attribute_formulas.h surfaceAttributeValue)
  vec4 stops[kMaxRampStops];  // rgb in 0..1, position in 0..1 (increasing) in the fourth component
};

// Everything about the lens array and the look of the surface.
struct BlockParams {
  int rows, columns, space, evaluation;  // kr, kc, kSpace*, kEval*
  // Parameter space: blocks per face along u and v; pixel space: block size in px along x and y.
  float tilingX, tilingY, lensSize, blockPad0;
  float phaseX, phaseY, viewportWidth, viewportHeight;  // lens-array offset in cells; viewport in px
  int background, backgroundSlot, lighting, slotCount;  // kBackground*, its slot, lighting on
  int edges, spans, isolines, spanDashes;               // overlays: on/off, on/off, iso lines per face and direction,
                                                        // span dashes per face side (0: solid)
  float edgeWidth, spanWidth, isoWidth, bandWidth;      // line widths in px
  int bandSlot, blockPad2, blockPad3, blockPad4;        // slot of the continuity bands' ramp; -1: no bands
  float ambient, diffuse, specular, blockPad5;          // the headlight (its highlight: headlightHighlight)
  vec4 zebra;        // light strips' axis (world, unit), stripe pairs per half turn of reflected directions
  vec4 isophotes;    // light direction (world, unit), bands over N.L in [-1, 1]
  vec4 baseColor;    // surface colour of the shaded background
  vec4 noDataColor;  // NaN and out-of-scale values
  vec4 edgeColor;    // polygon edges
  vec4 spanColor;    // span boundaries and iso lines
  // Slot shown by each layout cell, row-major from the first row, four per vector (cell i in cells[i / 4][i % 4],
  // layoutCell): the block is a std140 uniform block, whose int arrays would have a 16-byte stride; -1: blank cell.
  ivec4 cells[kMaxCells / 4];
};

// How a face is evaluated per pixel (FaceParams::kind): written by the face's surface kind, which encodes itself
// (Surface::encodeForGpu, geometry/model/gpu_encoding.h).
AB_CONST int kFaceInterpolated = 0;  // no exact GPU form: per-vertex values
AB_CONST int kFaceNurbs = 1;         // a NURBS (or a Bezier patch) in the knot and control point buffers
AB_CONST int kFacePatches = 2;       // OpenSubdiv patches (PatchFace, SubPatch)
AB_CONST int kFaceOffset = 3;        // S + d N of a NURBS (as kFaceNurbs) by the distance d at knots[offsetKnot]

// The kinds evaluated from a NURBS in the knot and control point buffers (degrees, spans, parameter maps).
AB_FUNC bool nurbsBasedFace(int kind) { return kind == kFaceNurbs || kind == kFaceOffset; }

// One face of the model: what exact evaluation and the span overlay need. Indices point into the knot,
// control point and break buffers.
struct FaceParams {
  int degreeU, degreeV, countU, countV;                 // kFaceNurbs: the NURBS's degrees and control point counts
  int firstKnotU, firstKnotV, firstControlPoint, kind;  // kind: kFace*
  int firstBreakU, breakCountU, firstBreakV, breakCountV;
  float u0, u1, v0, v1;  // the face's domain
  // Native -> NURBS parameter maps (half-angle, geometry/nurbs/reparam_nurbs_surface.h): the map's breaks in the
  // knot buffer; count 0: identity.
  int firstMapU, mapCountU, firstMapV, mapCountV;
  int firstBandLine, bandLineCount;  // the face's continuity band lines
  int offsetKnot, facePad2;          // kFaceOffset: where the offset distance is in the knot buffer
};

// One continuity band: a straight line of a face's parameter plane, u = value (direction 0, running along
// v from `from` to `to`) or v = value (direction 1), and the shown attribute at sampleCount evenly spaced
// points from `from` to `to` in the sample buffer. Direction kBandPolyline: a polyline in (u,v) (a B-rep
// edge's pcurve, a slanted tile edge), whose samples in the buffer are its (u,v) bounding box (u0, v0, u1,
// v1) and then sampleCount points (u, v, value); value, from and to are unused.
AB_CONST int kBandPolyline = 2;
struct BandLine {
  int direction, firstSample, sampleCount, bandLinePad0;
  float value, from, to, bandLinePad1;
};

// A visible face evaluated through OpenSubdiv's patch basis (kernels/patch_eval.h): its patches in the
// SubPatch buffer (count 0: not such a face), entries firstPatch + [0, patchCount), followed by the face's
// patch quadtree: the root node of sub-face k at entry patchCount + k, then the inner nodes. `columns` > 0:
// an n-gon (faceSize corners) tiled into Bfr's sub-faces, `columns` tiles per row
// (geometry/subdiv/subdiv_surface.h).
struct PatchFace {
  int firstPatch, patchCount, faceSize, columns;
};

// One patch of OpenSubdiv's Far::PatchTable: descriptor type (OSD_PATCH_DESCRIPTOR_*), the sub-face it
// lies in, Far::PatchParam bits and its control points: entries [firstControlPoint, + controlPointCount) of the
// patch point indices (kBindingPatchPoints), each the index of a point (w = 1) in the control point buffer, where
// the points the mesh's patches share are stored once. Or a node of a
// face's patch quadtree (type kSubPatchNode), the same tree as Far::PatchMap's: its four quadrants' entries
// (relative to the face's firstPatch; < patchCount: a patch, above: a node, -1: none) in field0, field1,
// firstControlPoint, controlPointCount, quadrants numbered as Far::PatchMap numbers them.
AB_CONST int kSubPatchNode = -1;
struct SubPatch {
  int type, subFace, field0, field1;
  int firstControlPoint, controlPointCount, subPatchPad0, subPatchPad1;
};

// One tessellation vertex as blocks.vert pulls it.
struct RenderVertex {
  vec3 position;
  int face;     // index of the visible face
  vec3 normal;  // shading normal
  float vertexPad0;
  vec2 st;  // face-normalized parameters in [0,1]^2
  vec2 uv;  // native parameters
};

// The float data target (RGBA32F) of a rendering: shown value, native u, v, and face + (slot + 1) / 16
// (slot -1: background). The face is exact in float below 2^19.
AB_FUNC vec4 packPixelData(float value, vec2 uv, int face, int slot) {
  return vec4(value, uv.x, uv.y, float(face) + float(slot + 1) / 16.0f);
}
AB_FUNC float pixelValue(vec4 d) { return d.x; }
AB_FUNC vec2 pixelUv(vec4 d) { return vec2(d.y, d.z); }
AB_FUNC int pixelFace(vec4 d) { return int(d.w); }
AB_FUNC int pixelSlot(vec4 d) { return int((d.w - float(pixelFace(d))) * 16.0f + 0.5f) - 1; }

#if defined(__cplusplus)
static_assert(sizeof(RampParams) == 64 + 16 * kMaxRampStops);
static_assert(sizeof(BlockParams) == 8 * 16 + 6 * 16 + 4 * kMaxCells);
static_assert(sizeof(FaceParams) == 6 * 16);
static_assert(sizeof(BandLine) == 2 * 16);
static_assert(sizeof(RenderVertex) == 48);
static_assert(sizeof(PatchFace) == 16);
static_assert(sizeof(SubPatch) == 32);

struct SurfaceDerivs;
// The C++ side of patch faces: the CPU renderer evaluates them through Bfr (geometry/subdiv/subdiv_surface.h),
// the surface the patch table's GLSL evaluation agrees with.
using PatchFaceEvaluator = bool (*)(const void* user, int face, double u, double v, SurfaceDerivs& s);

// The first shader storage block: parameters and ramps.
struct UniformBlock {
  BlockParams params;
  RampParams ramps[kMaxSlots];
};

// What a shared function that reads buffers sees in C++ (GLSL sees the storage blocks of buffers.glsl).
struct Context {
  const UniformBlock* block = nullptr;
  const FaceParams* faces = nullptr;
  const float* breaks = nullptr;
  const double* knots = nullptr;
  const dvec4* controlPoints = nullptr;  // homogeneous (w*x, w*y, w*z, w)
  const float* values = nullptr;         // per-vertex attribute values, slotCount per vertex
  const BandLine* bandLines = nullptr;
  const float* bandSamples = nullptr;
  PatchFaceEvaluator evaluatePatchFace = nullptr;  // null: patch faces keep per-vertex values
  const void* patchFaceUser = nullptr;
};
#endif

AB_NAMESPACE_END

#endif  // AB_KERNELS_GPU_LAYOUT_H
