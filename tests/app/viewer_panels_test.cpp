// The viewer's sidebar drawn in an ImGui context without a window (ImGui lays out on the CPU): every widget
// and its label must fit inside the sidebar, so that nothing a user reads ("blocks per face", "block size
// px", ramp and range labels) is clipped at its right edge, for the scenes the viewer opens.
#include "app/viewer/viewer_panels.h"
#include "app/pick_record.h"
#include "app/scene_model.h"
#include "app/viewer/viewer_input.h"
#include "app/viewer/viewer_state.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace ab {
namespace {

// ImGui with its default font, as the viewer sets it up (the viewer's backends only upload the atlas).
class ImGuiContextForTest {
 public:
  ImGuiContextForTest() {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280.0f, 900.0f);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    ImGui::StyleColorsLight();
  }
  ~ImGuiContextForTest() { ImGui::DestroyContext(); }
  ImGuiContextForTest(const ImGuiContextForTest&) = delete;
  ImGuiContextForTest& operator=(const ImGuiContextForTest&) = delete;
};

// How far the widest item of the sidebar reaches past the sidebar's content area (<= 0: everything fits).
// The second frame is measured: the first one opens the collapsing headers' default state.
float overhang(ViewerState& st) {
  float reach = 0.0f;
  for (int frame = 0; frame < 2; ++frame) {
    ImGui::NewFrame();
    drawPanels(st, kSidebarWidth, 900);
    ImGuiWindow* w = ImGui::FindWindowByName("Attribute Blocks");
    EXPECT_NE(w, nullptr);
    if (w != nullptr) reach = w->DC.CursorMaxPos.x - w->WorkRect.Max.x;
    ImGui::EndFrame();
  }
  return reach;
}

std::string example(const std::string& name) { return std::string(AB_SOURCE_DIR) + "/examples/" + name; }

TEST(ViewerPanels, EveryLabelFitsTheSidebarInParameterAndPixelSpace) {
  ImGuiContextForTest context;
  for (const char* file : {"torus_2x2.scene.json", "torus.obj", "quad_mesh_curvature.scene.json"}) {
    SCOPED_TRACE(file);
    ViewerState st(loadSceneOrSurface(example(file)));
    st.prepared.scene.space = TilingSpace::Parameter;
    EXPECT_LE(overhang(st), 0.5f) << "parameter space: a label is clipped at the sidebar's edge";
    st.prepared.scene.space = TilingSpace::Pixel;
    EXPECT_LE(overhang(st), 0.5f) << "pixel space: a label is clipped at the sidebar's edge";
  }
}

// Issue 30: the panel's range of each attribute is the legend's. Both read the slot's AttributeDisplay (the
// panel prints summary(), the legend rangeRuleLabel of range()): a flat K (a developable sheet) reads
// "flat 0" in both, not an "auto" range of round-off beside a "flat" legend; a manual range set in the panel
// is the legend's and the ramp's.
TEST(ViewerPanels, TheRangeTextIsTheLegends) {
  ImGuiContextForTest context;
  ViewerState st(loadSceneOrSurface(example("bent_sheet.obj")));
  ASSERT_EQ(st.prepared.scene.attributes[0].name, "K");
  ASSERT_EQ(st.prepared.displays[0].range().rule, RangeRule::Flat);
  EXPECT_EQ(st.prepared.displays[0].summary(), "flat 0");
  for (const AttributeDisplay& d : st.prepared.displays) {
    const std::string label = rangeRuleLabel(d.range());
    EXPECT_EQ(d.summary().substr(0, label.size()), label);
  }
  st.prepared.displays[1].manual = manualRange(-0.25, 0.5);
  EXPECT_LE(overhang(st), 0.5f);  // the panel draws the manual range's widgets
  EXPECT_EQ(st.prepared.displays[1].summary(), "manual [-0.25, 0.5]");
  const shared::UniformBlock block = makeUniformBlock(st.prepared, 640, 480, 0.0);
  EXPECT_EQ(block.ramps[1].lo, -0.25f);
  EXPECT_EQ(block.ramps[1].hi, 0.5f);
  EXPECT_EQ(st.currentScene(640, 480).attributes[1].range.kind, RangeKind::Explicit);
}

// The measure itself: a label wider than the sidebar is seen.
TEST(ViewerPanels, AClippedLabelIsMeasured) {
  ImGuiContextForTest context;
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(kSidebarWidth), 200.0f));
  ImGui::Begin("probe window");
  float v = 0.0f;
  ImGui::SliderFloat("a label that is far too long to sit right of a full-width slider", &v, 0.0f, 1.0f);
  ImGuiWindow* w = ImGui::GetCurrentWindow();
  const float reach = w->DC.CursorMaxPos.x - w->WorkRect.Max.x;
  ImGui::End();
  ImGui::EndFrame();
  EXPECT_GT(reach, 10.0f);
}

// The hover tooltip shows every attribute of the scene at the point (the sample field included), the one under
// the cursor marked, with the values of the pick record: not just K and H whatever the scene shows.
TEST(ViewerTooltip, ListsEveryAttributeOfTheSceneAtThePoint) {
  const LoadedScene input = loadSceneOrSurface(example("heated_plate.scene.json"));
  std::vector<std::pair<int, int>> pixels;
  for (int y = 100; y < 500; y += 23)
    for (int x = 100; x < 700; x += 29) pixels.emplace_back(x, y);
  int checked = 0;
  for (const PickRecord& r : pickPixels(input, 800, 600, pixels)) {
    if (!r.hit || r.attribute.empty()) continue;
    const std::vector<std::string> lines = hoverLines(r, input.scene);
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines[0].rfind("face ", 0), 0u) << lines[0];
    int marked = 0;
    std::size_t k = 1;
    for (const AttributeSpec& a : input.scene.attributes) {
      if (a.highlight != Highlight::None && a.name != r.attribute) continue;
      ASSERT_LT(k, lines.size()) << a.name;
      const std::string& line = lines[k++];
      const bool under = a.name == r.attribute;
      marked += under ? 1 : 0;
      EXPECT_EQ(line.substr(0, 2 + a.name.size()), std::string(under ? ">" : " ") + " " + a.name) << line;
      double value = a.field >= 0 ? std::nan("") : r.attributes.value(a.attribute, a.params);
      for (const auto& [name, v] : r.fields)
        if (name == a.name) value = v;
      char expected[128];
      if (std::isfinite(value))
        std::snprintf(expected, sizeof expected, " = %.6g", value);
      else
        std::snprintf(expected, sizeof expected, ": no data");
      EXPECT_EQ(line.substr(2 + a.name.size()), expected) << line;
    }
    EXPECT_EQ(k, lines.size());
    EXPECT_EQ(marked, 1) << r.attribute;
    ++checked;
  }
  EXPECT_GT(checked, 10);
  EXPECT_GE(input.scene.attributes.size(), 3u);
}

}  // namespace
}  // namespace ab
