// attribute_blocks.h: the Attribute Blocks logic of one pixel, compiled as GLSL for the fragment stage and
// as C++ for the CPU reference renderer: which lens cell a point falls in (parameter or pixel tiling, with
// phase), whether it is inside the lens, which attribute that cell shows, the attribute's colour ramp,
// headlight shading and the analytic overlays (polygon edges, span boundaries, iso lines, continuity bands on
// knot lines and shared edges) whose distances
// are measured in pixels through screen-space gradients, so lines keep a constant width.
#ifndef AB_KERNELS_ATTRIBUTE_BLOCKS_H
#define AB_KERNELS_ATTRIBUTE_BLOCKS_H

#if defined(__cplusplus)
#include "kernels/gpu_layout.h"
#include "kernels/nurbs_eval.h"
#endif

AB_NAMESPACE_BEGIN

// Everything the fragment stage knows about one pixel: interpolated vertex data and screen-space gradient
// lengths (|d/dx, d/dy| per pixel) of the coordinates the overlays measure distances in.
struct FragmentInput {
  vec2 st;        // face-normalized parameters in [0,1]^2 (tiling, iso lines)
  vec2 uv;        // native parameters (exact evaluation, span boundaries)
  vec2 stGrad;    // gradient lengths of s and t
  vec2 uvGrad;    // gradient lengths of u and v
  vec4 uvDeriv;   // (du/dx, dv/dx, du/dy, dv/dy): the screen-space derivatives of (u,v) (curved bands)
  vec2 pixel;     // pixel position, origin at the top-left image corner, pixel centres at +0.5
  vec3 normal;    // interpolated shading normal (not normalized)
  vec3 toEye;     // from the point to the eye
  vec3 bary;      // barycentric coordinates in the triangle (polygon edges)
  vec3 baryGrad;  // their gradient lengths
  int face;
  ivec3 tri;   // vertex indices of the triangle: per-vertex values are read for the slot shown only
  ivec2 span;  // the triangle's NURBS knot spans (u, v) (PreparedScene::triangleSpans), -1: search per pixel
};

AB_FUNC vec3 rgbOf(vec4 c) { return vec3(c.x, c.y, c.z); }

// i mod n in 0..n-1 for negative i too (GLSL's % is undefined there).
AB_FUNC int wrapIndex(int i, int n) { return i - n * int(floor(float(i) / float(n))); }

// Functions read the parameter block and the ramps in place (AB_PARAMS, AB_RAMP(i)) instead of taking them
// as parameters: GLSL passes structs by value, and a copy of a block with an indexed array (cells, stops)
// is a copy of the whole array per pixel (half the fragment time on llvmpipe, BENCHMARKS.md).

// Continuous cell coordinates (one unit per cell, phase applied) of a face-normalized parameter point.
AB_FUNC vec2 parameterCellCoord(AB_CTX vec2 st) {
  return vec2(st.x * AB_PARAMS.tilingX * float(AB_PARAMS.columns) - AB_PARAMS.phaseX,
              st.y * AB_PARAMS.tilingY * float(AB_PARAMS.rows) - AB_PARAMS.phaseY);
}

// Continuous cell coordinates of a pixel position (origin top-left); a block of kr x kc cells is
// tilingX by tilingY pixels.
AB_FUNC vec2 pixelCellCoord(AB_CTX vec2 pixel) {
  return vec2(pixel.x * float(AB_PARAMS.columns) / AB_PARAMS.tilingX - AB_PARAMS.phaseX,
              pixel.y * float(AB_PARAMS.rows) / AB_PARAMS.tilingY - AB_PARAMS.phaseY);
}

AB_FUNC ivec2 cellIndex(vec2 cellCoord) { return ivec2(floor(cellCoord)); }

// The lens is the centred square of side `size` (fraction of the cell side) in each cell.
AB_FUNC bool insideLens(vec2 cellCoord, float size) {
  vec2 f = cellCoord - floor(cellCoord) - vec2(0.5f);
  return max(abs(f.x), abs(f.y)) < 0.5f * size;
}

// Slot of the layout cell a cell index falls in: column cycles with x (u), row with y (v).
AB_FUNC int layoutSlot(AB_CTX ivec2 cell) {
  int row = wrapIndex(cell.y, AB_PARAMS.rows), col = wrapIndex(cell.x, AB_PARAMS.columns);
  int i = row * AB_PARAMS.columns + col;
  return AB_PARAMS.cells[i >> 2][i & 3];
}

// Slot shown at cell coordinates, or -1 outside the lens (or in a blank cell).
AB_FUNC int lensSlot(AB_CTX vec2 cellCoord) {
  if (!insideLens(cellCoord, AB_PARAMS.lensSize)) return -1;
  return layoutSlot(AB_CTX_ARG cellIndex(cellCoord));
}

// Colour of position t in [0,1] on ramp `ramp`, linear between stops: between stops i-1 and i for the first
// stop i with t <= its position, found by bisection (four fixed steps for kMaxRampStops = 16 rather than a
// scan over the stops, which llvmpipe runs to the longest ramp of a pixel group, gathering two stops per step).
AB_FUNC vec3 stopColor(AB_CTX float t, int ramp) {
  int n = AB_RAMP(ramp).stopCount;
  if (t <= AB_RAMP(ramp).stops[0].w) return rgbOf(AB_RAMP(ramp).stops[0]);
  if (t > AB_RAMP(ramp).stops[n - 1].w) return rgbOf(AB_RAMP(ramp).stops[n - 1]);
  // Invariant: stops[lo].w < t <= stops[hi].w (positions increase), so the answer is in (lo, hi].
  int lo = 0, hi = n - 1;
  for (int step = 0; step < 4; ++step) {
    int mid = (lo + hi) >> 1;
    bool upper = hi - lo > 1 && t > AB_RAMP(ramp).stops[mid].w;
    bool lower = hi - lo > 1 && !upper;
    lo = upper ? mid : lo;
    hi = lower ? mid : hi;
  }
  vec4 a = AB_RAMP(ramp).stops[hi - 1], b = AB_RAMP(ramp).stops[hi];
  float x = (t - a.w) / max(b.w - a.w, 1e-12f);
  return mix(rgbOf(a), rgbOf(b), x);
}

// Texels of ramp `ramp`'s row in the ramp table (rampColor): its bands, or kRampTableSize.
AB_FUNC int rampTexels(AB_CTX int ramp) {
  return AB_RAMP(ramp).steps > 0 ? min(AB_RAMP(ramp).steps, kRampTableSize) : kRampTableSize;
}

// The map of ramp `ramp` from a value x (its log on a log scale) to its position in [0,1] before clamping:
// t = 0.5 + (x - m.x) (x >= m.x ? m.y : m.z), and in m.w the texels of the ramp's row in the ramp table
// (rampTexels). Diverging ramps put `center` at 0.5 and scale each side separately.
AB_FUNC vec4 rampPositionMap(AB_CTX int ramp) {
  float lo = AB_RAMP(ramp).lo, hi = AB_RAMP(ramp).hi, c = AB_RAMP(ramp).center;
  if (AB_SWITCH_LOG != 0 && AB_RAMP(ramp).scale == kScaleLog) {
    lo = log(lo);
    hi = log(hi);
    c = log(max(c, 1e-30f));
  }
  float n = float(rampTexels(AB_CTX_ARG ramp));
  if (AB_RAMP(ramp).kind == kRampDiverging) return vec4(c, 0.5f / max(hi - c, 1e-30f), 0.5f / max(c - lo, 1e-30f), n);
  if (hi > lo) return vec4(0.5f * lo + 0.5f * hi, 1.0f / (hi - lo), 1.0f / (hi - lo), n);
  return vec4(0.0f, 0.0f, 0.0f, n);
}

// The position map of ramp `ramp`: fetched from the ramp table in the GL programs (texel kRampTableSize of
// the ramp's row, one sampler fetch instead of a gather per ramp field), computed in place elsewhere.
AB_FUNC vec4 rampMap(AB_CTX int ramp) {
#if !defined(__cplusplus) && defined(AB_RAMP_TABLE) && AB_RAMP_TABLE != 0
  return texelFetch(abRampTable, ivec2(kRampTableSize, ramp), 0);
#else
  return rampPositionMap(AB_CTX_ARG ramp);
#endif
}

// Position in [0,1] of a value on ramp `ramp` with position map m (rampPositionMap) before any banding, or
// -1 when the value has no colour (NaN, <= 0 on a log scale); an infinite value takes the end it points to
// (a flat direction's infinite radius of curvature shows the above-range colour).
AB_FUNC float mapPosition(AB_CTX float value, int ramp, vec4 m) {
  if (isnan(value)) return -1.0f;
  if (isinf(value))
    return value > 0.0f ? 1.0f : (AB_SWITCH_LOG != 0 && AB_RAMP(ramp).scale == kScaleLog ? -1.0f : 0.0f);
  float x = value;
  if (AB_SWITCH_LOG != 0 && AB_RAMP(ramp).scale == kScaleLog) {
    if (!(value > 0.0f)) return -1.0f;
    x = log(value);
  }
  return clamp(0.5f + (x - m.x) * (x >= m.x ? m.y : m.z), 0.0f, 1.0f);
}

// Colour of texel i of ramp `ramp`'s row in the ramp table: the ramp's colour at the texel's centre.
AB_FUNC vec3 rampTexelColor(AB_CTX int ramp, int i) {
  return stopColor(AB_CTX_ARG(float(i) + 0.5f) / float(rampTexels(AB_CTX_ARG ramp)), ramp);
}

// Position in [0,1] of a value on the ramp (banded ramps: the centre of its band), or -1 when the value has
// no colour.
AB_FUNC float rampPosition(AB_CTX float value, int ramp) {
  float t = mapPosition(AB_CTX_ARG value, ramp, rampPositionMap(AB_CTX_ARG ramp));
  if (t >= 0.0f && AB_RAMP(ramp).steps > 0) {
    float n = float(AB_RAMP(ramp).steps);
    t = (min(floor(t * n), n - 1.0f) + 0.5f) / n;
  }
  return t;
}

// The colour of a value: the ramp's texel that the value's position t in [0,1] falls in, of rampTexels
// texels over [0,1] (the bands of a banded ramp, else kRampTableSize), each the ramp's colour at its centre
// (rampTexelColor). The GL programs fetch it from a table that GlRenderer fills with rampTexelColor (one
// sampler fetch per pixel instead of the bisection of stopColor, whose stop loads llvmpipe gathers lane by
// lane); elsewhere it is computed in place, to the same float.
AB_FUNC vec3 rampColor(AB_CTX float value, int ramp, vec3 noData) {
  vec4 m = rampMap(AB_CTX_ARG ramp);
  float t = mapPosition(AB_CTX_ARG value, ramp, m);
  if (t < 0.0f) return noData;
  if (AB_RAMP(ramp).limited != 0 && value < AB_RAMP(ramp).below) t = 0.0f;
  int n = int(m.w);
  int i = min(int(t * m.w), n - 1);
#if !defined(__cplusplus) && defined(AB_RAMP_TABLE) && AB_RAMP_TABLE != 0
  return rgbOf(texelFetch(abRampTable, ivec2(i, ramp), 0));
#else
  return rampTexelColor(AB_CTX_ARG ramp, i);
#endif
}

// The Phong highlight d^40 of the headlight: six multiplications (d^32 d^8), where pow is llvmpipe's
// exp2(40 log2 d) polynomials (about a tenth of an interpolated frame's CPU, BENCHMARKS.md).
AB_FUNC float headlightHighlight(float d) {
  float d2 = d * d, d4 = d2 * d2, d8 = d4 * d4, d16 = d8 * d8;
  return d16 * d16 * d8;
}

// Headlight: two-sided Lambert plus a Phong highlight (the light sits at the eye); the cosine from one
// inverse square root.
AB_FUNC vec3 applyLighting(AB_CTX vec3 color, vec3 normal, vec3 toEye) {
  float d = min(abs(dot(normal, toEye)) * inversesqrt(dot(normal, normal) * dot(toEye, toEye)), 1.0f);
  return color * (AB_PARAMS.ambient + AB_PARAMS.diffuse * d) + vec3(AB_PARAMS.specular * headlightHighlight(d));
}

// Highlight analysis from a normal and the direction to the eye (world space; the normal is turned to face
// the eye). Zebra: the view ray reflected in the surface meets an environment of parallel light strips
// along axis a at infinity; theta is the reflected direction's angle around a and the value fract(n theta /
// pi), so a two-step black/white ramp draws n stripe pairs per half turn, and the stripes follow the normal
// field's first derivatives: they break at a G0 joint and bend at a G1 one. Isophotes: fract(n (1 + N.L) /
// 2), whose band edges are curves of constant N.L. NaN where the normal is undefined.
AB_FUNC float highlightValue(AB_CTX int code, vec3 normal, vec3 toEye) {
  float len = length(normal);
  if (!(len > 0.0f)) return AB_NAN;
  vec3 n = normal / len;
  vec3 e = normalize(toEye);
  if (dot(n, e) < 0.0f) n = -n;
  if (code == kAttrZebra) {
    vec3 a = vec3(AB_PARAMS.zebra.x, AB_PARAMS.zebra.y, AB_PARAMS.zebra.z);
    vec3 r = 2.0f * dot(n, e) * n - e;
    vec3 b = normalize(cross(a, abs(a.x) < 0.9f ? vec3(1.0f, 0.0f, 0.0f) : vec3(0.0f, 1.0f, 0.0f)));
    vec3 c = cross(a, b);
    float theta = atan(dot(r, c), dot(r, b));
    return fract(AB_PARAMS.zebra.w * theta / 3.14159265358979f);
  }
  vec3 l = vec3(AB_PARAMS.isophotes.x, AB_PARAMS.isophotes.y, AB_PARAMS.isophotes.z);
  return fract(AB_PARAMS.isophotes.w * 0.5f * (1.0f + dot(n, l)));
}

// Anti-aliased coverage of a line of width `widthPx` at distance `distPx` from its centre.
AB_FUNC float lineCoverage(float distPx, float widthPx) {
  return 1.0f - smoothstep(0.5f * widthPx - 0.5f, 0.5f * widthPx + 0.5f, distPx);
}

// Distance from x to the nearest of `count` break values starting at `first`, in parameter units.
AB_FUNC float breakDistance(AB_CTX float x, int first, int count) {
  float d = 1e30f;
  for (int i = 0; i < count; ++i) d = min(d, abs(x - AB_BREAK(first + i)));
  return d;
}

// Distance in pixels to the nearest polygon edge of the triangle.
AB_FUNC float edgeDistancePx(vec3 bary, vec3 baryGrad) {
  vec3 d = bary / max(baryGrad, vec3(1e-12f));
  return min(d.x, min(d.y, d.z));
}

// Distance in pixels to the nearest iso line s = k/n or t = k/n.
AB_FUNC float isoDistancePx(vec2 st, vec2 stGrad, float n) {
  vec2 d = abs(fract(st * n + vec2(0.5f)) - vec2(0.5f)) / n;
  return min(d.x / max(stGrad.x, 1e-12f), d.y / max(stGrad.y, 1e-12f));
}

// Pixel distance from the fragment to polyline band i (kBandPolyline) and, in `value`, the shown attribute
// at its nearest point (linear between the polyline's points); 1e30 where the fragment is beyond the band's
// reach. The (u,v) offsets of the polyline's points go to screen offsets through the inverse of the
// fragment's (u,v) Jacobian, so the distance is measured in pixels across any direction.
AB_FUNC float polylineBandDistance(AB_CTX AB_IN(FragmentInput) f, int i, AB_OUT(float) value) {
  value = AB_NAN;
  float a = f.uvDeriv.x, b = f.uvDeriv.y, c = f.uvDeriv.z, d = f.uvDeriv.w;
  float det = a * d - c * b;
  int s = AB_BAND_LINE(i).firstSample;
  float reach = 0.5f * AB_PARAMS.bandWidth + 1.0f;
  float mu = (abs(a) + abs(c)) * reach, mv = (abs(b) + abs(d)) * reach;
  if (!(abs(det) > 0.0f) || f.uv.x < AB_BAND_SAMPLE(s) - mu || f.uv.y < AB_BAND_SAMPLE(s + 1) - mv ||
      f.uv.x > AB_BAND_SAMPLE(s + 2) + mu || f.uv.y > AB_BAND_SAMPLE(s + 3) + mv)
    return 1e30f;
  float best = 1e30f;
  vec2 prev = vec2(0.0f);
  float prevValue = 0.0f;
  for (int k = 0; k < AB_BAND_LINE(i).sampleCount; ++k) {
    int o = s + 4 + 3 * k;
    float du = AB_BAND_SAMPLE(o) - f.uv.x, dv = AB_BAND_SAMPLE(o + 1) - f.uv.y, v = AB_BAND_SAMPLE(o + 2);
    vec2 q = vec2(d * du - c * dv, a * dv - b * du) / det;  // screen offset of the point from the fragment
    if (k > 0) {
      vec2 e = q - prev;
      float l2 = dot(e, e);
      float h = l2 > 0.0f ? clamp(-dot(prev, e) / l2, 0.0f, 1.0f) : 0.0f;
      float dist = length(prev + h * e);
      if (dist < best) {
        best = dist;
        value = h == 0.0f ? prevValue : h == 1.0f ? v : mix(prevValue, v, h);
      }
    }
    prev = q;
    prevValue = v;
  }
  return best;
}

// The continuity band nearest to the fragment among its face's band lines: the band's anti-aliased coverage
// (0: no band here) and, in `value`, the shown attribute interpolated linearly between the line's samples.
// Distances across a line are measured in pixels through the screen-space gradient, like span lines.
AB_FUNC float bandCoverage(AB_CTX AB_IN(FragmentInput) f, AB_OUT(float) value) {
  int first = AB_FACE(f.face).firstBandLine, count = AB_FACE(f.face).bandLineCount;
  float best = 0.0f;
  value = AB_NAN;
  for (int i = first; i < first + count; ++i) {
    if (AB_BAND_LINE(i).direction == kBandPolyline) {
      float v;
      float c = lineCoverage(polylineBandDistance(AB_CTX_ARG f, i, v), AB_PARAMS.bandWidth);
      if (c > best) {
        best = c;
        value = v;
      }
      continue;
    }
    bool uLine = AB_BAND_LINE(i).direction == 0;
    float across = uLine ? f.uv.x : f.uv.y, along = uLine ? f.uv.y : f.uv.x;
    float grad = uLine ? f.uvGrad.x : f.uvGrad.y;
    float from = AB_BAND_LINE(i).from, to = AB_BAND_LINE(i).to;
    if (along < min(from, to) || along > max(from, to)) continue;
    float c = lineCoverage(abs(across - AB_BAND_LINE(i).value) / max(grad, 1e-20f), AB_PARAMS.bandWidth);
    if (c > best) {
      best = c;
      int n = AB_BAND_LINE(i).sampleCount;
      float x = clamp((along - from) / (to - from), 0.0f, 1.0f) * float(n - 1);
      int k = min(int(floor(x)), n - 2);
      float a = x - float(k), lo = AB_BAND_SAMPLE(AB_BAND_LINE(i).firstSample + k);
      float hi = AB_BAND_SAMPLE(AB_BAND_LINE(i).firstSample + k + 1);
      value = a == 0.0f ? lo : a == 1.0f ? hi : mix(lo, hi, a);
    }
  }
  return best;
}

#if !defined(__cplusplus) && defined(AB_CORNER_VALUES) && AB_CORNER_VALUES != 0
// blocks.frag: slot `slot`'s per-vertex values at the triangle's three corners, from flat inputs the vertex
// stage read from the value buffer (llvmpipe reads a storage buffer at a per-pixel index lane by lane).
vec3 cornerValues(int slot);
#endif

// The per-vertex values of slot `slot` interpolated at the fragment.
AB_FUNC float interpolatedSlotValue(AB_CTX AB_IN(FragmentInput) f, int slot) {
#if !defined(__cplusplus) && defined(AB_CORNER_VALUES) && AB_CORNER_VALUES != 0
  vec3 c = cornerValues(slot);
  return f.bary.x * c.x + f.bary.y * c.y + f.bary.z * c.z;
#endif
  int n = AB_PARAMS.slotCount;
  return f.bary.x * AB_VALUE(f.tri.x * n + slot) + f.bary.y * AB_VALUE(f.tri.y * n + slot) +
         f.bary.z * AB_VALUE(f.tri.z * n + slot);
}

#if !defined(__cplusplus) && defined(AB_CACHED_VALUES) && AB_CACHED_VALUES != 0
// GlRenderer's value cache (gl_renderer.h): the values pass wrote every slot's value at this pixel into
// layer slot / 4, component slot % 4, of this texture; frames that keep the camera re-shade from it.
uniform sampler2DArray abCachedValues;
#endif

// Value of slot `slot` at the fragment: exact from the face's NURBS when asked and possible, otherwise the
// interpolated per-vertex value (always for scene fields, kAttrField). NaN where the attribute is undefined
// (no-data colour).
AB_FUNC float slotValue(AB_CTX AB_IN(FragmentInput) f, int slot) {
#if !defined(__cplusplus) && defined(AB_CACHED_VALUES) && AB_CACHED_VALUES != 0
  // The pixel from f.pixel (gl_FragCoord with y from the top; the kernels also compile into the vertex stage).
  ivec2 at = ivec2(int(f.pixel.x), int(AB_PARAMS.viewportHeight - f.pixel.y));
  return texelFetch(abCachedValues, ivec3(at, slot >> 2), 0)[slot & 3];
#else
  int code = AB_RAMP(slot).attributeCode;
  if (isLineCode(code)) return AB_NAN;  // continuity attributes live on lines (bandCoverage)
  bool highlight = AB_SWITCH_HIGHLIGHT != 0 && isHighlightCode(code), geometric = isSurfaceCode(code);
  // One evaluation of the face serves the exact attribute and the highlights' exact normal (Su x Sv): llvmpipe
  // runs both sides of every branch on a value it cannot prove uniform at compile time (here the slot's
  // attribute), even where no lane of the pixel group takes one, so two calls cost two evaluations per pixel
  // (BENCHMARKS.md); a GPU pays the same wherever the lanes disagree.
  SurfaceDerivs s;
  bool exact = AB_SWITCH_EVAL == kEvalExact && (highlight || geometric) &&
               evaluateFace(AB_CTX_ARG f.face, double(f.uv.x), double(f.uv.y), f.span, s);
  if (highlight) return highlightValue(AB_CTX_ARG code, exact ? vec3(cross(s.su, s.sv)) : f.normal, f.toEye);
  if (exact) {
    double value = surfaceAttributeValue(geometricAttributes(s), code, dvec4(AB_RAMP(slot).attributeParams));
    return isnan(value) ? AB_NAN : float(value);
  }
  return interpolatedSlotValue(AB_CTX_ARG f, slot);
#endif
}

// Every slot's value at the fragment (slotValue of each, slots past slotCount 0) from one evaluation of the
// face: what the values pass of GlRenderer's value cache stores.
AB_FUNC void allSlotValues(AB_CTX AB_IN(FragmentInput) f, AB_OUT_ARRAY(float, values, kMaxSlots)) {
  SurfaceDerivs s;
  bool exact = false;
  if (AB_SWITCH_EVAL == kEvalExact) exact = evaluateFace(AB_CTX_ARG f.face, double(f.uv.x), double(f.uv.y), f.span, s);
  AttributeValues a;
  vec3 normal = f.normal;
  if (exact) {
    a = geometricAttributes(s);
    normal = vec3(cross(s.su, s.sv));
  }
  for (int slot = 0; slot < kMaxSlots; ++slot) {
    values[slot] = 0.0f;
    if (slot >= AB_PARAMS.slotCount) continue;
    int code = AB_RAMP(slot).attributeCode;
    if (isLineCode(code)) {
      values[slot] = AB_NAN;
    } else if (isHighlightCode(code)) {
      values[slot] = highlightValue(AB_CTX_ARG code, normal, f.toEye);
    } else if (exact && isSurfaceCode(code)) {
      double value = surfaceAttributeValue(a, code, dvec4(AB_RAMP(slot).attributeParams));
      values[slot] = isnan(value) ? AB_NAN : float(value);
    } else {
      values[slot] = interpolatedSlotValue(AB_CTX_ARG f, slot);
    }
  }
}

// Colour of one fragment. alpha 0: nothing to draw here (background "none" outside the lenses), the
// caller discards it. `slotOut` and `valueOut` report which slot was shown (-1: background) and its value.
// The branches on AB_SWITCH_* are constants in the GL renderer's program variants (glsl_compat.h).
AB_FUNC vec4 shadeFragment(AB_CTX AB_IN(FragmentInput) f, AB_OUT(int) slotOut, AB_OUT(float) valueOut) {
  vec2 cell = AB_SWITCH_SPACE == kSpacePixel ? pixelCellCoord(AB_CTX_ARG f.pixel) : parameterCellCoord(AB_CTX_ARG f.st);
  int slot = lensSlot(AB_CTX_ARG cell);
  valueOut = 0.0f;
  slotOut = slot;
  vec3 noData = rgbOf(AB_PARAMS.noDataColor);
  vec3 color = rgbOf(AB_PARAMS.baseColor);
  float bandValue = 0.0f;
  float band = AB_SWITCH_BANDS != 0 ? bandCoverage(AB_CTX_ARG f, bandValue) : 0.0f;
  if (slot < 0) {
    int mode = AB_SWITCH_BACKGROUND;
    if (mode == kBackgroundNone && band == 0.0f) return vec4(0.0f);
    if (mode == kBackgroundAttribute) slot = AB_PARAMS.backgroundSlot;
  }
  if (slot >= 0) {
    valueOut = slotValue(AB_CTX_ARG f, slot);
    color = rampColor(AB_CTX_ARG valueOut, slot, noData);
  }
  if (AB_SWITCH_LIGHTING != 0) color = applyLighting(AB_CTX_ARG color, f.normal, f.toEye);
  if (AB_SWITCH_ISOLINES != 0) {
    float c = lineCoverage(isoDistancePx(f.st, f.stGrad, float(AB_PARAMS.isolines)), AB_PARAMS.isoWidth);
    color = mix(color, rgbOf(AB_PARAMS.spanColor), 0.6f * c);
  }
  if (AB_SWITCH_SPANS != 0) {
    FaceParams fp = AB_FACE(f.face);
    float du = breakDistance(AB_CTX_ARG f.uv.x, fp.firstBreakU, fp.breakCountU) / max(f.uvGrad.x, 1e-20f);
    float dv = breakDistance(AB_CTX_ARG f.uv.y, fp.firstBreakV, fp.breakCountV) / max(f.uvGrad.y, 1e-20f);
    float cu = lineCoverage(du, AB_PARAMS.spanWidth), cv = lineCoverage(dv, AB_PARAMS.spanWidth);
    if (AB_SWITCH_DASHES != 0) {
      // Dashed: spanDashes dashes per face side along the line (u = const lines run along t).
      float n = float(AB_PARAMS.spanDashes);
      cu *= step(fract(f.st.y * n), 0.6f);
      cv *= step(fract(f.st.x * n), 0.6f);
    }
    color = mix(color, rgbOf(AB_PARAMS.spanColor), max(cu, cv));
  }
  if (AB_SWITCH_BANDS != 0 && band > 0.0f) {
    // Unlit: the band's colour is its ramp colour, as the legend shows it. The data target and picks report
    // the band where it covers at least half the pixel.
    color = mix(color, rampColor(AB_CTX_ARG bandValue, AB_PARAMS.bandSlot, noData), band);
    if (band >= 0.5f) {
      slotOut = AB_PARAMS.bandSlot;
      valueOut = bandValue;
    }
  }
  if (AB_SWITCH_EDGES != 0) {
    float c = lineCoverage(edgeDistancePx(f.bary, f.baryGrad), AB_PARAMS.edgeWidth);
    color = mix(color, rgbOf(AB_PARAMS.edgeColor), 0.8f * c);
  }
  return vec4(clamp(color, vec3(0.0f), vec3(1.0f)), 1.0f);
}

AB_NAMESPACE_END

#endif  // AB_KERNELS_ATTRIBUTE_BLOCKS_H
