// attrblocks.render() and attrblocks.pick(): a scene file (or a surface file, for the default scene) or a
// scene dict in the scene format, drawn or picked as `render` and `pick` do it.
#include "app/cli_values.h"
#include "app/pick_record.h"
#include "app/scene_model.h"
#include "base/format.h"
#include "base/input_error.h"
#include "python/bindings.h"
#include "render/scene.h"
#include "render/scene_renderer.h"

#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <utility>

namespace ab::python {
namespace {

// The scene argument: a path (str or os.PathLike), or a dict that is a scene file's content; its relative
// paths are relative to the working directory and its errors name "<dict>" and the line of json.dumps(indent=2).
LoadedScene loadSceneArgument(const py::object& scene, const std::optional<std::string>& scheme) {
  LoadOptions options;
  options.scheme = parseScheme(scheme.value_or(""));
  std::optional<LoadedScene> loaded;
  if (py::isinstance<py::dict>(scene)) {
    const std::string text =
        py::module_::import("json").attr("dumps")(scene, py::arg("indent") = 2).cast<std::string>();
    py::gil_scoped_release release;
    loaded.emplace(loadParsedScene(parseScene(text, "<dict>"), options));
  } else {
    const std::string path = py::module_::import("os").attr("fspath")(scene).cast<std::string>();
    py::gil_scoped_release release;
    loaded.emplace(loadSceneOrSurface(path, options));
  }
  warnAll(loaded->model.warnings);
  return std::move(*loaded);
}

// The picture size: the scene's unless given, in the CLI's range.
std::pair<int, int> pictureSize(const Scene& scene, std::optional<int> width, std::optional<int> height) {
  for (const auto& [value, name] : {std::pair{width, "width"}, std::pair{height, "height"}})
    if (value && (*value < 16 || *value > 16384))
      throw InputError(scene.file, 0, std::string(name) + " " + std::to_string(*value) + " not in [16, 16384]");
  return {width.value_or(scene.width), height.value_or(scene.height)};
}

py::array render(const py::object& sceneArgument, std::optional<int> width, std::optional<int> height,
                 const std::string& backendName, const std::optional<std::string>& scheme) {
  if (backendName != "gl" && backendName != "cpu") throw py::value_error("backend must be 'gl' or 'cpu'");
  const Backend backend = backendName == "cpu" ? Backend::Cpu : Backend::Gl;
  const LoadedScene loaded = loadSceneArgument(sceneArgument, scheme);
  const auto [w, h] = pictureSize(loaded.scene, width, height);
  auto image = std::make_shared<Image>();
  double lens = 0.0;
  {
    py::gil_scoped_release release;
    SceneRenderer renderer(loaded.scene, loaded.model, backend, loaded.prepareOptions(), glContextOptions());
    lens = renderer.lensPixels(w, h);
    *image = renderer.render(w, h);
  }
  if (lens < 1.0)
    warnAll({"lenses are about " + formatNumber(std::round(lens * 100) / 100) + " px wide in a " + std::to_string(w) +
             " x " + std::to_string(h) + " picture (below a pixel: blank or moire)"});
  return viewArray(image, image->rgba.data(), {image->height, image->width, 4});
}

py::list pick(const py::object& sceneArgument, const py::object& pixelArgument, std::optional<int> width,
              std::optional<int> height, const std::optional<std::string>& scheme) {
  const auto pixels = pixelArgument.cast<std::vector<std::pair<int, int>>>();
  const LoadedScene loaded = loadSceneArgument(sceneArgument, scheme);
  const auto [w, h] = pictureSize(loaded.scene, width, height);
  std::vector<PickRecord> records;
  {
    py::gil_scoped_release release;
    records = pickPixels(loaded, w, h, pixels);
  }
  py::list out;
  for (const PickRecord& r : records) out.append(fromJson(pickJson(r)));
  return out;
}

}  // namespace

void bindScene(py::module_& m) {
  m.def("render", &render, py::arg("scene"), py::arg("width") = py::none(), py::arg("height") = py::none(),
        py::arg("backend") = "gl", py::arg("scheme") = py::none(),
        "The picture `render` writes, as an (H, W, 4) uint8 array (rows from the top). scene: a scene file,\n"
        "a surface file (the default scene) or a dict in the scene format.");
  m.def("pick", &pick, py::arg("scene"), py::arg("pixels"), py::arg("width") = py::none(),
        py::arg("height") = py::none(), py::arg("scheme") = py::none(),
        "The records `pick` prints for pixels [(x, y), ...] of that picture, as a list of dicts.");
}

}  // namespace ab::python
