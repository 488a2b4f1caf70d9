#include "io/model_loader.h"

#include "io/input_error.h"
#include "io/obj_freeform.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace ab {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

SurfaceModel loadModel(const std::string& path, const LoadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, 0, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, "is a directory, not a surface file");
  const std::string ext = lowerExtension(path);
  (void)options;
  if (ext == ".obj") {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open for reading");
    if (objHasFreeformSurfaces(in)) {
      in.clear();
      in.seekg(0);
      SurfaceModel model = readObjFreeform(in, path);
      model.source = path;
      return model;
    }
  }
  throw InputError(path, 0, "unsupported file type '" + ext + "' (expected .obj, .off, .ply, .stl, .igs, .iges, .stp, .step)");
}

}  // namespace ab
