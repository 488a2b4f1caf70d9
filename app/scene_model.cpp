#include "app/scene_model.h"

#include "base/input_error.h"
#include "base/progress.h"
#include "render/default_scene.h"
#include "render/scene.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <utility>

namespace ab {

bool isSceneFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".json";
}

SurfaceModel loadSceneSurfaces(const Scene& scene, const LoadOptions& load) {
  SurfaceModel model;
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    const std::string path = surfacePath(scene, i);
    std::error_code missing;  // a symlink loop or special file is left to checkInputFile, with its reason
    if (!std::filesystem::exists(path, missing) && !missing)
      throw InputError(scene.file, 0, "surface file '" + path + "' does not exist");
    SurfaceModel part = loadModel(path, load);
    model.source = model.source.empty() ? part.source : model.source + ";" + part.source;
    // B-rep edges follow their faces (watertight CAD tessellation, continuity across shared edges).
    const int faceOffset = static_cast<int>(model.faces.size()), edgeOffset = static_cast<int>(model.edges.size());
    for (ModelEdge& e : part.edges) {
      for (EdgeUse& u : e.uses) u.face += faceOffset;
      model.edges.push_back(std::move(e));
    }
    for (ModelFace& f : part.faces) {
      for (std::vector<LoopEdge>& loop : f.boundary)
        for (LoopEdge& le : loop) le.edge += edgeOffset;
      model.faces.push_back(std::move(f));
    }
    model.warnings.insert(model.warnings.end(), part.warnings.begin(), part.warnings.end());
  }
  return model;
}

LoadedScene loadSceneOrSurface(const std::string& path, const LoadOptions& load) {
  if (isSceneFile(path)) return loadParsedScene(loadScene(path), load);
  LoadedScene out;
  out.scene = defaultScene(path);
  out.model = loadSceneSurfaces(out.scene, load);
  const ProgressPhase framing(load.progress, "framing the default view", 0);  // it samples every face
  out.scene = defaultScene(path, out.model);
  return out;
}

LoadedScene loadParsedScene(Scene scene, const LoadOptions& load) {
  LoadedScene out;
  out.scene = std::move(scene);
  out.model = loadSceneSurfaces(out.scene, load);
  out.fields = loadSceneFields(out.scene, out.model, load, out.model.warnings);
  return out;
}

PrepareOptions LoadedScene::prepareOptions() const {
  PrepareOptions options;
  options.fields = fieldPointers(fields);
  return options;
}

SceneModel loadSceneModel(const std::string& scenePath, const LoadOptions& load) {
  const Scene scene = loadScene(scenePath);
  SceneModel out;
  out.model = loadSceneSurfaces(scene, load);
  out.fields = loadSceneFields(scene, out.model, load, out.model.warnings);
  for (const AttributeSpec& a : scene.attributes) {
    if (a.highlight != Highlight::None || a.line != LineAttribute::None) {
      // Drawn per pixel from the view (highlights) or along knot lines and edges (continuity): no vertex values,
      // so no column (it used to come out as its stand-in, a copy of n named "n").
      out.model.warnings.push_back(
          "warning: " + scenePath + ": '" + a.name + "' " +
          (a.highlight != Highlight::None
               ? "is a highlight, drawn per pixel from the view"
               : "is drawn along knot lines and shared edges (`attrblocks continuity` lists it)") +
          ": no vertex values, so no column");
      continue;
    }
    if (a.field < 0 && !isLabelledEntry(a) &&
        std::find(out.attributes.begin(), out.attributes.end(), a.attribute) == out.attributes.end())
      out.attributes.push_back(a.attribute);
  }
  // The other surface entries (past the record's attributes, or labelled) go out as fields, under their labels.
  for (SceneField& f : labelledEntryFields(scene, out.model)) out.fields.push_back(std::move(f));
  out.tolerance = scene.tolerance;
  out.maxTriangles = scene.maxTriangles;
  return out;
}

}  // namespace ab
