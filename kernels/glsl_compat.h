// glsl_compat.h: the few macros that let the headers in kernels/ compile both as GLSL 4.50 and as
// C++20 (like OpenSubdiv's osd/patchBasisCommon.h). Shared code is written in the common subset of the two
// languages: GLSL vector types (glm in C++), float literals with an f suffix, double literals without,
// no integer %, no implicit vector conversions. Buffers are reached through accessor macros: in GLSL they
// name the shader storage blocks, in C++ the members of an explicit Context that every shared function
// taking AB_CTX receives as its first parameter. Functions that geometry calls too take the knot and control
// point arrays themselves (AB_KNOTS_PARAM, AB_CPS_PARAM): parameters named like the GLSL buffers in C++,
// nothing in GLSL, so one body reads abKnots[i] in both languages.
#ifndef AB_KERNELS_GLSL_COMPAT_H
#define AB_KERNELS_GLSL_COMPAT_H

#if defined(__cplusplus)

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <limits>

#define AB_NAMESPACE_BEGIN \
  namespace ab::shared {   \
  using namespace glm;
#define AB_NAMESPACE_END }
#define AB_FUNC inline
#define AB_CONST inline constexpr
#define AB_IN(T) const T&
#define AB_OUT(T) T&
#define AB_INOUT(T) T&
#define AB_OUT_ARRAY(T, name, n) T(&name)[n]
#define AB_IN_ARRAY(T, name, n) const T(&name)[n]
// Context parameter and argument of functions that read buffers.
#define AB_CTX const Context &ctx,
#define AB_CTX_ARG ctx,
#define AB_PARAMS ctx.block->params
#define AB_RAMP(i) ctx.block->ramps[i]
#define AB_FACE(i) ctx.faces[i]
#define AB_BREAK(i) ctx.breaks[i]
#define AB_KNOTS_PARAM const double *abKnots,
#define AB_KNOTS_PARAM_NAMED(name) const double *name,
#define AB_KNOTS_ARG(pointer) pointer,
#define AB_CPS_PARAM const dvec4 *abControlPoints,
#define AB_CPS_ARG(pointer) pointer,
#define AB_ZERO_INIT \
  { 0.0 }
#define AB_VALUE(i) ctx.values[i]
#define AB_BAND_LINE(i) ctx.bandLines[i]
#define AB_BAND_SAMPLE(i) ctx.bandSamples[i]
#define AB_DEGREE_BOUND(p) (p)
#define AB_NAN std::numeric_limits<float>::quiet_NaN()
#define AB_DNAN std::numeric_limits<double>::quiet_NaN()
#define AB_DOUBLE(x) x  // a double literal beyond float's precision (GLSL: the lf suffix)

#else  // GLSL

#define AB_NAMESPACE_BEGIN
#define AB_NAMESPACE_END
#define AB_FUNC
#define AB_CONST const
#define AB_IN(T) in T
#define AB_OUT(T) out T
#define AB_INOUT(T) inout T
#define AB_OUT_ARRAY(T, name, n) out T name[n]
#define AB_IN_ARRAY(T, name, n) in T name[n]
#define AB_CTX
#define AB_CTX_ARG
#define AB_PARAMS abParams
#define AB_RAMP(i) abRamps[i]
#define AB_FACE(i) abFaces[i]
#define AB_BREAK(i) abBreaks[i]
#define AB_KNOTS_PARAM
#define AB_KNOTS_PARAM_NAMED(name)
#define AB_KNOTS_ARG(pointer)
#define AB_CPS_PARAM
#define AB_CPS_ARG(pointer)
#define AB_ZERO_INIT
#define AB_VALUE(i) abValues[i]
#define AB_BAND_LINE(i) abBandLines[i]
#define AB_BAND_SAMPLE(i) abBandSamples[i]
// Loop bound of the NURBS kernels: the GL renderer defines AB_MAX_DEGREE as the scene's largest degree.
#ifndef AB_MAX_DEGREE
#define AB_MAX_DEGREE 7  // kMaxShaderDegree
#endif
#define AB_DEGREE_BOUND(p) AB_MAX_DEGREE
#define AB_NAN uintBitsToFloat(0x7fc00000u)
// The float evaluation path (scene "precision", docs/gpu-precision.md): GL programs compiled with
// AB_EXACT_FLOAT 1 see every double of the kernels, the storage buffers included, as float (GlRenderer
// then uploads knots and control points in float).
#if defined(AB_EXACT_FLOAT) && AB_EXACT_FLOAT != 0
#define double float
#define dvec2 vec2
#define dvec3 vec3
#define dvec4 vec4
#define AB_DNAN AB_NAN
#define AB_DOUBLE(x) x
#else
#define AB_DNAN packDouble2x32(uvec2(0u, 0x7ff80000u))
#define AB_DOUBLE(x) x##lf
#endif

#endif

// Frame-constant switches of shadeFragment. GlRenderer compiles one program variant per combination and
// #defines them as constants in its prelude, so the branches that are off vanish at compile time (llvmpipe,
// like a GPU's SIMD lanes, runs both sides of a branch on a value it cannot prove uniform; measured in
// BENCHMARKS.md). Elsewhere (C++, the test compute shader) they read the parameter block.
#ifndef AB_SWITCH_SPACE
#define AB_SWITCH_SPACE AB_PARAMS.space
#define AB_SWITCH_EVAL AB_PARAMS.evaluation
#define AB_SWITCH_BACKGROUND AB_PARAMS.background
#define AB_SWITCH_LIGHTING AB_PARAMS.lighting
#define AB_SWITCH_EDGES AB_PARAMS.edges
#define AB_SWITCH_SPANS AB_PARAMS.spans
#define AB_SWITCH_ISOLINES (AB_PARAMS.isolines > 0 ? 1 : 0)
#define AB_SWITCH_DASHES (AB_PARAMS.spanDashes > 0 ? 1 : 0)
#define AB_SWITCH_BANDS (AB_PARAMS.bandSlot >= 0 ? 1 : 0)
#define AB_SWITCH_HIGHLIGHT 1  // 0: no slot shows zebra or isophotes
#define AB_SWITCH_LOG 1        // 0: no ramp of the frame has a log scale
#endif

// Scene-constant switches of the exact evaluation (nurbs_eval.h): whether the scene has NURBS faces, native ->
// NURBS parameter maps and patch-table faces. GlRenderer #defines them from the scene (0: the program has
// none of that code: llvmpipe runs every branch and one iteration of every loop of a pixel group even where
// no lane takes them, so a torus would pay for OpenSubdiv's patch basis at every pixel); elsewhere all on.
#ifndef AB_SCENE_NURBS
#define AB_SCENE_NURBS 1
#endif
#ifndef AB_SCENE_PARAM_MAPS
#define AB_SCENE_PARAM_MAPS 1
#endif
// Whether the scene has offset faces (kFaceOffset: order-three basis derivatives per pixel).
#ifndef AB_SCENE_OFFSETS
#define AB_SCENE_OFFSETS 1
#endif
#ifndef AB_SCENE_PATCH_FACES
#define AB_SCENE_PATCH_FACES 1
#endif
// Whether some fragment may need the per-pixel knot-span search: a triangle of a NURBS face whose corners do
// not provably lie in one span (PreparedScene::triangleSpans -1); 0: every triangle brings its spans.
#ifndef AB_SCENE_SPAN_SEARCH
#define AB_SCENE_SPAN_SEARCH 1
#endif

#endif  // AB_KERNELS_GLSL_COMPAT_H
