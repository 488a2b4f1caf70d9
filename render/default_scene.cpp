#include "render/default_scene.h"

#include <filesystem>

namespace ab {

Scene defaultScene(const std::string& surfaceFile, std::size_t faceCount) {
  Scene s;
  // surfacePath() resolves surfaces against the folder of `file`, so the file name alone comes back as
  // the path the caller gave.
  s.file = surfaceFile;
  s.surfaces = {std::filesystem::path(surfaceFile).filename().string()};
  auto attribute = [](Attribute a, const char* ramp, bool diverging) {
    AttributeSpec spec;
    spec.name = std::string(attributeName(a));
    spec.attribute = a;
    spec.ramp = ramp;
    spec.diverging = diverging;
    return spec;
  };
  s.attributes = {attribute(Attribute::K, "coolwarm", true), attribute(Attribute::H, "RdBu", true),
                  attribute(Attribute::Su, "viridis", false), attribute(Attribute::Sv, "magma", false)};
  s.cells = {{0, 1}, {2, 3}};
  if (faceCount > kDefaultSceneMaxParameterTiledFaces) {
    s.space = TilingSpace::Pixel;
    s.blocks = {96.0, 96.0};  // 48 px lens cells
  }
  return s;
}

}  // namespace ab
