#pragma once
// Legends beside the rendered image: for each distinct attribute of the layout its name, its ramp as a bar
// (coloured by the shared rampColor, so it matches the surface) with end caps where values lie beyond the
// range (they take the end colours, as matplotlib's `extend`), at least three numeric ticks and the rule
// that chose the range (auto 2-98%, minmax, manual, ...; a flat range shows its one value), plus a small
// kr x kc key of which cell shows which attribute, each cell with a swatch of its ramp. Text is rasterized
// from a TrueType font with stb_truetype.
#include "render/image.h"
#include "render/prepared_scene.h"

#include <memory>
#include <string>
#include <vector>

namespace ab {

// A TrueType font for labels (DejaVu Sans by default). Throws std::runtime_error when unreadable.
class Font {
 public:
  explicit Font(const std::string& path = defaultPath());
  ~Font();
  static std::string defaultPath();

  // Draws `text` with its baseline at y, starting at x; `px` is the line height.
  void draw(Image& image, int x, int y, const std::string& text, float px, glm::vec3 color) const;
  int width(const std::string& text, float px) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Width of the legend panel for an image `width` pixels wide (0 when legends are off).
int legendPanelWidth(const Scene& scene, int width);

// Tick values for a ramp over [lo, hi]: "nice" round numbers, at least three (log scales: decades).
std::vector<double> legendTicks(double lo, double hi, bool logScale);

// A legend title on one line, or on two where it does not fit on one (issue 30: "force: distance to" lost
// the reference's name and scale): the whole "name: description" at `px` or 0.85 px on one line; else at
// 0.85 px the leading whole words that fit on the first line and the rest on the second, the rest shortened
// by whole words (never leaving a parenthesis open) only when even it does not fit.
struct LegendTitle {
  std::vector<std::string> lines;
  float px = 0.0f;
};
LegendTitle wrapLegendTitle(const Font& font, const std::string& name, const std::string& description, float px,
                            int maxWidth);

// Draws the legends into columns [x0, x0 + panelWidth) of `image`.
void drawLegends(Image& image, int x0, int panelWidth, const PreparedScene& prepared, const Font& font);

}  // namespace ab
