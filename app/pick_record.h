#pragma once
// What `pick` prints and the viewer's pick panel shows for one pixel: the surface location under it (from
// the Picker: ray hit refined on the exact surface), the exact attributes there (the same record as
// `probe`), and which lens attribute the pixel shows with the value its ramp maps and the colour drawn.
// One code path for both, so they cannot differ.
#include "app/scene_model.h"
#include "render/picking.h"

#include "geometry/model/attributes.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ab {

struct PickRecord {
  int x = 0, y = 0;                // pixel, from the top-left corner of the image
  std::optional<PixelHit> hit;     // none: background or legend panel
  GeometricAttributes attributes;  // exact, at hit->location
  // The scene's non-geometric attributes at hit->location, in scene order (named also for a miss: NaN).
  std::vector<std::pair<std::string, double>> fields;
  std::string attribute;  // name of the lens attribute at the pixel; empty outside the lenses
};

// (x, y) is a pixel of the image whose left `view.width` columns are the viewport (the legend panel, if
// any, lies right of it and hits nothing). `view` and `block` are those of the rendered viewport.
PickRecord pickRecord(const Picker& picker, const PreparedScene& prepared, const SurfaceModel& model,
                      const CameraView& view, const shared::UniformBlock& block, int x, int y);

// What `pick` reports for `pixels` (x, y from the top-left corner) of the width x height picture `render` draws
// of `input`: the camera ray through each pixel centre on the drawn triangles, refined on the exact surface.
// Needs no GL context. Throws InputError naming input.scene.file for a pixel outside the picture and for
// scene/model mismatches.
std::vector<PickRecord> pickPixels(const LoadedScene& input, int width, int height,
                                   const std::vector<std::pair<int, int>>& pixels, Progress* progress = nullptr);

// {"pixel":[x,y],"hit":true, face..k2 and the scene's field keys as in probe, "attribute":name|null,
// "shown":value|null, "color":[r,g,b], "span":[i,j]|null, "refined":bool}, or {"pixel":[x,y],"hit":false}.
nlohmann::ordered_json pickJson(const PickRecord& record);
// CSV: pixel_x,pixel_y,hit, the probe columns (with the scene's field columns), attribute,shown,r,g,b,
// span_i,span_j,refined (a miss leaves the rest empty).
std::string pickCsvHeader(const Scene& scene);
std::string pickCsv(const PickRecord& record);
// The header and one row per record, newline-terminated: what `pick --format csv` prints for those pixels.
std::string pickListCsv(const Scene& scene, const std::vector<PickRecord>& records);

}  // namespace ab
