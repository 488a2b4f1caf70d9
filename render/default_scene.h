#pragma once
// The scene shown for a bare surface file (`pick SURFACE`, `view SURFACE`): every face, the paper's 2 x 2
// block of Gaussian and mean curvature (diverging ramps about 0) over |Su| and |Sv| (sequential ramps),
// automatic ranges, the automatic camera and the scene defaults for everything else.
#include "render/scene.h"

#include <string>

namespace ab {

// `surfaceFile` is read by the caller; the scene names it (surfacePath(scene, 0) gives it back) and uses
// it as its file name in messages.
Scene defaultScene(const std::string& surfaceFile);

}  // namespace ab
