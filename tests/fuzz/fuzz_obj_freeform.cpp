// libFuzzer target: the OBJ free-form reader on arbitrary bytes, then every face it accepts evaluated
// with all attributes at its domain corners and centre. Only InputError may come out of the reader.
#include "base/input_error.h"
#include "geometry/model/attributes.h"
#include "io/obj_freeform.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const ab::SurfaceModel model = ab::readObjFreeform(in, "fuzz.obj");
    double sink = 0.0;
    for (const ab::ModelFace& f : model.faces) {
      const ab::ParamDomain& d = f.domain;
      for (double s : {0.0, 0.5, 1.0})
        for (double t : {0.0, 0.5, 1.0}) {
          const ab::GeometricAttributes a =
              ab::computeAttributes(f.surface->evaluate(d.u0 + s * (d.u1 - d.u0), d.v0 + t * (d.v1 - d.v0)));
          sink += a.K + a.H;
        }
    }
    volatile double keep = sink;
    (void)keep;
  } catch (const ab::InputError&) {
  }
  return 0;
}
