#pragma once
// The scene shown for a bare surface file (`render SURFACE`, `pick SURFACE`, `view SURFACE`): every face, a
// 2 x 2 block of attributes chosen per kind of model, automatic ranges, the automatic camera and the scene
// defaults for everything else.
//  - NURBS and CAD faces: Gaussian and mean curvature over |Su| and |Sv|.
//  - Control meshes (subdivision faces): K, H, k1, k2; |Su| and |Sv| depend on each face's own local (s,t)
//    there and would make a patchwork of unrelated values.
// All curvatures use one diverging ramp (BuRd: blue negative, red positive, white zero), so one picture
// has one orientation and zero never reads as the grey of the shaded background.
// The automatic camera zooms in (up to 4x) until the bounding box, not just its sphere, fills the view.
// Lens cells are sized from the faces as that camera shows them: square on the typical face and no
// smaller than a few pixels on screen.
#include "render/scene.h"

#include "geometry/model/surface_model.h"

#include <cstddef>
#include <string>

namespace ab {

// `surfaceFile` is read by the caller; the scene names it (surfacePath(scene, 0) gives it back) and uses
// it as its file name in messages. Models of many faces (control meshes, CAD parts), and models whose faces
// differ in size (2x) or aspect (2x) on the surface, get pixel-space tiling: one block count for all faces
// would shrink the lenses below a pixel on small faces and make slivers on long thin ones.
Scene defaultScene(const std::string& surfaceFile, const SurfaceModel& model);

// The same without a model (before it is loaded): NURBS attributes, default tiling for `faceCount` faces.
Scene defaultScene(const std::string& surfaceFile, std::size_t faceCount = 1);

// Above this many faces the default scene tiles in pixel space.
inline constexpr std::size_t kDefaultSceneMaxParameterTiledFaces = 16;
// Lens cell sizes (px) of the default scene's pixel tiling.
inline constexpr double kPixelCellMin = 12.0, kPixelCellMax = 32.0;

}  // namespace ab
