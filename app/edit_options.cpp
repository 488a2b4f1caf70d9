#include "app/edit_options.h"

#include "app/cli_values.h"
#include "base/input_error.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

namespace ab {
namespace {

ParamDirection direction(const std::string& text, const std::string& what, const std::string& file) {
  if (text == "u") return ParamDirection::U;
  if (text == "v") return ParamDirection::V;
  throw InputError(file, 0, what + ": direction '" + text + "' must be u or v");
}

int index(double x, const std::string& what, const std::string& file) {
  if (x != std::floor(x) || std::abs(x) > 1e9)
    throw InputError(file, 0, what + ": index " + formatNumber(x) + " is not an integer");
  return static_cast<int>(x);
}

// "u,VALUE" style: a direction, then `count` numbers.
std::pair<ParamDirection, std::vector<double>> directed(const std::string& text, size_t count, const std::string& what,
                                                        const std::string& file) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos) throw InputError(file, 0, what + " '" + text + "': expected u|v,VALUE");
  ParamDirection d = direction(text.substr(0, comma), what + " " + text, file);
  return {d, numbersOfFile(text.substr(comma + 1), count, what, file)};
}

SurfaceEdit parseEdit(const std::string& name, const std::string& text, const std::string& file) {
  const std::string what = name + " " + text;
  if (name == "--move") {
    auto x = numbersOfFile(text, 5, name, file);
    return MovePointsEdit{{{index(x[0], what, file), index(x[1], what, file)}}, {x[2], x[3], x[4]}};
  }
  if (name == "--weight") {
    auto x = numbersOfFile(text, 3, name, file);
    return SetWeightEdit{index(x[0], what, file), index(x[1], what, file), x[2]};
  }
  if (name == "--insert-knot") {
    auto [d, x] = directed(text, 1, name, file);
    return InsertKnotEdit{d, x[0]};
  }
  if (name == "--remove-knot") {
    auto [d, x] = directed(text, 1, name, file);
    return RemoveKnotEdit{d, x[0], 1e-9};
  }
  if (name == "--move-knot") {
    auto [d, x] = directed(text, 2, name, file);
    return MoveKnotEdit{d, x[0], x[1]};
  }
  if (name == "--knots") {
    const size_t comma = text.find(',');
    ParamDirection d = direction(text.substr(0, comma), what, file);
    const std::string kind = comma == std::string::npos ? "" : text.substr(comma + 1);
    static const std::map<std::string, KnotSpacing> kinds = {{"uniform", KnotSpacing::Uniform},
                                                             {"clamped", KnotSpacing::ClampedUniform},
                                                             {"chord", KnotSpacing::ChordLength}};
    auto it = kinds.find(kind);
    if (it == kinds.end()) throw InputError(file, 0, what + ": expected u|v,uniform|clamped|chord");
    return KnotSpacingEdit{d, it->second};
  }
  // --elevate u|v
  return ElevateDegreeEdit{direction(text, what, file)};
}

const char* const kEditOptions[] = {"--move",      "--weight", "--insert-knot", "--remove-knot",
                                    "--move-knot", "--knots",  "--elevate"};

}  // namespace

std::vector<double> numbersOfFile(const std::string& text, size_t count, const std::string& what,
                                  const std::string& file) {
  try {
    return parseNumberList(text, count, what);
  } catch (const InputError& e) {
    throw InputError(file, 0, e.what());
  }
}

void addEditOptions(CLI::App& sub, std::vector<std::string>& sink) {
  const char* help[] = {"I,J,DX,DY,DZ: move control point (I,J) by (DX,DY,DZ)",
                        "I,J,W: set the weight of control point (I,J) to W > 0",
                        "u|v,VALUE: insert a knot (strictly inside the domain; the shape stays)",
                        "u|v,VALUE: remove one copy of an interior knot where the shape allows (1e-9)",
                        "u|v,FROM,TO: move an interior knot between its neighbours",
                        "u|v,uniform|clamped|chord: re-space the knots over the same domain",
                        "u|v: raise the degree by one (the shape stays; needs clamped knots)"};
  for (size_t k = 0; k < std::size(kEditOptions); ++k)
    sub.add_option(kEditOptions[k], sink, help[k])->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

std::vector<ScriptedEdit> editsInOrder(const CLI::App& sub, const std::string& file) {
  // CLI11 keeps each option's values in order and the order of the occurrences in parse_order().
  std::map<const CLI::Option*, size_t> used;
  std::vector<ScriptedEdit> out;
  for (const CLI::Option* opt : sub.parse_order()) {
    const std::string name = opt->get_name();
    if (std::find(std::begin(kEditOptions), std::end(kEditOptions), name) == std::end(kEditOptions)) continue;
    const std::string& text = opt->results().at(used[opt]++);
    out.push_back({parseEdit(name, text, file), name + " " + text});
  }
  return out;
}

void applyScriptedEdit(EditHistory& history, const ScriptedEdit& edit, const std::string& file) {
  inputErrorsAt(
      file, 0, [&] { history.apply(edit.edit); }, edit.text + ": ");
}

}  // namespace ab
