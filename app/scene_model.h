#pragma once
// A scene file as the non-rendering commands need it: the surfaces it names, read into one model (faces in
// file order), and the attributes and tessellation settings it asks for.
#include "app/scene_fields.h"
#include "geometry/model/attributes.h"
#include "geometry/model/surface_model.h"
#include "io/model_loader.h"
#include "render/prepared_scene.h"
#include "render/scene.h"

#include <string>
#include <vector>

namespace ab {

struct SceneModel {
  SurfaceModel model;
  std::vector<Attribute> attributes;  // the geometric ones in scene order, each once
  std::vector<SceneField> fields;     // the non-geometric ones (app/scene_fields.h), in scene order
  double tolerance = 0.0;             // 0: default
  int maxTriangles = 0;               // 0: default
};

// True for scene files (.json, any case).
bool isSceneFile(const std::string& path);

// Throws InputError for a bad scene or a missing or bad surface file.
SceneModel loadSceneModel(const std::string& scenePath, const LoadOptions& load = {});

// The surfaces a scene names, read into one model (faces in file order). Throws InputError.
SurfaceModel loadSceneSurfaces(const Scene& scene, const LoadOptions& load = {});

// What `render`, `pick` and `view` show: a scene file with its model and fields, or a bare surface file
// with defaultScene(). Warnings about the fields' samples are added to the model's warnings.
struct LoadedScene {
  Scene scene;
  SurfaceModel model;
  std::vector<SceneField> fields;  // one per scene.fields entry

  // PrepareOptions with the fields (prepareScene needs them for the non-geometric lens slots).
  PrepareOptions prepareOptions() const;
};
LoadedScene loadSceneOrSurface(const std::string& path, const LoadOptions& load = {});
// The same for a scene already parsed (parseScene: e.g. the Python module's scene dicts).
LoadedScene loadParsedScene(Scene scene, const LoadOptions& load = {});

}  // namespace ab
