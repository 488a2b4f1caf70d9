#pragma once
// Colour ramps: the named stop tables (viridis, magma, blues, ... sequential; coolwarm, RdBu diverging),
// the paper's single and double ramps from explicit colours, user stops, and their translation into the
// shared RampParams that the fragment stage and the CPU renderer evaluate (kernels/
// attribute_blocks.h rampColor): the tables are data here, the evaluation exists once, in the shared header.
#include "kernels/gpu_layout.h"
#include "render/scene.h"

#include <optional>
#include <string>

namespace ab {

bool isNamedRamp(const std::string& name);
bool isDivergingRamp(const std::string& name);
// "viridis, magma, ..." for error messages, from the ramp table (all ramps, or only the diverging ones).
std::string namedRampList();
std::string divergingRampList();
// "#rrggbb" -> colour in 0..1.
std::optional<glm::vec3> parseHexColor(const std::string& text);

// The ramp of an attribute over the resolved range [lo, hi] (lo < hi; for diverging ramps lo < center < hi
// is not required: a side without values is simply not used). `code` is the geometric attribute code for
// exact evaluation (-1: per-vertex only).
// The code the fragment stage evaluates for an attribute: its geometric attribute code, or the highlight code.
int rampAttributeCode(const AttributeSpec& spec);
// Legend text of an attribute of `scene`: attributeDescription, what a highlight shows, or what a
// non-geometric attribute is computed from ("IDW samples", "distance to rest").
std::string attributeLegendDescription(const Scene& scene, const AttributeSpec& spec);

shared::RampParams makeRampParams(const AttributeSpec& spec, double lo, double hi, int code);

}  // namespace ab
