#pragma once
// AttributeDisplay: how one attribute slot is shown, the same in every view of it (as polyscope's
// ScalarQuantity owns a quantity's colour map and range): the range the scene's rule resolved to
// (prepareScene, from samples of what a picture can show), a manual range that replaces it (the viewer's
// panel), and from these and the slot's spec the range the ramp spans and the ramp parameters. The uniform
// block of both renderers, the legends, `pick`, `render -v` and the viewer's panel read a slot through it,
// so no view keeps a range or a ramp of its own.
#include "kernels/gpu_layout.h"
#include "render/auto_range.h"
#include "render/scene.h"

#include <optional>
#include <string>

namespace ab {

struct AttributeDisplay {
  ResolvedRange resolved;               // the spec's rule applied (prepareScene)
  std::optional<ResolvedRange> manual;  // set by hand (the viewer's panel, frozen ranges); replaces `resolved`

  // What the ramp spans and the legend shows: the manual range (rule Manual; one of width 0 widened by 1e-6 of
  // its magnitude) or the resolved one.
  ResolvedRange range() const;
  // The ramp parameters of `spec` (its ramp, scale, steps, code, parameters, limit) over range().
  shared::RampParams ramp(const AttributeSpec& spec) const;
  // One line as the legend words the range: "flat 0", "auto 2-98% [-0.5, 0.5]", "manual [0, 1]".
  std::string summary() const;
};

// A manual range [lo, hi] (lo <= hi).
ResolvedRange manualRange(double lo, double hi);

}  // namespace ab
