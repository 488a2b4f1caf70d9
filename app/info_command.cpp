// `attrblocks info`: what a surface file holds: faces, degrees, control point counts, knot vectors,
// domains (or mesh counts and scheme), the model's bounding box and unit.
#include "app/cli_values.h"
#include "app/commands.h"
#include "app/model_info.h"
#include "app/progress_line.h"
#include "io/model_loader.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace ab {
namespace {

struct InfoOptions {
  std::string file;
  std::string scheme;
  bool knots = true;
  bool quiet = false;
};

void runInfo(const InfoOptions& o) {
  WarningsOnSuccess warnings;
  ProgressLine progress(o.quiet);  // after `warnings`: the line is gone before they print
  LoadOptions load;
  load.scheme = parseScheme(o.scheme);
  load.progress = progress.progress();
  const SurfaceModel model = loadModel(o.file, load);
  progress.finish();
  warnings.add(model);
  std::cout << modelInfoText(modelInfo(o.file, model, o.knots));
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
  addQuietFlag(*sub, o->quiet);
  sub->add_flag("!--no-knots", o->knots, "Do not list knot vectors");
  sub->callback([o] { runInfo(*o); });
}

}  // namespace ab
