#include "app/viewer/edit_panel.h"

#include "base/format.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <string>

namespace ab {
namespace {

// Applies an edit, keeping the panel's message; returns whether it worked.
bool run(EditSession& session, ViewerState& st, const SurfaceEdit& edit) { return !session.apply(st, edit); }

void selectionSection(EditSession& session, ViewerState& st) {
  const NurbsSurface& s = *session.surface();
  if (session.selection.empty()) {
    ImGui::TextDisabled("click a control point (shift-click adds)");
    return;
  }
  const auto [i, j] = session.selection.front();
  if (session.selection.size() == 1) {
    ImGui::Text("point (%d, %d) of %d x %d", i, j, s.countU(), s.countV());
    glm::dvec3 p = s.point(i, j);
    if (ImGui::InputScalarN("xyz", ImGuiDataType_Double, &p.x, 3, nullptr, nullptr, "%.9g",
                            ImGuiInputTextFlags_EnterReturnsTrue))
      run(session, st, MovePointsEdit{{{i, j}}, p - s.point(i, j)});
    double w = s.weight(i, j);
    if (ImGui::InputDouble("weight", &w, 0.0, 0.0, "%.9g", ImGuiInputTextFlags_EnterReturnsTrue))
      run(session, st, SetWeightEdit{i, j, w});
  } else {
    ImGui::Text("%zu points selected", session.selection.size());
  }
  static glm::dvec3 delta(0.0);
  ImGui::InputScalarN("move by", ImGuiDataType_Double, &delta.x, 3, nullptr, nullptr, "%.6g");
  ImGui::SameLine();
  if (ImGui::Button("move")) run(session, st, MovePointsEdit{session.selection, delta});
  if (ImGui::Button("row")) {
    session.selection.clear();
    for (int k = 0; k < s.countU(); ++k) session.selection.emplace_back(k, j);
  }
  ImGui::SameLine();
  if (ImGui::Button("column")) {
    session.selection.clear();
    for (int k = 0; k < s.countV(); ++k) session.selection.emplace_back(i, k);
  }
  ImGui::SameLine();
  if (ImGui::Button("clear")) session.selection.clear();
}

void knotSection(EditSession& session, ViewerState& st, ParamDirection dir) {
  const NurbsSurface& s = *session.surface();
  const bool u = dir == ParamDirection::U;
  const std::vector<double>& knots = u ? s.knotsU() : s.knotsV();
  const int p = u ? s.degreeU() : s.degreeV();
  const double lo = knots[static_cast<size_t>(p)], hi = knots[knots.size() - 1 - static_cast<size_t>(p)];
  ImGui::PushID(u ? "u" : "v");
  ImGui::Text("%s: degree %d, %d points, domain [%s, %s]", u ? "u" : "v", p, u ? s.countU() : s.countV(),
              formatNumber(lo).c_str(), formatNumber(hi).c_str());
  int row = 0;
  for (const KnotMultiplicity& k : knotMultiplicities(knots)) {
    ImGui::PushID(row++);
    const bool interior = k.value > lo && k.value < hi;
    if (interior) {
      double value = k.value;
      ImGui::SetNextItemWidth(140.0f);
      const float speed = static_cast<float>(1e-3 * (hi - lo));
      ImGui::DragScalar("##knot", ImGuiDataType_Double, &value, speed, nullptr, nullptr, "%.9g");
      if (ImGui::IsItemDeactivatedAfterEdit() || (ImGui::IsItemActive() && value != k.value))
        if (value != k.value) run(session, st, MoveKnotEdit{dir, k.value, value});
      ImGui::SameLine();
      ImGui::Text("x%d", k.multiplicity);
      ImGui::SameLine();
      if (ImGui::SmallButton("+")) run(session, st, InsertKnotEdit{dir, k.value});
      ImGui::SameLine();
      if (ImGui::SmallButton("remove")) run(session, st, RemoveKnotEdit{dir, k.value, 1e-9});
    } else {
      ImGui::TextDisabled("%-14s x%d", formatNumber(k.value).c_str(), k.multiplicity);
    }
    ImGui::PopID();
  }
  static double insertAt[2] = {0.5, 0.5};
  double& at = insertAt[u ? 0 : 1];
  ImGui::SetNextItemWidth(140.0f);
  ImGui::InputDouble("##insert", &at, 0.0, 0.0, "%.9g");
  ImGui::SameLine();
  if (ImGui::Button("insert knot")) run(session, st, InsertKnotEdit{dir, at});
  if (ImGui::Button("uniform")) run(session, st, KnotSpacingEdit{dir, KnotSpacing::Uniform});
  ImGui::SameLine();
  if (ImGui::Button("clamped")) run(session, st, KnotSpacingEdit{dir, KnotSpacing::ClampedUniform});
  ImGui::SameLine();
  if (ImGui::Button("chord")) run(session, st, KnotSpacingEdit{dir, KnotSpacing::ChordLength});
  ImGui::SameLine();
  if (ImGui::Button("elevate")) run(session, st, ElevateDegreeEdit{dir});
  ImGui::PopID();
}

}  // namespace

void drawEditPanel(EditSession& session, ViewerState& st, float right, float top) {
  ImGui::SetNextWindowPos(ImVec2(right, top), ImGuiCond_FirstUseEver, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.9f);
  ImGui::SetNextWindowCollapsed(session.panelCollapsed, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Edit", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();  // collapsed: its title bar only
    return;
  }
  if (session.cage) ImGui::Checkbox("show cage", &session.showNet);
  if (!session.hasNurbs()) {
    ImGui::TextDisabled("no NURBS face to edit");
    ImGui::End();
    return;
  }
  if (session.editableFaces().size() > 1) {
    int face = session.face();
    ImGui::SetNextItemWidth(100.0f);
    if (ImGui::InputInt("face", &face)) session.setFace(face);
  }
  ImGui::Checkbox("net", &session.showNet);
  ImGui::SameLine();
  if (ImGui::Checkbox("compare", &session.compare)) st.dirty = true;
  ImGui::SameLine();
  bool frozen = session.frozen();
  if (ImGui::Checkbox("freeze ranges", &frozen)) session.setFrozen(st, frozen);
  ImGui::BeginDisabled(!session.history()->canUndo());
  if (ImGui::Button("undo")) session.undo(st);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!session.history()->canRedo());
  if (ImGui::Button("redo")) session.redo(st);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("re-tessellate")) session.retessellate(st);
  ImGui::SameLine();
  ImGui::TextDisabled("update %.1f ms", session.lastUpdateMs);
  ImGui::TextDisabled("drag a point: view plane; hold X/Y/Z/N: axis/normal");
  if (ImGui::CollapsingHeader("Control points", ImGuiTreeNodeFlags_DefaultOpen)) selectionSection(session, st);
  if (ImGui::CollapsingHeader("Knots")) {
    knotSection(session, st, ParamDirection::U);
    ImGui::Separator();
    knotSection(session, st, ParamDirection::V);
  }
  ImGui::SetNextItemWidth(180.0f);
  ImGui::InputText("##obj", &session.objPath);
  ImGui::SameLine();
  if (ImGui::Button("save OBJ")) {
    try {
      session.saveObj(st, session.objPath);
      st.message = "saved " + session.objPath;
    } catch (const std::exception& e) {
      st.message = e.what();
    }
  }
  if (!st.message.empty()) ImGui::TextWrapped("%s", st.message.c_str());
  ImGui::End();
}

}  // namespace ab
