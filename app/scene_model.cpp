#include "app/scene_model.h"

#include "io/input_error.h"
#include "render/scene.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace ab {

bool isSceneFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".json";
}

SceneModel loadSceneModel(const std::string& scenePath, const LoadOptions& load) {
  Scene scene;
  try {
    scene = loadScene(scenePath);
  } catch (const SceneError& e) {
    throw InputError(e.file(), e.line(), e.message());
  }
  SceneModel out;
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    const std::string path = surfacePath(scene, i);
    if (!std::filesystem::exists(path)) throw InputError(scenePath, 0, "surface file '" + path + "' does not exist");
    SurfaceModel part = loadModel(path, load);
    out.model.source = out.model.source.empty() ? part.source : out.model.source + ";" + part.source;
    for (ModelFace& f : part.faces) out.model.faces.push_back(std::move(f));
  }
  for (const AttributeSpec& a : scene.attributes)
    if (std::find(out.attributes.begin(), out.attributes.end(), a.attribute) == out.attributes.end())
      out.attributes.push_back(a.attribute);
  out.tolerance = scene.tolerance;
  out.maxTriangles = scene.maxTriangles;
  return out;
}

}  // namespace ab
