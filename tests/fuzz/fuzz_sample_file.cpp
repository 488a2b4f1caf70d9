// libFuzzer target: the sample CSV reader (io/sample_file.h) on arbitrary text, then every accepted table
// placed on a fixed bicubic patch (closest-point projection for x,y,z tables, domain checks and
// evaluation for face,u,v tables). Only InputError may come out.
#include "base/input_error.h"
#include "io/obj_freeform.h"
#include "io/sample_file.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace {

// examples/bicubic.obj, 5 x 5 control points, u and v in [0,2].
const ab::SurfaceModel& patch() {
  static const ab::SurfaceModel model = [] {
    std::ostringstream obj;
    const double h[5][5] = {{0.0, -0.45, -0.6, -0.45, 0.0},
                            {0.45, 0.0, -0.15, 1.2, 0.45},
                            {0.6, 0.15, 0.0, 0.15, 0.6},
                            {0.45, 0.0, -0.15, 0.0, 0.45},
                            {0.0, -0.45, -0.6, -0.45, 0.0}};
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i) obj << "v " << i - 2 << ' ' << j - 2 << ' ' << h[j][i] << '\n';
    obj << "cstype bspline\ndeg 3 3\nsurf 0 2 0 2";
    for (int k = 1; k <= 25; ++k) obj << ' ' << k;
    obj << "\nparm u 0 0 0 0 1 2 2 2 2\nparm v 0 0 0 0 1 2 2 2 2\nend\n";
    std::istringstream in(obj.str());
    return ab::readObjFreeform(in, "patch.obj");
  }();
  return model;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const ab::SurfaceModel& model = patch();
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    ab::SampleSet samples = ab::readSampleTable(in, "fuzz.csv");
    std::vector<std::string> warnings;
    ab::placeSamples(samples, model, &warnings);
    for (const std::string& column : samples.columns()) (void)ab::sampleData(samples, column);
    (void)ab::sampleData(samples, "no such column");
  } catch (const ab::InputError&) {
  }
  return 0;
}
