// attrblocks.load() and Model: probe, closest, tessellate and info over one loaded SurfaceModel, each
// the code path of the CLI command it mirrors (probe, probe --point, export, info).
#include "app/attribute_records.h"
#include "app/cli_values.h"
#include "app/model_info.h"
#include "base/input_error.h"
#include "geometry/analysis/closest_point.h"
#include "geometry/brep/trim_region.h"
#include "geometry/tessellation/tessellation.h"
#include "io/model_loader.h"
#include "python/bindings.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>

namespace ab::python {
namespace {

// A loaded surface file. The closest-point finders (one per face restriction) are built on first use
// and kept: they hold a tessellation and a BVH of the model.
class Model {
 public:
  Model(std::string file, SurfaceModel model) : file_(std::move(file)), model_(std::move(model)) {}
  const std::string& file() const { return file_; }
  const SurfaceModel& model() const { return model_; }

  const ClosestPointFinder& finder(int onlyFace) {
    std::lock_guard lock(mutex_);
    std::unique_ptr<ClosestPointFinder>& f = finders_[onlyFace];
    if (!f) f = std::make_unique<ClosestPointFinder>(model_, onlyFace);
    return *f;
  }

 private:
  std::string file_;
  SurfaceModel model_;
  std::mutex mutex_;
  std::map<int, std::unique_ptr<ClosestPointFinder>> finders_;
};

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Ints = py::array_t<long long, py::array::c_style | py::array::forcecast>;

// The probe record's arrays for n queries, written in place (the GIL released) and returned as a dict.
struct ProbeArrays {
  explicit ProbeArrays(py::ssize_t n) : point({n, py::ssize_t{3}}), normal({n, py::ssize_t{3}}), inside(n) {
    for (std::size_t i = 0; i < kAllAttributes.size(); ++i) values.emplace_back(n);
    for (auto& a : values) valuePtr.push_back(a.mutable_data());
    pointPtr = point.mutable_data();
    normalPtr = normal.mutable_data();
    insidePtr = inside.mutable_data();
  }
  void set(py::ssize_t i, const GeometricAttributes& a, bool in) {
    for (int c = 0; c < 3; ++c) pointPtr[3 * i + c] = a.point[c], normalPtr[3 * i + c] = a.normal[c];
    for (std::size_t k = 0; k < kAllAttributes.size(); ++k) valuePtr[k][i] = a.value(kAllAttributes[k]);
    insidePtr[i] = in;
  }
  py::dict dict() const {
    py::dict d;
    d["point"] = point;
    d["normal"] = normal;
    for (std::size_t k = 0; k < kAllAttributes.size(); ++k)
      d[py::str(std::string(attributeName(kAllAttributes[k])))] = values[k];
    d["inside"] = inside;
    return d;
  }

  py::array_t<double> point, normal;
  std::vector<py::array_t<double>> values;
  py::array_t<bool> inside;
  double *pointPtr, *normalPtr;
  std::vector<double*> valuePtr;
  bool* insidePtr;
};

void checkShape(const py::array& a, std::vector<py::ssize_t> shape, const char* what) {
  bool ok = a.ndim() == static_cast<py::ssize_t>(shape.size());
  for (std::size_t i = 0; ok && i < shape.size(); ++i) ok = shape[i] < 0 || a.shape(i) == shape[i];
  if (!ok) throw py::value_error(std::string(what) + " has the wrong shape");
}

py::dict probe(Model& m, const Ints& face, const Doubles& uv) {
  checkShape(uv, {-1, 2}, "uv: expected an (N, 2) array; it");
  const py::ssize_t n = uv.shape(0);
  if (face.ndim() != 0) checkShape(face, {n}, "face: expected an int or an (N,) array beside uv (N, 2); it");
  std::vector<SurfaceLocation> locs(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i)
    locs[i] = {static_cast<int>(face.data()[face.ndim() == 0 ? 0 : i]), uv.data()[2 * i], uv.data()[2 * i + 1]};
  ProbeArrays out(n);
  {
    py::gil_scoped_release release;
    // Every query is checked before any is evaluated, as `probe` does.
    std::vector<char> inside(locs.size());
    for (std::size_t i = 0; i < locs.size(); ++i)
      inside[i] = insideTrimmedRegion(checkedFace(m.model(), locs[i], m.file()), locs[i].u, locs[i].v);
    for (std::size_t i = 0; i < locs.size(); ++i)
      out.set(static_cast<py::ssize_t>(i), evaluateAttributes(m.model(), locs[i]), inside[i] != 0);
  }
  return out.dict();
}

py::dict closest(Model& m, const Doubles& points, std::optional<int> face) {
  checkShape(points, {-1, 3}, "points: expected an (N, 3) array; it");
  const py::ssize_t n = points.shape(0);
  ProbeArrays out(n);
  py::array_t<int> faces(n);
  py::array_t<double> uv({n, py::ssize_t{2}}), distance(n);
  int* facePtr = faces.mutable_data();
  double *uvPtr = uv.mutable_data(), *distancePtr = distance.mutable_data();
  const double* x = points.data();
  {
    py::gil_scoped_release release;
    if (face) checkFaceIndex(m.model(), *face, m.file());
    const ClosestPointFinder& finder =
        inputErrorsAt(m.file(), 0, [&]() -> const ClosestPointFinder& { return m.finder(face ? *face : -1); });
    std::vector<ClosestPoint> found;
    for (py::ssize_t i = 0; i < n; ++i) {
      std::optional<ClosestPoint> c = finder.find({x[3 * i], x[3 * i + 1], x[3 * i + 2]});
      if (!c) throw InputError(m.file(), 0, "no face to project --point onto");
      found.push_back(*c);
    }
    for (py::ssize_t i = 0; i < n; ++i) {
      const ClosestPoint& c = found[static_cast<std::size_t>(i)];
      out.set(i, evaluateAttributes(m.model(), c.location), true);
      facePtr[i] = c.location.face;
      uvPtr[2 * i] = c.location.u;
      uvPtr[2 * i + 1] = c.location.v;
      distancePtr[i] = c.distance;
    }
  }
  py::dict d = out.dict();
  d["face"] = faces;
  d["uv"] = uv;
  d["distance"] = distance;
  return d;
}

// The options `export` takes, checked as it checks them (0 and None: the defaults).
TessellationOptions tessellationOptions(double tolerance, std::optional<long long> maxTriangles, double maxEdge,
                                        int threads) {
  TessellationOptions t;
  if (!(tolerance >= 0 && std::isfinite(tolerance)))
    throw InputError("", 0, "tolerance must be a positive number (0: the default)");
  if (!(maxEdge >= 0 && std::isfinite(maxEdge)))
    throw InputError("", 0, "max_edge must be a non-negative number (0: no limit)");
  if (maxTriangles && *maxTriangles < 2) throw InputError("", 0, "max_triangles must be at least 2");
  if (threads < 0) throw InputError("", 0, "threads must be >= 0 (0: all cores)");
  t.chordalTolerance = tolerance;
  t.maxEdgeLength = maxEdge;
  if (maxTriangles) t.maxTriangles = static_cast<std::size_t>(*maxTriangles);
  t.threads = threads;
  return t;
}

std::vector<Attribute> attributeList(const std::optional<std::vector<std::string>>& names) {
  if (!names) return {kAllAttributes.begin(), kAllAttributes.end()};
  if (names->empty()) return {};
  std::string text;
  for (const std::string& n : *names) text += (text.empty() ? "" : ",") + n;
  return parseAttributeList(text, {}).geometric;
}

// The mesh `export` writes, its arrays viewing the Tessellation's (uv is the one array put together).
py::dict tessellate(Model& m, double tolerance, const std::optional<std::vector<std::string>>& attributes,
                    std::optional<long long> maxTriangles, double maxEdge, int threads) {
  const TessellationOptions options = tessellationOptions(tolerance, maxTriangles, maxEdge, threads);
  const std::vector<Attribute> list = attributeList(attributes);
  std::shared_ptr<const Tessellation> t;
  {
    py::gil_scoped_release release;
    try {
      t = std::make_shared<const Tessellation>(m.model(), list, options);
    } catch (const GeometryError& e) {
      throw InputError(m.file(), 0, tessellationRefusal(e, maxTriangles ? "max_triangles: " : "tessellation: "));
    }
  }
  const auto v = static_cast<py::ssize_t>(t->vertexCount()), n = static_cast<py::ssize_t>(t->triangleCount());
  py::dict d;
  d["vertices"] = viewArray(t, &t->positions().data()->x, {v, 3});
  d["triangles"] = viewArray(t, t->triangles().data(), {n, 3});
  d["normal"] = viewArray(t, &t->normals().data()->x, {v, 3});
  d["face"] = viewArray(t, t->faceIds().data(), {v});
  py::array_t<double> uv({v, py::ssize_t{2}});
  double* uvPtr = uv.mutable_data();
  for (py::ssize_t i = 0; i < v; ++i) uvPtr[2 * i] = t->u()[i], uvPtr[2 * i + 1] = t->v()[i];
  d["uv"] = uv;
  for (std::size_t i = 0; i < t->attributes().size(); ++i)
    d[py::str(std::string(attributeName(t->attributes()[i])))] = viewArray(t, t->attributeValues(i).data(), {v});
  return d;
}

std::shared_ptr<Model> load(const std::filesystem::path& path, const std::optional<std::string>& scheme) {
  const std::string file = path.string();
  LoadOptions options;
  options.scheme = parseScheme(scheme.value_or(""));
  std::optional<SurfaceModel> model;
  {
    py::gil_scoped_release release;
    model.emplace(loadModel(file, options));
  }
  warnAll(model->warnings);
  return std::make_shared<Model>(file, std::move(*model));
}

}  // namespace

void bindModel(py::module_& m) {
  py::class_<Model, std::shared_ptr<Model>>(m, "Model", "A loaded surface file (attrblocks.load).")
      .def_property_readonly(
          "faces", [](const Model& self) { return self.model().faces.size(); }, "Number of faces.")
      .def_property_readonly("file", &Model::file, "The file it was loaded from.")
      .def(
          "info", [](const Model& self, bool knots) { return fromJson(modelInfo(self.file(), self.model(), knots)); },
          py::arg("knots") = true, "What `attrblocks info` prints, as a dict.")
      .def("probe", &probe, py::arg("face"), py::arg("uv"),
           "Exact attributes at (face, u, v): face (N,) ints (or one int), uv (N, 2); a dict of arrays as `probe`.")
      .def("closest", &closest, py::arg("points"), py::arg("face") = py::none(),
           "Closest points of the trimmed faces (or of one face) to points (N, 3): `probe --point`.")
      .def("tessellate", &tessellate, py::arg("tolerance") = 0.0, py::arg("attributes") = py::none(),
           py::arg("max_triangles") = py::none(), py::arg("max_edge") = 0.0, py::arg("threads") = 0,
           "The mesh `export` writes: vertices, triangles, normal, face, uv and one array per attribute.")
      .def("__repr__", [](const Model& self) {
        return "<attrblocks.Model '" + self.file() + "', " + std::to_string(self.model().faces.size()) + " faces>";
      });
  m.def("load", &load, py::arg("path"), py::arg("scheme") = py::none(),
        "Reads a surface file (OBJ free-form or control mesh, OFF, PLY, STL, IGES, STEP) into a Model.");
}

}  // namespace ab::python
