// The attrblocks Python module: load() -> Model (probe, closest, tessellate, info), render() and pick().
// Bad input raises attrblocks.InputError (a ValueError) with the one line the CLI prints for it.
#include "base/input_error.h"
#include "base/one_line.h"
#include "python/bindings.h"

#include <exception>

namespace ab::python {

void warnAll(const std::vector<std::string>& lines) {
  for (const std::string& line : lines)
    if (PyErr_WarnEx(PyExc_UserWarning, line.c_str(), 2) != 0) throw py::error_already_set();
}

py::object fromJson(const nlohmann::ordered_json& value) {
  // One parser for what the CLI prints and what Python gets: the record's text through json.loads.
  return py::module_::import("json").attr("loads")(value.dump());
}

}  // namespace ab::python

PYBIND11_MODULE(attrblocks, m) {
  namespace py = pybind11;
  m.doc() =
      "attrblocks: exact attributes of NURBS, subdivision and CAD surfaces (|Su|, |Sv|, |Suv|, |Suu|, |Svv|,\n"
      "|N|, K, H, k1, k2) as numpy arrays, tessellations and Attribute Blocks pictures; docs/python.md.";
  static py::exception<ab::InputError> inputError(m, "InputError", PyExc_ValueError);
  inputError.attr("__doc__") = "Bad input: the message is the CLI's one line 'FILE:LINE: what is wrong'.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ab::InputError& e) {
      inputError(ab::oneLine(e.what()).c_str());
    }
  });
  ab::python::bindModel(m);
  ab::python::bindScene(m);
}
