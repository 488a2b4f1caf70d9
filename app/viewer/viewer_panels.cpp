#include "app/viewer/viewer_panels.h"

#include "base/format.h"
#include "render/ramps.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <sstream>

namespace ab {

namespace {

std::vector<std::string> rampNames() {
  std::vector<std::string> names;
  std::istringstream in(namedRampList());
  for (std::string name; std::getline(in, name, ',');) names.push_back(name.substr(name.find_first_not_of(' ')));
  return names;
}

bool dragDouble2(const char* label, glm::dvec2& v, float speed, double lo, double hi) {
  return ImGui::DragScalarN(label, ImGuiDataType_Double, &v.x, 2, speed, &lo, &hi, "%.3f");
}

void lensPanel(ViewerState& st) {
  Scene& s = st.prepared.scene;
  float size = static_cast<float>(s.lensSize);
  if (ImGui::SliderFloat("lens size", &size, 0.0f, 1.0f)) {
    s.lensSize = size;
    st.dirty = true;
  }
  if (dragDouble2("phase", s.phase, 0.01f, -100.0, 100.0)) st.dirty = true;
  if (ImGui::Checkbox("crawl", &st.crawling)) st.dirty = true;
  ImGui::SameLine();
  ImGui::Text("t = %.2f s", st.seconds);
  if (dragDouble2("crawl speed", s.crawl, 0.01f, -20.0, 20.0)) st.dirty = true;
}

void layoutPanel(ViewerState& st) {
  Scene& s = st.prepared.scene;
  int space = s.space == TilingSpace::Pixel ? 1 : 0;
  bool changed = ImGui::RadioButton("parameter", &space, 0);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("pixel space", &space, 1);
  if (changed && (space == 1) != (s.space == TilingSpace::Pixel)) {
    s.space = space == 1 ? TilingSpace::Pixel : TilingSpace::Parameter;
    s.blocks = space == 1 ? glm::dvec2(160.0) : glm::dvec2(6.0);  // the scene format's defaults
    st.dirty = true;
  }
  if (dragDouble2(space == 1 ? "block size px" : "blocks per face", s.blocks, space == 1 ? 1.0f : 0.05f, 0.1, 4096.0))
    st.dirty = true;
  int rows = s.rows(), columns = s.columns();
  bool resized = ImGui::SliderInt("rows", &rows, 1, 8);
  resized |= ImGui::SliderInt("columns", &columns, 1, 8);
  if (resized) {
    std::vector<std::vector<int>> cells(static_cast<std::size_t>(rows),
                                        std::vector<int>(static_cast<std::size_t>(columns)));
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < columns; ++c)
        cells[r][c] = r < s.rows() && c < s.columns() ? s.cells[r][c] : (r * columns + c) % st.prepared.slotCount;
    s.cells = cells;
    st.dirty = true;
  }
  for (int r = 0; r < s.rows(); ++r)
    for (int c = 0; c < s.columns(); ++c) {
      ImGui::PushID(r * 64 + c);
      if (c > 0) ImGui::SameLine();
      ImGui::SetNextItemWidth(60.0f);
      const int slot = s.cells[r][c];
      if (ImGui::BeginCombo("##cell", slot < 0 ? "-" : s.attributes[static_cast<std::size_t>(slot)].name.c_str())) {
        for (int k = -1; k < st.prepared.slotCount; ++k)
          if (ImGui::Selectable(k < 0 ? "- (blank)" : s.attributes[static_cast<std::size_t>(k)].name.c_str(),
                                k == slot)) {
            s.cells[r][c] = k;
            st.dirty = true;
          }
        ImGui::EndCombo();
      }
      ImGui::PopID();
    }
}

void attributePanel(ViewerState& st) {
  const std::vector<std::string> names = rampNames();
  bool changed = false;
  for (int k = 0; k < st.prepared.slotCount; ++k) {
    // The slot's spec and display (render/attribute_display.h): what the legend and the renderers read.
    AttributeDisplay& d = st.prepared.displays[static_cast<std::size_t>(k)];
    AttributeSpec& a = st.prepared.scene.attributes[static_cast<std::size_t>(k)];
    ImGui::PushID(k);
    ImGui::Text("%s", a.name.c_str());
    ImGui::SameLine(60.0f);
    ImGui::SetNextItemWidth(100.0f);
    if (ImGui::BeginCombo("ramp", a.ramp.c_str())) {
      for (const std::string& name : names)
        if (ImGui::Selectable(name.c_str(), name == a.ramp)) {
          a.ramp = name;
          a.colors.clear();
          a.stops.clear();
          a.diverging = isDivergingRamp(name);
          changed = true;
        }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    bool manual = d.manual.has_value();
    if (ImGui::Checkbox("manual", &manual)) {
      d.manual = manual ? std::optional<ResolvedRange>(manualRange(d.resolved.lo, d.resolved.hi)) : std::nullopt;
      changed = true;
    }
    if (d.manual) {
      double range[2] = {d.manual->lo, d.manual->hi};
      const double step = std::max(1e-6, 0.002 * (d.resolved.hi - d.resolved.lo));
      if (ImGui::DragScalarN("range", ImGuiDataType_Double, range, 2, static_cast<float>(step), nullptr, nullptr,
                             "%.4g")) {
        d.manual = manualRange(range[0], range[1]);
        changed = true;
      }
      if (a.diverging && !(d.manual->lo < a.center && a.center < d.manual->hi))
        ImGui::TextColored({0.8f, 0.2f, 0.1f, 1.0f}, "centre %g is outside the range", a.center);
    } else {
      ImGui::TextDisabled("%s", d.summary().c_str());  // as the legend words it
    }
    ImGui::PopID();
  }
  if (changed) st.dirty = true;
}

void lookPanel(ViewerState& st) {
  Scene& s = st.prepared.scene;
  if (ImGui::Checkbox("lighting", &s.lighting)) st.dirty = true;
  const char* current = s.background == BackgroundMode::Shaded ? "shaded"
                        : s.background == BackgroundMode::None
                            ? "none"
                            : s.attributes[static_cast<std::size_t>(s.backgroundAttribute)].name.c_str();
  if (ImGui::BeginCombo("background", current)) {
    if (ImGui::Selectable("shaded", s.background == BackgroundMode::Shaded)) {
      s.background = BackgroundMode::Shaded;
      st.dirty = true;
    }
    if (ImGui::Selectable("none", s.background == BackgroundMode::None)) {
      s.background = BackgroundMode::None;
      st.dirty = true;
    }
    for (int k = 0; k < st.prepared.slotCount; ++k)
      if (ImGui::Selectable(s.attributes[static_cast<std::size_t>(k)].name.c_str(),
                            s.background == BackgroundMode::Attribute && s.backgroundAttribute == k)) {
        s.background = BackgroundMode::Attribute;
        s.backgroundAttribute = k;
        st.dirty = true;
      }
    ImGui::EndCombo();
  }
  int exact = s.evaluation == Evaluation::Exact ? 1 : 0;
  bool changed = ImGui::RadioButton("exact", &exact, 1);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("interpolated", &exact, 0);
  if (changed) {
    s.evaluation = exact ? Evaluation::Exact : Evaluation::Interpolated;
    st.dirty = true;
  }
  if (!st.prepared.allFacesExact) ImGui::TextDisabled("(some faces: per-vertex values only)");
  if (ImGui::Checkbox("edges", &s.edges)) st.dirty = true;
  ImGui::SameLine();
  if (ImGui::Checkbox("spans", &s.spans)) st.dirty = true;
  if (ImGui::SliderInt("dashes", &s.spanDashes, 0, 64)) st.dirty = true;
  if (ImGui::SliderInt("isolines", &s.isolines, 0, 64)) st.dirty = true;
  float width = static_cast<float>(s.lineWidth);
  if (ImGui::SliderFloat("line width", &width, 0.5f, 8.0f)) {
    s.lineWidth = width;
    st.dirty = true;
  }
}

// Every pick of the session in a table (newest last), with clear and CSV export.
void pickListPanel(ViewerState& st, PanelRequests& requests) {
  if (st.picks.empty()) {
    ImGui::TextDisabled("click the surface to add picks");
  } else if (ImGui::BeginTable("picks", 6, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY,
                               ImVec2(0.0f, 160.0f))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    for (const char* h : {"pixel", "face", "u", "v", "attribute", "shown"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (const PickRecord& r : st.picks) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%d,%d", r.x, r.y);
      if (!r.hit) {
        ImGui::TableNextColumn();
        ImGui::TextDisabled("no surface");
        continue;
      }
      ImGui::TableNextColumn();
      ImGui::Text("%d", r.hit->location.face);
      ImGui::TableNextColumn();
      ImGui::Text("%.6g", r.hit->location.u);
      ImGui::TableNextColumn();
      ImGui::Text("%.6g", r.hit->location.v);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(r.attribute.empty() ? "-" : r.attribute.c_str());
      ImGui::TableNextColumn();
      if (r.hit->shown) ImGui::Text("%.6g", *r.hit->shown);
    }
    ImGui::EndTable();
  }
  if (ImGui::Button("clear")) st.picks.clear();
  ImGui::SameLine();
  ImGui::InputText("##picks", &st.picksPath);
  ImGui::SameLine();
  requests.exportPicks = ImGui::Button("export CSV");
}

}  // namespace

void drawPickPanel(const ViewerState& st, float left, float bottom) {
  ImGui::SetNextWindowPos(ImVec2(left, bottom), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("Pick (exact values)", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove);
  if (!st.pick) {
    ImGui::TextDisabled("click the surface");
    ImGui::End();
    return;
  }
  // The record `pick` prints, laid out compactly: scalars at full (round-trip) precision.
  const nlohmann::ordered_json j = pickJson(*st.pick);
  auto number = [](const nlohmann::ordered_json& x) {
    return x.is_number() ? formatNumber(x.get<double>()) : x.dump();
  };
  ImGui::Text("pixel %s", j["pixel"].dump().c_str());
  if (!st.pick->hit) {
    ImGui::TextDisabled("no surface here");
    ImGui::End();
    return;
  }
  ImGui::SameLine();
  ImGui::Text("  face %d   attribute %s   shown %s", j["face"].get<int>(), j["attribute"].dump().c_str(),
              number(j["shown"]).c_str());
  ImGui::Text("u %s   v %s", number(j["u"]).c_str(), number(j["v"]).c_str());
  ImGui::Text("span %s   color %s   refined %s", j["span"].dump().c_str(), j["color"].dump().c_str(),
              j["refined"].dump().c_str());
  for (const char* key : {"point", "normal"}) {
    const nlohmann::ordered_json& v = j[key];
    ImGui::Text("%-6s %.9g, %.9g, %.9g", key, v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  }
  if (ImGui::BeginTable("attributes", 4, ImGuiTableFlags_SizingFixedFit)) {
    for (Attribute a : kAllAttributes) {
      const std::string key(attributeName(a));
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(key.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted((number(j[key]) + "   ").c_str());
    }
    for (const auto& [name, value] : st.pick->fields) {  // the scene's non-geometric attributes
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted((formatNumber(value) + "   ").c_str());
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

PanelRequests drawPanels(ViewerState& st, int width, int height) {
  PanelRequests requests;
  ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(width), static_cast<float>(height)));
  ImGui::Begin("Attribute Blocks", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::Text("frame %.1f ms (%.0f fps), picture %.1f ms", st.frameMs, st.frameMs > 0.0 ? 1e3 / st.frameMs : 0.0,
              st.pictureMs);
  ImGui::Text("showing: %s", st.showing.c_str());
  // Labels sit right of their widgets: reserve the widest one ("blocks per face") plus spacing, so none is
  // clipped at the panel's edge whatever the font.
  const ImGuiStyle& style = ImGui::GetStyle();
  ImGui::PushItemWidth(-(ImGui::CalcTextSize("blocks per face").x + style.ItemInnerSpacing.x + style.WindowPadding.x));
  if (ImGui::CollapsingHeader("Lenses", ImGuiTreeNodeFlags_DefaultOpen)) lensPanel(st);
  if (ImGui::CollapsingHeader("Tiling and blocks", ImGuiTreeNodeFlags_DefaultOpen)) layoutPanel(st);
  if (ImGui::CollapsingHeader("Attributes", ImGuiTreeNodeFlags_DefaultOpen)) attributePanel(st);
  if (ImGui::CollapsingHeader("Look and overlays", ImGuiTreeNodeFlags_DefaultOpen)) lookPanel(st);
  if (ImGui::CollapsingHeader("Camera")) {
    ImGui::TextDisabled("drag: orbit, right/shift-drag: pan, wheel: zoom");
    ImGui::TextDisabled("arrow keys: orbit, Page Up/Down: zoom");
    requests.resetCamera = ImGui::Button("reset camera");
    // While the camera moves: the cheap picture of --motion-lod; the scene's own once it rests.
    int lod = static_cast<int>(st.motionLod);
    if (ImGui::Combo("while moving", &lod, "interpolated\0half resolution\0scene's own (off)\0"))
      st.motionLod = static_cast<MotionLod>(lod);
  }
  if (ImGui::CollapsingHeader("Pick list", ImGuiTreeNodeFlags_DefaultOpen)) pickListPanel(st, requests);
  if (ImGui::CollapsingHeader("Save", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::InputText("##scene", &st.scenePath);
    ImGui::SameLine();
    requests.saveScene = ImGui::Button("save scene");
    ImGui::InputText("##png", &st.pngPath);
    ImGui::SameLine();
    requests.savePng = ImGui::Button("save PNG");
    if (!st.message.empty()) ImGui::TextWrapped("%s", st.message.c_str());
  }
  ImGui::PopItemWidth();
  ImGui::End();
  return requests;
}

}  // namespace ab
