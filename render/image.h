#pragma once
// Images that leave the renderers: 8-bit RGBA rows from the top, plus what tests compare: which pixels
// the surface covers and, per pixel, the value shown with its (u,v) and slot.
#include "kernels/gpu_layout.h"

#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace ab {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, top row first

  Image() = default;
  Image(int w, int h, std::uint8_t fill = 255) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, fill) {}
  std::uint8_t* pixel(int x, int y) { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
  const std::uint8_t* pixel(int x, int y) const { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
};

// What a renderer produces for the viewport (before legends are added).
struct RenderResult {
  Image color;                        // surface over a white background
  std::vector<std::uint8_t> covered;  // 1 where the surface was drawn
  // Where covered: shown value, (u,v), face and slot, packed by shared::packPixelData (kernels/gpu_layout.h);
  // read with shared::pixelValue, pixelUv, pixelFace, pixelSlot.
  std::vector<glm::vec4> data;
};

}  // namespace ab
