// `attrblocks edit SURFACE.obj [--move I,J,DX,DY,DZ] [--weight I,J,W] [--insert-knot u|v,VALUE] ... -o OUT.obj`:
// scripted control-point and knot edits of one OBJ free-form surface (geometry/nurbs/nurbs_edit.h), applied in
// the order given on the command line, written back as OBJ free-form (exact round trip) atomically.
#include "app/cli_values.h"
#include "app/commands.h"
#include "app/edit_options.h"
#include "base/file_checks.h"
#include "base/input_error.h"
#include "io/atomic_file.h"
#include "io/obj_freeform.h"

#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <memory>

namespace ab {
namespace {

struct EditOptions {
  std::string input, output;
  int face = -1;
  bool verbose = false;
  bool quiet = false;  // accepted as by every command: edits take no time worth a progress line
  std::vector<std::string> sink;
};

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

void runEdit(const EditOptions& o, const CLI::App& sub) {
  if (!endsWith(o.output, ".obj") && !endsWith(o.output, ".OBJ"))
    throw InputError(o.output, 0, "the output of 'edit' must be an OBJ file (.obj)");
  checkInputFile(o.input, "not an OBJ file");
  if (!endsWith(o.input, ".obj") && !endsWith(o.input, ".OBJ"))
    throw InputError(o.input, 0, "'edit' takes OBJ free-form files (.obj); other formats can be viewed, not edited");
  checkOutputLocation(o.output);
  const std::vector<ScriptedEdit> edits = editsInOrder(sub, o.input);
  std::ifstream in(o.input, std::ios::binary);
  if (!in) throw InputError(o.input, 0, "cannot open file");
  SurfaceModel model = readObjFreeform(in, o.input);
  int face = o.face;
  if (face < 0) {
    if (model.faces.size() > 1)
      throw InputError(
          o.input, 0,
          "holds " + std::to_string(model.faces.size()) + " surfaces; choose the one to edit with --face N (0-based)");
    face = 0;
  }
  checkFaceIndex(model, face, o.input);
  ModelFace& target = model.faces[static_cast<size_t>(face)];
  const NurbsSurface* nurbs = plainNurbs(*target.surface);
  if (!nurbs) throw InputError(o.input, 0, "face " + std::to_string(face) + " is not a NURBS surface");
  EditHistory history(*nurbs);
  for (const ScriptedEdit& e : edits) {
    applyScriptedEdit(history, e, o.input);
    if (o.verbose) std::cerr << "edit: " << describeEdit(e.edit) << "\n";
  }
  // The rest of the file (other surfaces, curves, trims, polygon faces, groups) is copied as it was.
  std::ifstream again(o.input, std::ios::binary);
  if (!again) throw InputError(o.input, 0, "cannot open file");
  writeStreamAtomically(o.output, [&](std::ostream& out) {
    rewriteObjFace(again, out, face, history.current(), target.domain, "written by attrblocks edit from " + o.input);
  });
  if (o.verbose) {
    const NurbsSurface& s = history.current();
    std::cerr << "edit: wrote " << o.output << " (face " << face << ": degree " << s.degreeU() << " x " << s.degreeV()
              << ", " << s.countU() << " x " << s.countV() << " control points)\n";
  }
}

}  // namespace

void addEditCommand(CLI::App& app) {
  auto o = std::make_shared<EditOptions>();
  CLI::App* sub = app.add_subcommand("edit", "Move control points, change weights and knots of an OBJ surface");
  sub->footer(
      "Edits are applied in the order given on the command line; each option may be repeated. I,J index\n"
      "the control net from 0 with I along u (fastest, as the OBJ file lists the points). Knot insertion\n"
      "and removal keep the shape (removal fails when the surface would move by more than 1e-9); moving a\n"
      "knot, re-spacing the knots and moving points change it. The result is written as OBJ free-form with\n"
      "17 significant digits, every knot listed, so it reads back to the same numbers.\n"
      "Example: attrblocks edit examples/bicubic.obj --move 0,0,0,0,0.5 --insert-knot u,0.5 -o out/edited.obj");
  sub->add_option("input", o->input, "OBJ free-form surface file")->required()->check(CLI::ExistingFile);
  sub->add_option("-o,--output", o->output, "Output OBJ file (written atomically)")->required();
  sub->add_option("--face", o->face, "Which surface of a file with several to edit (0-based)")
      ->check(CLI::NonNegativeNumber);
  addEditOptions(*sub, o->sink);
  sub->add_flag("-v,--verbose", o->verbose, "Print each edit and the result on stderr");
  addQuietFlag(*sub, o->quiet);
  sub->callback([o, sub] { runEdit(*o, *sub); });
}

}  // namespace ab
