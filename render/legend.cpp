#include "render/legend.h"
#include "render/ramps.h"

#include "kernels/attribute_blocks.h"

#include <stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <stdexcept>

namespace ab {

struct Font::Impl {
  std::vector<unsigned char> data;
  stbtt_fontinfo info{};
};

Font::Font(const std::string& path) : impl_(std::make_unique<Impl>()) {
  std::ifstream in(path, std::ios::binary);
  impl_->data.assign(std::istreambuf_iterator<char>(in), {});
  if (impl_->data.empty() || !stbtt_InitFont(&impl_->info, impl_->data.data(), 0))
    throw std::runtime_error("cannot read the legend font " + path + " (install fonts-dejavu-core)");
}

Font::~Font() = default;

std::string Font::defaultPath() { return AB_LEGEND_FONT; }

int Font::width(const std::string& text, float px) const {
  const float scale = stbtt_ScaleForPixelHeight(&impl_->info, px);
  int w = 0;
  for (unsigned char c : text) {
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&impl_->info, c, &advance, &lsb);
    w += static_cast<int>(std::lround(advance * scale));
  }
  return w;
}

void Font::draw(Image& image, int x, int y, const std::string& text, float px, glm::vec3 color) const {
  const float scale = stbtt_ScaleForPixelHeight(&impl_->info, px);
  for (unsigned char c : text) {
    int advance = 0, lsb = 0, w = 0, h = 0, xoff = 0, yoff = 0;
    stbtt_GetCodepointHMetrics(&impl_->info, c, &advance, &lsb);
    unsigned char* bitmap = stbtt_GetCodepointBitmap(&impl_->info, scale, scale, c, &w, &h, &xoff, &yoff);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const int px0 = x + xoff + i, py0 = y + yoff + j;
        if (px0 < 0 || py0 < 0 || px0 >= image.width || py0 >= image.height) continue;
        const float a = bitmap[j * w + i] / 255.0f;
        std::uint8_t* p = image.pixel(px0, py0);
        for (int k = 0; k < 3; ++k)
          p[k] = static_cast<std::uint8_t>(std::lround(p[k] * (1.0f - a) + 255.0f * color[k] * a));
      }
    stbtt_FreeBitmap(bitmap, nullptr);
    x += static_cast<int>(std::lround(advance * scale));
  }
}

int legendPanelWidth(const Scene& scene, int width) {
  if (!scene.legend) return 0;
  return std::clamp(width / 4, 110, 340);
}

std::vector<double> legendTicks(double lo, double hi, bool logScale) {
  std::vector<double> ticks;
  if (logScale && lo > 0.0) {
    for (double e = std::ceil(std::log10(lo) - 1e-9); std::pow(10.0, e) <= hi * (1 + 1e-9); e += 1.0)
      ticks.push_back(std::pow(10.0, e));
    if (ticks.size() < 3) ticks = {lo, std::sqrt(lo * hi), hi};
    return ticks;
  }
  const double raw = (hi - lo) / 4.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double step = (f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0) * mag;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-9 * step ? 0.0 : t);
  if (ticks.size() < 3) ticks = {lo, 0.5 * (lo + hi), hi};
  return ticks;
}

namespace {

// Enough significant digits that the ticks of a narrow range (a nearly constant attribute) differ.
std::string formatTick(double v, double lo, double hi) {
  const double spread = std::max(std::abs(lo), std::abs(hi)) / std::max(hi - lo, 1e-300);
  const int digits = std::clamp(3 + static_cast<int>(std::ceil(std::log10(std::max(spread, 1.0)))) - 1, 3, 12);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

void fillRect(Image& image, int x0, int y0, int w, int h, glm::vec3 c) {
  for (int y = std::max(y0, 0); y < std::min(y0 + h, image.height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x0 + w, image.width); ++x) {
      std::uint8_t* p = image.pixel(x, y);
      for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::lround(255.0f * c[k]));
    }
}

void frameRect(Image& image, int x0, int y0, int w, int h, glm::vec3 c) {
  fillRect(image, x0, y0, w, 1, c);
  fillRect(image, x0, y0 + h - 1, w, 1, c);
  fillRect(image, x0, y0, 1, h, c);
  fillRect(image, x0 + w - 1, y0, 1, h, c);
}

// matplotlib's `extend`: a triangle beside the bar end, in the end colour, says that values beyond the
// range exist and take that colour. `tipX` is the apex column, `baseX` the column next to the bar.
void drawEndCap(Image& image, int baseX, int tipX, int y0, int h, glm::vec3 fill, glm::vec3 frame) {
  const int n = std::abs(baseX - tipX) + 1, dir = tipX < baseX ? -1 : 1;
  for (int k = 0; k < n; ++k) {
    const double half = 0.5 * h * (1.0 - static_cast<double>(k) / n);
    const int top = y0 + static_cast<int>(std::lround(0.5 * h - half));
    const int height = std::max(1, static_cast<int>(std::lround(2.0 * half)));
    fillRect(image, baseX + dir * k, top, 1, height, fill);
    fillRect(image, baseX + dir * k, top - 1, 1, 1, frame);
    fillRect(image, baseX + dir * k, top + height, 1, 1, frame);
  }
}

// A small horizontal sample of the ramp (the layout key's cells).
void drawRampSwatch(Image& image, int x0, int y0, int w, int h, const shared::Context& ctx, int ramp) {
  for (int i = 0; i < w; ++i) fillRect(image, x0 + i, y0, 1, h, shared::stopColor(ctx, (i + 0.5f) / w, ramp));
}

}  // namespace

namespace {

// The leading whole words of `text` that fit `maxWidth` (at least the first word), without a trailing ',' or
// ':' and without an unclosed '(' group; `rest` receives what follows.
std::string leadingWords(const Font& font, const std::string& text, float px, int maxWidth, std::string& rest) {
  std::size_t cut = text.find(' ');
  if (cut == std::string::npos || font.width(text, px) <= maxWidth) {
    rest.clear();
    return text;
  }
  for (std::size_t next = text.find(' ', cut + 1); next != std::string::npos; next = text.find(' ', next + 1)) {
    if (font.width(text.substr(0, next), px) > maxWidth) break;
    cut = next;
  }
  std::string head = text.substr(0, cut);
  const std::size_t open = head.rfind('(');
  if (open != std::string::npos && head.find(')', open) == std::string::npos && open > 0) {
    cut = open - 1;  // the space before the group
    head = text.substr(0, cut);
  }
  rest = cut < text.size() ? text.substr(cut + 1) : std::string();
  while (!head.empty() && (head.back() == ',' || head.back() == ':')) head.pop_back();
  return head;
}

}  // namespace

LegendTitle wrapLegendTitle(const Font& font, const std::string& name, const std::string& description, float px,
                            int maxWidth) {
  LegendTitle out;
  const std::string full = name + ": " + description;
  for (float scale : {1.0f, 0.85f}) {
    out.px = px * scale;
    if (font.width(full, out.px) <= maxWidth) {
      out.lines = {full};
      return out;
    }
  }
  std::string rest, unused;
  out.lines.push_back(leadingWords(font, full, out.px, maxWidth, rest));
  if (!rest.empty()) out.lines.push_back(leadingWords(font, rest, out.px, maxWidth, unused));
  return out;
}

namespace {

const glm::vec3 kInk(0.1f), kNoData(0.5f), kFrame(0.3f);
constexpr float kEntryLines = 5.2f;  // title, bar, ticks, range rule

// The attributes with a legend entry, each once, in first-seen order: the layout's, the background's and the
// continuity bands'.
std::vector<int> legendAttributes(const Scene& scene) {
  std::vector<int> shown;
  std::set<int> seen;
  for (const auto& row : scene.cells)
    for (int a : row)
      if (a >= 0 && seen.insert(a).second) shown.push_back(a);
  if (scene.backgroundAttribute >= 0 && seen.insert(scene.backgroundAttribute).second)
    shown.push_back(scene.backgroundAttribute);
  if (scene.continuity.attribute >= 0 && seen.insert(scene.continuity.attribute).second)
    shown.push_back(scene.continuity.attribute);
  return shown;
}

// The panel's proportions: the layout key keeps its room at the bottom and the entries share the rest, so
// the text shrinks (down to 9 px) as attributes are added.
struct LegendLayout {
  int margin = 0, barW = 0, keyCell = 0, keyH = 0;
  float px = 0.0f;  // text height
  int barH = 0, entryH = 0;
  int capW = 0;  // room for the end caps, kept for every bar so they align
};

// `entries`: the number of entries, plus 1 / kEntryLines for each second title line.
LegendLayout legendLayout(const Scene& scene, int imageHeight, int panelWidth, double entries) {
  LegendLayout l;
  l.margin = std::max(8, panelWidth / 16);
  l.barW = panelWidth - 2 * l.margin;
  l.keyCell = std::clamp(std::min(l.barW / std::max(scene.columns(), 1), imageHeight / (5 * std::max(scene.rows(), 1))),
                         10, 48);
  l.keyH = l.keyCell * scene.rows() + 2 * l.margin + 24;  // 24: the "layout" label
  const int available = imageHeight - l.keyH - l.margin;
  l.px = std::clamp(static_cast<float>(available / (std::max(entries, 1.0) * kEntryLines)), 9.0f, 16.0f);
  l.barH = static_cast<int>(l.px);
  l.entryH = static_cast<int>(l.px * kEntryLines);
  l.capW = std::max(4, l.barH * 3 / 4);
  return l;
}

// What every part of the panel draws with: columns [x0, x0 + panelWidth) of `image`.
struct LegendCanvas {
  Image& image;
  const Font& font;
  const shared::Context& ctx;  // the ramps as the shaders see them
  int x0, panelWidth;
  LegendLayout layout;
};

// One entry's bar, columns [bx, bx + bw): where its values sit, linearly or on the attribute's log scale.
struct BarAxis {
  const AttributeSpec& spec;
  const ResolvedRange& range;
  int bx, bw;

  double valueAt(double t) const {
    return spec.logScale ? range.lo * std::pow(range.hi / range.lo, t) : range.lo + t * (range.hi - range.lo);
  }
  int xOf(double v) const {
    const double t =
        spec.logScale ? std::log(v / range.lo) / std::log(range.hi / range.lo) : (v - range.lo) / (range.hi - range.lo);
    return bx + static_cast<int>(std::lround(t * (bw - 1)));
  }
};

void drawBar(const LegendCanvas& c, const BarAxis& axis, int a, int barY) {
  const ResolvedRange& range = axis.range;
  const int bx = axis.bx, bw = axis.bw, barH = c.layout.barH, capW = c.layout.capW;
  const bool flat = range.rule == RangeRule::Flat;
  for (int i = 0; i < bw; ++i) {
    // A flat range is one colour: the ramp around it would suggest values that do not occur.
    const double value = flat ? range.flatValue : axis.valueAt((i + 0.5) / bw);
    const glm::vec3 color = shared::rampColor(c.ctx, static_cast<float>(value), a, kNoData);
    fillRect(c.image, bx + i, barY, 1, barH, color);
  }
  frameRect(c.image, bx - 1, barY - 1, bw + 2, barH + 2, kFrame);
  if (range.extendLow)
    drawEndCap(c.image, bx - 2, bx - 1 - capW, barY, barH, shared::stopColor(c.ctx, 0.0f, a), kFrame);
  if (range.extendHigh)
    drawEndCap(c.image, bx + bw + 1, bx + bw + capW, barY, barH, shared::stopColor(c.ctx, 1.0f, a), kFrame);
}

// Whether neighbouring tick labels would collide.
bool ticksCrowded(const Font& font, const BarAxis& axis, const std::vector<double>& ticks, float tickPx) {
  int right = -1 << 30;
  for (double t : ticks) {
    const int lw = font.width(formatTick(t, axis.range.lo, axis.range.hi), tickPx);
    if (axis.xOf(t) - lw / 2 < right + 4) return true;
    right = axis.xOf(t) + lw / 2;
  }
  return false;
}

// The ticks of a bar, thinned (every other tick) until their labels do not collide, keeping at least three.
// A flat range has one tick, its value.
std::vector<double> barTicks(const Font& font, const BarAxis& axis, float tickPx) {
  const ResolvedRange& range = axis.range;
  const bool flat = range.rule == RangeRule::Flat;
  std::vector<double> ticks = flat ? std::vector<double>{} : legendTicks(range.lo, range.hi, axis.spec.logScale);
  if (flat && std::isfinite(range.flatValue)) ticks = {range.flatValue};
  while (ticks.size() > 3 && ticksCrowded(font, axis, ticks, tickPx)) {
    std::vector<double> half;
    for (std::size_t i = 0; i < ticks.size(); i += 2) half.push_back(ticks[i]);
    ticks = half;
  }
  return ticks;
}

void drawTicks(const LegendCanvas& c, const BarAxis& axis, const std::vector<double>& ticks, int barY, float tickPx) {
  const float px = c.layout.px;
  const int barH = c.layout.barH;
  for (double t : ticks) {
    const int tx = axis.xOf(t);
    fillRect(c.image, tx, barY + barH, 1, static_cast<int>(px * 0.35f), kInk);
    const std::string label = formatTick(t, axis.range.lo, axis.range.hi);
    const int lw = c.font.width(label, tickPx);
    const int lx = std::clamp(tx - lw / 2, c.x0 + 2, c.x0 + c.panelWidth - lw - 2);
    c.font.draw(c.image, lx, barY + barH + static_cast<int>(px * 0.35f + tickPx), label, tickPx, kInk);
  }
}

// The room a second title line takes.
int secondLineHeight(const LegendTitle& title) {
  return title.lines.size() > 1 ? static_cast<int>(title.px * 1.15f) : 0;
}

// The entry of attribute `a` at row y: title (one or two lines), bar with end caps, ticks and the range rule.
void drawLegendEntry(const LegendCanvas& c, const PreparedScene& prepared, int a, const LegendTitle& title, int y) {
  const Scene& scene = prepared.scene;
  const LegendLayout& l = c.layout;
  const float px = l.px;
  const AttributeSpec& spec = scene.attributes[a];
  const ResolvedRange range = prepared.displays[a].range();
  for (std::size_t i = 0; i < title.lines.size(); ++i)
    c.font.draw(c.image, c.x0 + l.margin, y + static_cast<int>(px) + static_cast<int>(i) * secondLineHeight(title),
                title.lines[i], title.px, kInk);
  const int barY = y + static_cast<int>(px * 1.4f) + secondLineHeight(title);
  const BarAxis axis{spec, range, c.x0 + l.margin + l.capW, l.barW - 2 * l.capW};
  drawBar(c, axis, a, barY);
  const float tickPx = px * 0.85f;
  drawTicks(c, axis, barTicks(c.font, axis, tickPx), barY, tickPx);
  // How the range was chosen (auto 2-98%, minmax, manual, ...), so a reader knows what the ends mean.
  c.font.draw(c.image, c.x0 + l.margin, barY + l.barH + static_cast<int>(px * 0.35f + tickPx + px * 1.05f),
              range.rule == RangeRule::Flat && range.flatValue == std::numeric_limits<double>::infinity()
                  ? "flat: infinite"
                  : rangeRuleLabel(range),
              tickPx, glm::vec3(0.35f));
}

// Layout key: which cell of the kr x kc block shows which attribute, below the entries (which end at y).
void drawLayoutKey(const LegendCanvas& c, const Scene& scene, int y) {
  const LegendLayout& l = c.layout;
  const float px = l.px;
  const int keyCell = l.keyCell;
  int ky = std::max(y + l.margin / 2, c.image.height - l.keyH);
  c.font.draw(c.image, c.x0 + l.margin, ky + static_cast<int>(px), "layout", px, kInk);
  ky += static_cast<int>(px * 1.5f);
  for (int r = 0; r < scene.rows(); ++r)
    for (int col = 0; col < scene.columns(); ++col) {
      const int a = scene.cells[r][col];
      const int cx = c.x0 + l.margin + col * keyCell, cy = ky + r * keyCell;
      fillRect(c.image, cx, cy, keyCell, keyCell, glm::vec3(1.0f));
      frameRect(c.image, cx, cy, keyCell, keyCell, kFrame);
      if (a < 0) continue;
      // The name over a swatch of the cell's ramp (the lower third), so the key matches the lenses' colours.
      const int swatchH = std::max(3, keyCell / 3);
      drawRampSwatch(c.image, cx + 1, cy + keyCell - 1 - swatchH, keyCell - 2, swatchH, c.ctx, a);
      const std::string& name = scene.attributes[a].name;
      const float kpx = std::min(px, keyCell * 0.45f);
      const int textBase = cy + (keyCell - swatchH) / 2 + static_cast<int>(kpx * 0.35f);
      c.font.draw(c.image, cx + (keyCell - c.font.width(name, kpx)) / 2, textBase, name, kpx, kInk);
    }
}

// The titles of the entries at the layout's text size; returns how many take a second line.
int wrapTitles(const Font& font, const Scene& scene, const std::vector<int>& shown, const LegendLayout& layout,
               std::vector<LegendTitle>& titles) {
  titles.clear();
  int second = 0;
  for (int a : shown) {
    const AttributeSpec& spec = scene.attributes[a];
    titles.push_back(wrapLegendTitle(font, spec.name, attributeLegendDescription(scene, spec), layout.px, layout.barW));
    second += titles.back().lines.size() > 1 ? 1 : 0;
  }
  return second;
}

}  // namespace

void drawLegends(Image& image, int x0, int panelWidth, const PreparedScene& prepared, const Font& font) {
  const Scene& scene = prepared.scene;
  // The ramps as the shaders see them (the viewport size does not matter to ramps).
  const shared::UniformBlock block = makeUniformBlock(prepared, 1, 1, 0.0);
  const shared::Context ctx = makeContext(prepared, block);
  const std::vector<int> shown = legendAttributes(scene);
  // Titles that need two lines make room for them (the text shrinks as for more entries).
  const double entries = static_cast<double>(shown.size());
  LegendLayout layout = legendLayout(scene, image.height, panelWidth, entries);
  std::vector<LegendTitle> titles;
  const int second = wrapTitles(font, scene, shown, layout, titles);
  if (second > 0) {
    layout = legendLayout(scene, image.height, panelWidth, entries + second / kEntryLines);
    wrapTitles(font, scene, shown, layout, titles);
  }
  const LegendCanvas canvas{image, font, ctx, x0, panelWidth, layout};
  int y = canvas.layout.margin;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    drawLegendEntry(canvas, prepared, shown[i], titles[i], y);
    y += canvas.layout.entryH + secondLineHeight(titles[i]);
  }
  drawLayoutKey(canvas, scene, y);
}

}  // namespace ab
