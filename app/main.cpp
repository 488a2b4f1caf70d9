// attrblocks: many attributes of a parametric surface at once (Attribute Blocks, Miller).
// main() only wires the subcommands and turns errors into one line on stderr with exit status 2.
#include "app/commands.h"
#include "base/input_error.h"
#include "base/one_line.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

// Levenshtein distance, for the "did you mean" of a mistyped subcommand.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// CLI11 reports a mistyped subcommand as "A subcommand is required"; name it, and the closest valid one.
void checkSubcommandName(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  const std::string given = argv[1];
  std::string best;
  std::size_t bestDistance = 0;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == given) return;
    const std::size_t d = editDistance(given, sub->get_name());
    if (best.empty() || d < bestDistance) best = sub->get_name(), bestDistance = d;
  }
  std::string hint =
      bestDistance <= std::max<std::size_t>(2, given.size() / 3) ? " (did you mean '" + best + "'?)" : "";
  throw CLI::ParseError("unknown subcommand '" + given + "'" + hint, CLI::ExitCodes::ExtrasError);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "attrblocks: exact attributes of NURBS and subdivision surfaces (|Su|, |Sv|, |Suv|, |Suu|, |Svv|, |N|,\n"
      "K, H, k1, k2) and Attribute Blocks renderings that show many of them at once.\n"
      "Run 'attrblocks SUBCOMMAND --help' for the options of each subcommand."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "attrblocks 0.1.0");
  ab::addProbeCommand(app);
  ab::addInfoCommand(app);
  ab::addExportCommand(app);
  ab::addRenderCommand(app);
  ab::addPickCommand(app);
  ab::addViewCommand(app);
  ab::addContinuityCommand(app);
  ab::addEditCommand(app);
  ab::addSamplesCommand(app);
  try {
    checkSubcommandName(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "attrblocks: " << ab::oneLine(e.what()) << " (see --help)\n";
    return 2;
  } catch (const ab::InputError& e) {
    std::cout.flush();
    std::cerr << ab::oneLine(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cout.flush();
    std::cerr << "attrblocks: error: " << ab::oneLine(e.what()) << "\n";
    return 1;
  }
  return 0;
}
