// libFuzzer target: the polygon-mesh path of loadModel (our header checks, OpenMesh, OpenSubdiv) on
// arbitrary bytes. The first byte picks the format (OBJ, OFF, PLY, STL); the rest is the file.
#include "base/input_error.h"
#include "io/model_loader.h"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* kExt[] = {".obj", ".off", ".ply", ".stl"};
  const std::string path =
      (std::filesystem::temp_directory_path() / ("ab_fuzz_mesh_" + std::to_string(::getpid()) + kExt[data[0] % 4]))
          .string();
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), static_cast<long>(size - 1));
  try {
    const ab::SurfaceModel model = ab::loadModel(path);
    for (const ab::ModelFace& f : model.faces) (void)f.surface->evaluate(0.5, 0.5);
  } catch (const ab::InputError&) {
  }
  std::filesystem::remove(path);
  return 0;
}
