#pragma once
// Scene JSON from a Scene: the inverse of parseScene (docs/scene-format.md), so the viewer can save the
// view it shows and `render` draws it again. Every setting is written, defaults included, so a saved scene
// does not change meaning when defaults do.
#include "render/scene.h"

#include <string>

namespace ab {

// The scene as JSON text for the file `targetFile`: surface paths are rewritten relative to that file's
// folder (they are stored relative to scene.file's folder).
std::string sceneToJson(const Scene& scene, const std::string& targetFile);

}  // namespace ab
