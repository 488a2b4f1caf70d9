#pragma once
// The attribute catalogue: one row per attribute a scene can name, with what every consumer needs to know
// about it (name, description, family, parameters and their defaults, noise-floor rule, whether float
// evaluation is enough, default ramps). kernels/attribute_codes.h stays the only numbering and its formula
// lives in kernels/attribute_formulas.h; the scene parser, the range rules, the default scene, the
// precision choice, the help texts and the schema's enum all read this table (docs/architecture.md,
// "Adding an attribute").
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <span>
#include <string>
#include <string_view>

namespace ab {

// surface: evaluated from the derivatives (kernels/attribute_formulas.h); highlight: per pixel from the
// normal and the view; line: on knot lines and shared edges only (continuity bands); field: a scene's
// samples or reference surface, interpolated from the vertices.
enum class AttributeFamily { Surface, Highlight, Line, Field };

// Values within the noise floor count as zero in automatic ranges (render/auto_range.h): 1e-6 / L for
// curvatures (PerLength), 1e-6 / L^2 for Gaussian curvature (PerArea). Lengths (Length: |Su| .. |Svv|, the radii)
// and areas (Area: |Su x Sv|) snap nothing to zero, but their range is flat when it spreads less than 1e-6 L
// or 1e-6 L^2 (attributeFlatFloor). Radii (Radius: rmin, rmax) are lengths whose values above 1e6 L are infinite:
// 1 / the round-off of a zero curvature (the straight direction of a cylinder, a plane), not a radius a picture
// should spread its ramp over (attributeInfiniteAbove). L is the model size; None: neither.
enum class NoiseFloorRule { None, PerLength, PerArea, Length, Area, Radius };

// One parameter of an attribute's scene entry: a direction (3 numbers, finite, nonzero length) stored at
// AttributeSpec::params[offset..offset+2], or a number that sets the ramp's lower limit (offset
// kLimitParameter: values below it take the ramp's lowest colour; RampParams::below).
inline constexpr int kLimitParameter = -1;
struct AttributeParameter {
  std::string_view key;
  int size = 0;  // 3: a direction, 1: a number
  int offset = 0;
  glm::dvec3 defaultValue{0.0};
};

struct DefaultRamp {
  std::string_view name = "viridis";
  bool diverging = false;
};

struct AttributeRow {
  int code = -1;  // kernels/attribute_codes.h
  std::string_view name, description;
  AttributeFamily family = AttributeFamily::Surface;
  std::array<AttributeParameter, 2> parameters{};  // the first parameterCount are used
  int parameterCount = 0;
  NoiseFloorRule noiseFloor = NoiseFloorRule::None;
  bool floatIsEnough = false;  // float evaluation meets docs/gpu-precision.md's plan (first derivatives only)
  DefaultRamp ramp;            // an entry that gives no ramp
  DefaultRamp overview;        // the default scene of a bare surface file (render/default_scene.h)

  std::span<const AttributeParameter> params() const {
    return {parameters.data(), static_cast<std::size_t>(parameterCount)};
  }
};

// Every row, in code order within each family.
std::span<const AttributeRow> attributeCatalogue();
// The row of a code or a name (exact match); nullptr when there is none.
const AttributeRow* catalogueRow(int code);
const AttributeRow* catalogueRow(std::string_view name);
// The parameters of code's entry with every direction at its default (AttributeSpec::params).
glm::dvec4 defaultParameters(int code);
// The names of one family, space-separated ("su sv ... k2 rmin rmax ..."), for messages and help texts.
std::string catalogueNames(AttributeFamily family);

}  // namespace ab
