#pragma once
// Images that leave the renderers: 8-bit RGBA rows from the top, plus what tests compare: which pixels
// the surface covers and, per pixel, the value shown with its (u,v) and slot.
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
  Image color;                    // surface over a white background
  std::vector<std::uint8_t> covered;  // 1 where the surface was drawn
  // Where covered: shown value, u, v, and face + (slot + 1) / 16 (slot -1: background), see below.
  std::vector<glm::vec4> data;
};

// The face and the slot packed into RenderResult::data[k].w (exact in float for faces below 2^19).
inline int dataFace(const glm::vec4& d) { return static_cast<int>(d.w); }
inline int dataSlot(const glm::vec4& d) { return static_cast<int>((d.w - static_cast<float>(dataFace(d))) * 16.0f + 0.5f) - 1; }

}  // namespace ab
