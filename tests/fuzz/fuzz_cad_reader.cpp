// libFuzzer target: STEP and IGES through the isolated reader (readCadFile: OpenCASCADE in a child
// process, the model handed back through cad_model_codec). OpenCASCADE's own crashes end in the child
// and come back as InputError; what is fuzzed is that containment and everything on our side of it. The
// first byte picks the format. Limits are small so that the campaign runs many inputs.
#include "base/input_error.h"
#include "io/cad_reader.h"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("ab_fuzz_cad_" + std::to_string(::getpid()) + (data[0] % 2 ? ".igs" : ".step")))
                               .string();
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), static_cast<long>(size - 1));
  try {
    const ab::SurfaceModel model = ab::readCadFile(path, {std::uint64_t{1} << 30, 10.0});
    for (const ab::ModelFace& f : model.faces) (void)f.surface->evaluate(f.domain.u0, f.domain.v0);
  } catch (const ab::InputError&) {
  }
  std::filesystem::remove(path);
  return 0;
}
