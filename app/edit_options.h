#pragma once
// The edit options shared by `edit` and `view` (--move, --weight, --insert-knot, --remove-knot,
// --move-knot, --knots, --elevate): registration on a CLI11 subcommand and the edits they name, in the
// order they were given on the command line.
#include "geometry/nurbs/nurbs_edit.h"

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ab {

// parseNumberList (app/cli_values.h) with `file` named in its error: the options belong to that file.
std::vector<double> numbersOfFile(const std::string& text, size_t count, const std::string& what,
                                  const std::string& file);

// Registers the options; their values are read back by editsInOrder (`sink` only satisfies CLI11).
void addEditOptions(CLI::App& sub, std::vector<std::string>& sink);

// One edit with the command-line text it came from (for messages: "--move 9,0,0,0,1: ...").
struct ScriptedEdit {
  SurfaceEdit edit;
  std::string text;
};

// The edits given to `sub`, in command-line order. Throws InputError naming `file` for malformed values.
std::vector<ScriptedEdit> editsInOrder(const CLI::App& sub, const std::string& file);

// Applies one edit to the history; an invalid edit becomes InputError(file, 0, "TEXT: what is wrong").
void applyScriptedEdit(EditHistory& history, const ScriptedEdit& edit, const std::string& file);

}  // namespace ab
