#pragma once
// Private to python/: the pieces the module's source files share. The module is a thin layer over the
// libraries the executable uses (app/, render/, io/, geometry/): it converts numpy arrays and Python values
// to their types, releases the GIL while they work, and hands results back as numpy arrays, viewing the
// C++ buffers where it can instead of copying them.
#include "geometry/model/surface_model.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace ab::python {

namespace py = pybind11;

// The model's warnings (skipped CAD faces, far samples) as Python UserWarnings: the lines the CLI prints
// on stderr when a command succeeds.
void warnAll(const std::vector<std::string>& lines);

// A Python object of the JSON value (what json.loads gives for the text the CLI prints: NaN is None).
py::object fromJson(const nlohmann::ordered_json& value);

// A numpy array over `data`, kept alive by `owner` (no copy).
template <class T>
py::array viewArray(std::shared_ptr<const void> owner, const T* data, std::vector<py::ssize_t> shape) {
  auto* keep = new std::shared_ptr<const void>(std::move(owner));
  py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
  return py::array_t<T>(std::move(shape), data, base);
}

void bindModel(py::module_& m);
void bindScene(py::module_& m);

}  // namespace ab::python
