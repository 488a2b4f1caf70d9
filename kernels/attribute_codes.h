// attribute_codes.h: the one numbering of the geometric attributes, shared by geometry's `enum class
// Attribute` (which takes its values from here and static_asserts the order), the ramps' attribute code in
// the GPU layout, and the shaders' exact mode. A new attribute gets its code here first.
#ifndef AB_KERNELS_ATTRIBUTE_CODES_H
#define AB_KERNELS_ATTRIBUTE_CODES_H

#if defined(__cplusplus)
#include "kernels/glsl_compat.h"
#endif

AB_NAMESPACE_BEGIN

AB_CONST int kAttrSu = 0;                    // |Su|
AB_CONST int kAttrSv = 1;                    // |Sv|
AB_CONST int kAttrSuv = 2;                   // |Suv|
AB_CONST int kAttrSuu = 3;                   // |Suu|
AB_CONST int kAttrSvv = 4;                   // |Svv|
AB_CONST int kAttrN = 5;                     // |Su x Sv|
AB_CONST int kAttrK = 6;                     // Gaussian curvature
AB_CONST int kAttrH = 7;                     // mean curvature
AB_CONST int kAttrK1 = 8;                    // larger principal curvature
AB_CONST int kAttrK2 = 9;                    // smaller principal curvature
AB_CONST int kGeometricAttributeCount = 10;  // su .. k2: the probe record's attributes
// Surface attributes derived from the ones above and the slot's parameters (RampParams::attributeParams).
AB_CONST int kAttrRmin = 10;             // smallest radius of curvature
AB_CONST int kAttrRmax = 11;             // largest radius of curvature (inf along a flat direction)
AB_CONST int kAttrDraft = 12;            // draft angle against a pull direction (parameters: the direction)
AB_CONST int kSurfaceAttributeEnd = 13;  // codes [0, kSurfaceAttributeEnd) are evaluated from the derivatives
AB_CONST int kAttrNone = -1;             // a ramp without a geometric attribute (per-vertex values only)

// A non-geometric attribute of the scene (scattered samples by inverse-distance weighting, signed distance
// to a reference surface): its values are computed on the CPU at the tessellation's vertices and
// interpolated from them in every evaluation mode (the shaders have neither the samples nor the reference).
AB_CONST int kAttrField = 32;

// Highlight attributes: not surface properties, computed per pixel from the normal and the view
// (attribute_blocks.h highlightValue). Codes above every geometric one.
AB_CONST int kAttrZebra = 64;      // zebra stripes (reflected parallel light strips)
AB_CONST int kAttrIsophotes = 65;  // isophote bands of N.L

// Continuity attributes (geometry/analysis/continuity.h): defined on knot lines and shared edges only, drawn as bands
// on them from values sampled along each line (BandLine in gpu_layout.h), never evaluated in a lens.
AB_CONST int kAttrC1Jump = 80;
AB_CONST int kAttrC2Jump = 81;
AB_CONST int kAttrC3Jump = 82;
AB_CONST int kAttrG1Angle = 83;
AB_CONST int kAttrG2Jump = 84;
AB_CONST int kAttrMultiplicity = 85;     // knot multiplicity m of the line
AB_CONST int kAttrContinuityClass = 86;  // p - m: the C^k the knot guarantees

// The families of codes (geometry/model/attribute_catalogue.h names each code's family): what callers ask
// instead of comparing code ranges.
AB_FUNC bool isSurfaceCode(int code) { return code >= 0 && code < kSurfaceAttributeEnd; }
AB_FUNC bool isHighlightCode(int code) { return code == kAttrZebra || code == kAttrIsophotes; }
AB_FUNC bool isLineCode(int code) { return code >= kAttrC1Jump && code <= kAttrContinuityClass; }

AB_NAMESPACE_END

#endif  // AB_KERNELS_ATTRIBUTE_CODES_H
