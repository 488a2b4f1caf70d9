// `attrblocks info`: what a surface file holds: faces, degrees, control point counts, knot vectors,
// domains (or mesh counts and scheme), the model's bounding box and unit.
#include "app/cli_values.h"
#include "app/commands.h"
#include "geometry/nurbs/nurbs_surface.h"
#include "io/model_loader.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <limits>
#include <memory>

namespace ab {
namespace {

struct InfoOptions {
  std::string file;
  std::string scheme;
  bool knots = true;
};

std::string listNumbers(const std::vector<double>& xs) {
  std::string s;
  for (size_t i = 0; i < xs.size(); ++i) s += (i ? " " : "") + formatNumber(xs[i]);
  return s;
}

// Bounding box of the surface points on a 17 x 17 grid per face plus every face's control hull corners
// would over-estimate; the sampled box is what a user sees, so that is what we print.
void sampledBounds(const SurfaceModel& model, glm::dvec3& lo, glm::dvec3& hi) {
  constexpr int kN = 16;
  lo = glm::dvec3(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (const ModelFace& f : model.faces) {
    const ParamDomain& d = f.domain;
    for (int j = 0; j <= kN; ++j)
      for (int i = 0; i <= kN; ++i) {
        glm::dvec3 p = f.surface->evaluate(d.u0 + (d.u1 - d.u0) * i / kN, d.v0 + (d.v1 - d.v0) * j / kN).p;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
  }
}

void runInfo(const InfoOptions& o) {
  LoadOptions load;
  load.scheme = parseScheme(o.scheme);
  const SurfaceModel model = loadModel(o.file, load);
  WarningsOnSuccess warnings;
  warnings.add(model);
  std::cout << "file: " << o.file << "\n";
  std::cout << "faces: " << model.faces.size() << "\n";
  std::cout << "unit: " << (model.lengthUnit.empty() ? "unspecified" : model.lengthUnit) << "\n";
  for (const auto& [key, value] : model.properties) std::cout << key << ": " << value << "\n";
  glm::dvec3 lo, hi;
  sampledBounds(model, lo, hi);
  std::cout << "bounding box: [" << formatNumber(lo.x) << ", " << formatNumber(lo.y) << ", " << formatNumber(lo.z)
            << "] .. [" << formatNumber(hi.x) << ", " << formatNumber(hi.y) << ", " << formatNumber(hi.z) << "]\n";
  // Control meshes have thousands of identical faces: list them only when they are few.
  const bool mesh = std::none_of(model.faces.begin(), model.faces.end(),
                                 [](const ModelFace& f) { return f.surface->nurbsData().has_value(); });
  if (mesh && model.faces.size() > 16) {
    std::cout << "(per-face listing omitted for " << model.faces.size()
              << " subdivision faces; face-local (s,t) in [0,1]^2, with s + t <= 1 on Loop triangles)\n";
    return;
  }
  for (size_t i = 0; i < model.faces.size(); ++i) {
    const ModelFace& f = model.faces[i];
    const ParamDomain& d = f.domain;
    std::cout << "face " << i << (f.name.empty() ? "" : " (" + f.name + ")") << ": " << f.surface->kind();
    const std::optional<NurbsData> nurbs = f.surface->nurbsData();
    if (const NurbsSurface* n = nurbs ? nurbs->surface : nullptr)
      std::cout << ", degree " << n->degreeU() << " x " << n->degreeV() << ", control points " << n->countU() << " x "
                << n->countV();
    std::cout << ", domain u [" << formatNumber(d.u0) << ", " << formatNumber(d.u1) << "] v [" << formatNumber(d.v0)
              << ", " << formatNumber(d.v1) << "]";
    std::cout << (f.trims.empty() ? ", untrimmed"
                                  : ", trimmed (" + countOf(static_cast<long long>(f.trims.size()), "loop") + ")");
    std::cout << "\n";
    if (const NurbsSurface* n = nurbs ? nurbs->surface : nullptr; n && o.knots) {
      std::cout << "  knots u: " << listNumbers(n->knotsU()) << "\n";
      std::cout << "  knots v: " << listNumbers(n->knotsV()) << "\n";
    }
  }
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* sub = app.add_subcommand(
      "info", "Summary of a surface file: faces, degrees, knots, domains, trims, bounding box, unit");
  sub->footer(
      "Per face: surface type, degrees, control point counts, rational or not, knot vectors (--no-knots\n"
      "omits them), parameter domain, trimming loops. Control meshes: vertex and face counts, the\n"
      "subdivision scheme, crease edges and corner vertices (OBJ `t crease`/`t corner` tags) and the\n"
      "boundary interpolation. The bounding box is that of the surface points on a 17 x 17 grid per face.");
  sub->add_option("file", o->file, "Surface file: OBJ (free-form or control mesh), OFF, PLY, STL, IGES, STEP")
      ->required();
  addSchemeOption(*sub, o->scheme);
  sub->add_flag("!--no-knots", o->knots, "Do not list knot vectors");
  sub->callback([o] { runInfo(*o); });
}

}  // namespace ab
