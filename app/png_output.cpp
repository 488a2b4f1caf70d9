#include "app/png_output.h"

#include "base/input_error.h"
#include "io/atomic_file.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <ostream>

namespace ab {

void checkPngPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return;
  throw InputError(path, 0,
                   (ext.empty() ? std::string("no file extension") : "unknown output type '" + ext + "'") +
                       " (pictures are written as PNG: expected .png)");
}

void writePngFile(const std::string& path, const Image& image) {
  writeStreamAtomically(path, [&](std::ostream& out) {
    auto append = [](void* context, void* data, int size) {
      static_cast<std::ostream*>(context)->write(static_cast<const char*>(data), size);
    };
    if (!stbi_write_png_to_func(append, &out, image.width, image.height, 4, image.rgba.data(), image.width * 4))
      throw InputError(path, 0, "cannot encode the PNG");
  });
}

}  // namespace ab
