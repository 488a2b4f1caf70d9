// Scene entries of the attribute catalogue (geometry/model/attribute_catalogue.h): `draft` with its pull
// direction and limit, `rmin` and `rmax`, labels. Parsing and refusals; the schema's enum and keys against
// the catalogue; the scene writer's round trip; the exact per-pixel value of the GL picture against the C++
// evaluation at the pixel's read-back (u,v).
#include "render_fixtures.h"

#include "render/scene_renderer.h"
#include "render/scene_writer.h"

#include "geometry/model/attribute_catalogue.h"
#include "geometry/model/attributes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>

namespace ab {
namespace {

Scene parseEntries(const std::string& entries, const std::string& rest = "") {
  return parseScene(R"({"surface": "torus.obj", "attributes": [)" + entries + "]" + rest + "}", "t.scene.json");
}

std::string refusal(const std::string& entries, const std::string& rest = "") {
  try {
    parseEntries(entries, rest);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(AttributeEntries, DraftCarriesItsCodeAndParameters) {
  const Scene s = parseEntries(R"("K", {"name": "draft", "pull": [0, 0, 2], "limit": 3},
                                  {"name": "draft", "label": "draft_x", "pull": [1, 0, 0]}, "rmin", "rmax")",
                               R"(, "layout": {"cells": [["draft", "draft_x"]]})");
  ASSERT_EQ(s.attributes.size(), 5u);
  const AttributeSpec& d = s.attributes[1];
  EXPECT_EQ(d.name, "draft");
  EXPECT_EQ(d.kind, "draft");
  EXPECT_EQ(d.code, shared::kAttrDraft);
  EXPECT_EQ(d.attribute, Attribute::Draft);
  EXPECT_EQ(d.params, glm::dvec4(0.0, 0.0, 2.0, 0.0));
  EXPECT_TRUE(d.limited);
  EXPECT_EQ(d.below, 3.0);
  EXPECT_TRUE(d.diverging) << "the catalogue's default ramp";
  const AttributeSpec& x = s.attributes[2];
  EXPECT_EQ(x.name, "draft_x");
  EXPECT_EQ(x.kind, "draft");
  EXPECT_EQ(x.params, glm::dvec4(1.0, 0.0, 0.0, 0.0));
  EXPECT_FALSE(x.limited);
  EXPECT_EQ(s.cells[0], (std::vector<int>{1, 2}));
  EXPECT_EQ(s.attributes[3].code, shared::kAttrRmin);
  EXPECT_EQ(s.attributes[4].code, shared::kAttrRmax);
  // The default pull direction.
  EXPECT_EQ(parseEntries(R"("draft")").attributes[0].params, glm::dvec4(0.0, 0.0, 1.0, 0.0));
}

TEST(AttributeEntries, BadParametersAndLabelsAreRefusedWithTheirLine) {
  EXPECT_EQ(refusal(R"({"name": "draft", "pull": [0, 0, 0]})"),
            "t.scene.json:1: 'pull' must be a direction of finite, nonzero length");
  EXPECT_EQ(refusal(R"({"name": "draft", "pull": [1e308, 1e308, 1e308]})"),
            "t.scene.json:1: 'pull' must be a direction of finite, nonzero length");
  EXPECT_EQ(refusal(R"({"name": "draft", "pull": [0, 1]})"), "t.scene.json:1: 'pull' must be a list of 3 numbers");
  EXPECT_EQ(refusal(R"({"name": "draft", "limit": "steep"})"), "t.scene.json:1: 'limit' must be a number");
  EXPECT_NE(refusal(R"({"name": "K", "pull": [0, 0, 1]})").find("unknown key 'pull'"), std::string::npos);
  EXPECT_EQ(refusal(R"("draft", {"name": "draft", "pull": [1, 0, 0]})"),
            "t.scene.json:1: attribute 'draft' is listed twice (give one of them a 'label')");
  EXPECT_EQ(refusal(R"({"name": "draft", "label": "K"})"),
            "t.scene.json:1: label 'K' is the name of another attribute (choose one of its own)");
  EXPECT_EQ(refusal(R"({"name": "draft", "label": "face"})"), "t.scene.json:1: label 'face' is a reserved record key");
  EXPECT_EQ(refusal(R"({"name": "draft", "label": "2x"})"),
            "t.scene.json:1: label '2x' must be a letter followed by letters, digits, _ - .");
  EXPECT_NE(refusal(R"("draft")", R"(, "layout": {"cells": [["pull"]]})").find("unknown attribute 'pull'"),
            std::string::npos);
}

// The schema's enum of names is the catalogue's (every family a scene can name, in catalogue order), and its
// entry object knows every parameter key.
TEST(AttributeEntries, SchemaMatchesTheCatalogue) {
  std::ifstream in(std::string(AB_SOURCE_DIR) + "/docs/scene.schema.json");
  const nlohmann::json schema = nlohmann::json::parse(in);
  std::vector<std::string> names;
  for (const AttributeRow& r : attributeCatalogue())
    if (r.family != AttributeFamily::Field) names.emplace_back(r.name);
  EXPECT_EQ(schema["$defs"]["attributeName"]["enum"].get<std::vector<std::string>>(), names);
  const nlohmann::json& entry = schema["$defs"]["attribute"]["oneOf"][3]["properties"];
  EXPECT_TRUE(entry.contains("label"));
  for (const AttributeRow& r : attributeCatalogue())
    for (const AttributeParameter& p : r.params()) EXPECT_TRUE(entry.contains(std::string(p.key))) << p.key;
}

TEST(AttributeEntries, WrittenScenesReadBackTheirLabelsAndParameters) {
  const Scene s = parseEntries(R"({"name": "draft", "label": "side", "pull": [1, 2, 3], "limit": -2.5}, "rmax")");
  const Scene back = parseScene(sceneToJson(s, "t.scene.json"), "t.scene.json");
  ASSERT_EQ(back.attributes.size(), 2u);
  EXPECT_EQ(back.attributes[0].name, "side");
  EXPECT_EQ(back.attributes[0].code, shared::kAttrDraft);
  EXPECT_EQ(back.attributes[0].params, glm::dvec4(1.0, 2.0, 3.0, 0.0));
  EXPECT_TRUE(back.attributes[0].limited);
  EXPECT_EQ(back.attributes[0].below, -2.5);
  EXPECT_EQ(back.attributes[1].code, shared::kAttrRmax);
}

// Exact mode: the value in the float data target equals the C++ evaluation at the pixel's read-back (u,v)
// (draft to 1e-4 degrees, the radius to 1e-5 relative), for the GL and the CPU renderer; interpolated
// mode misses the radius by far more on a coarse mesh.
double worstError(Backend backend, Evaluation evaluation, int slot, double scale) {
  Scene scene = parseScene(R"({"surface": "torus.obj",
    "attributes": [{"name": "draft", "pull": [0.3, -0.4, 0.9]}, "rmax"], "layout": {"cells": [["draft"]]},
    "lens": {"size": 1.0}, "camera": {"auto": true, "azimuth": 20, "elevation": 40}, "image": {"legend": false}})",
                           test::examplePath("entries.scene.json"));
  scene.evaluation = evaluation;
  scene.cells = {{slot}};
  const SurfaceModel model = test::sceneModel(scene);
  PrepareOptions coarse;
  coarse.tolerance = 0.25;
  SceneRenderer renderer(scene, model, backend, coarse);
  const RenderResult r = renderer.renderViewport(96, 72, 0.0, true);
  const AttributeSpec& spec = scene.attributes[static_cast<std::size_t>(slot)];
  double worst = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < r.covered.size(); ++k) {
    if (!r.covered[k]) continue;
    const glm::vec4 d = r.data[k];
    EXPECT_EQ(shared::pixelSlot(d), slot);
    const double x = computeAttributes(model.faces[0].surface->evaluate(d.y, d.z)).value(spec.attribute, spec.params);
    if (std::isinf(x)) continue;
    const double e = std::abs(d.x - x) / (scale > 0.0 ? scale : std::abs(x));
    worst = std::isnan(e) ? std::numeric_limits<double>::infinity() : std::max(worst, e);
    ++n;
  }
  EXPECT_GT(n, 1000u);
  return worst;
}

TEST(AttributeEntries, ExactPerPixelOnBothRenderers) {
  for (Backend b : {Backend::Gl, Backend::Cpu}) {
    EXPECT_LT(worstError(b, Evaluation::Exact, 0, 1.0), 1e-4);
    EXPECT_LT(worstError(b, Evaluation::Exact, 1, 0.0), 1e-5);
  }
  EXPECT_GT(worstError(Backend::Gl, Evaluation::Interpolated, 1, 0.0), 1e-3);
}

}  // namespace
}  // namespace ab
