#include "app/pick_record.h"

#include "app/attribute_records.h"
#include "app/scene_fields.h"
#include "base/format.h"
#include "base/input_error.h"
#include "base/progress.h"
#include "render/legend.h"
#include "render/prepared_scene.h"

#include <algorithm>
#include <cmath>

namespace ab {

PickRecord pickRecord(const Picker& picker, const PreparedScene& prepared, const SurfaceModel& model,
                      const CameraView& view, const shared::UniformBlock& block, int x, int y) {
  PickRecord r;
  r.x = x;
  r.y = y;
  for (const FieldSpec& f : prepared.scene.fields) r.fields.emplace_back(f.name, std::nan(""));
  if (x >= view.width || y >= view.height) return r;
  r.hit = picker.pick(view, block, x, y);
  if (!r.hit) {
    for (const AttributeSpec& a : prepared.scene.attributes)
      if (isLabelledEntry(a)) r.fields.emplace_back(a.name, std::nan(""));
    return r;
  }
  r.attributes = evaluateAttributes(model, r.hit->location);
  for (std::size_t i = 0; i < prepared.fields.size(); ++i)
    r.fields[i].second = prepared.fields[i]->evaluate(r.hit->location, r.attributes.point);
  for (const AttributeSpec& a : prepared.scene.attributes)
    if (isLabelledEntry(a)) r.fields.emplace_back(a.name, r.attributes.value(a.attribute, a.params));
  if (r.hit->slot >= 0) r.attribute = prepared.scene.attributes.at(static_cast<std::size_t>(r.hit->slot)).name;
  return r;
}

std::vector<PickRecord> pickPixels(const LoadedScene& input, int width, int height,
                                   const std::vector<std::pair<int, int>>& pixels, Progress* progress) {
  const Scene& scene = input.scene;
  for (const auto& [x, y] : pixels)
    if (x < 0 || y < 0 || x >= width || y >= height)
      throw InputError(scene.file, 0,
                       "--pixel " + std::to_string(x) + "," + std::to_string(y) + " is not a pixel of the " +
                           std::to_string(width) + " x " + std::to_string(height) +
                           " image (0 <= X < width, 0 <= Y < height)");
  // No renderer and no GL context: the picker intersects the triangles the renderers draw and shades the
  // pixel with their shared code. Of a render's preparation only what these pixels need: the tessellation,
  // the ranges (the ramps' colours; also where nothing is hit, so that a scene `render` refuses is refused
  // here too) and the exact data of the faces their rays pass. The preparation throws InputError for
  // scene/model mismatches.
  const ProgressPhase picking(progress, "picking", 0);
  PrepareOptions options = input.prepareOptions();
  options.progress = progress;
  ScenePreparation preparation(scene, input.model, options);
  const PreparedScene& prepared = preparation.prepared();
  const Picker picker(prepared, input.model);
  // The viewport of `render`'s picture: the legend panel takes the right part (SceneRenderer::render).
  const int viewportWidth = std::max(width - legendPanelWidth(scene, width), 16);
  const CameraView view = renderCameraView(prepared, viewportWidth, height);
  const std::vector<int> faces = picker.facesUnder(view, pixels);
  preparation.encodeFaces(&faces);
  preparation.resolveRanges();
  const shared::UniformBlock block = makeUniformBlock(prepared, viewportWidth, height, 0.0);
  std::vector<PickRecord> records;
  for (const auto& [x, y] : pixels) records.push_back(pickRecord(picker, prepared, input.model, view, block, x, y));
  return records;
}

nlohmann::ordered_json pickJson(const PickRecord& r) {
  nlohmann::ordered_json j;
  j["pixel"] = {r.x, r.y};
  j["hit"] = r.hit.has_value();
  if (!r.hit) return j;
  addAttributeRecord(j, r.hit->location, r.attributes);
  for (const auto& [name, value] : r.fields) j[name] = value;  // NaN is written as null
  j["attribute"] = r.attribute.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.attribute);
  j["shown"] = r.hit->shown ? nlohmann::ordered_json(*r.hit->shown) : nlohmann::ordered_json(nullptr);
  j["color"] = r.hit->color;
  j["span"] = r.hit->span ? nlohmann::ordered_json(*r.hit->span) : nlohmann::ordered_json(nullptr);
  j["refined"] = r.hit->refined;
  return j;
}

namespace {

std::string csvHeader(const std::vector<std::pair<std::string, double>>& fields) {
  std::string s = "pixel_x,pixel_y,hit," + attributeCsvHeader();
  for (const auto& f : fields) s += "," + f.first;
  return s + ",attribute,shown,r,g,b,span_i,span_j,refined";
}

}  // namespace

std::string pickCsvHeader(const Scene& scene) {
  std::vector<std::pair<std::string, double>> fields;
  for (const FieldSpec& f : scene.fields) fields.emplace_back(f.name, 0.0);
  for (const AttributeSpec& a : scene.attributes)
    if (isLabelledEntry(a)) fields.emplace_back(a.name, 0.0);
  return csvHeader(fields);
}

std::string pickCsv(const PickRecord& r) {
  std::string s = std::to_string(r.x) + "," + std::to_string(r.y) + "," + (r.hit ? "true" : "false");
  if (!r.hit) {
    const std::string header = csvHeader(r.fields);
    return s + std::string(static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) - 2, ',');
  }
  const PixelHit& h = *r.hit;
  s += "," + attributeCsvFields(h.location, r.attributes);
  for (const auto& f : r.fields) s += "," + formatNumber(f.second);
  s += "," + r.attribute + "," + (h.shown ? formatNumber(*h.shown) : "");
  for (int c : h.color) s += "," + std::to_string(c);
  s += h.span ? "," + std::to_string((*h.span)[0]) + "," + std::to_string((*h.span)[1]) : std::string(",,");
  return s + "," + (h.refined ? "true" : "false");
}

std::string pickListCsv(const Scene& scene, const std::vector<PickRecord>& records) {
  std::string out = pickCsvHeader(scene) + "\n";
  for (const PickRecord& r : records) out += pickCsv(r) + "\n";
  return out;
}

}  // namespace ab
