#pragma once
// The scene shown for a bare surface file (`pick SURFACE`, `view SURFACE`): every face, the paper's 2 x 2
// block of Gaussian and mean curvature (diverging ramps about 0) over |Su| and |Sv| (sequential ramps),
// automatic ranges, the automatic camera and the scene defaults for everything else.
#include "render/scene.h"

#include <cstddef>
#include <string>

namespace ab {

// `surfaceFile` is read by the caller; the scene names it (surfacePath(scene, 0) gives it back) and uses
// it as its file name in messages. Models of many faces (control meshes, CAD parts) get pixel-space
// tiling: a block per face would shrink the lenses below a pixel on small faces.
Scene defaultScene(const std::string& surfaceFile, std::size_t faceCount = 1);

// Above this many faces the default scene tiles in pixel space.
inline constexpr std::size_t kDefaultSceneMaxParameterTiledFaces = 16;

}  // namespace ab
