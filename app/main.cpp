// attrblocks: many attributes of a parametric surface at once (Attribute Blocks, Miller).
// main() only wires the subcommands and turns errors into one line on stderr with exit status 2.
#include "app/cli_values.h"
#include "app/commands.h"
#include "app/huge_pages.h"
#include "base/input_error.h"
#include "base/one_line.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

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

// "FILE: out of memory while running 'CMD'": the parsed subcommand and its first positional argument (the
// input file of every subcommand), or what of them is known.
std::string outOfMemoryMessage(const CLI::App& app) {
  std::string file, command;
  for (const CLI::App* sub : app.get_subcommands()) {
    command = sub->get_name();
    for (const CLI::Option* o : sub->get_options([](const CLI::Option* o) { return o->get_positional(); }))
      if (file.empty() && !o->results().empty()) file = o->results().front();
  }
  return (file.empty() ? std::string("attrblocks") : file) + ": out of memory while running '" +
         (command.empty() ? std::string("attrblocks") : command) + "' (a smaller input, grid or tolerance needs less)";
}

// Out of memory on a worker thread cannot unwind to main(): the new-handler prints main()'s line and exits
// with status 2 there; on the main thread it throws std::bad_alloc as usual, for main() to catch.
std::thread::id gMainThread;
std::string gOutOfMemoryLine;

void onOutOfMemory() {
  if (std::this_thread::get_id() == gMainThread) throw std::bad_alloc();
  const std::string& line = gOutOfMemoryLine;
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, line.data(), line.size());
  std::_Exit(2);
}

// Messages quote offending text from files and options ('TEXT'); a quoted piece longer than 80 characters
// (a 10 MB line, a 200 KB token) keeps its first 77 and an ellipsis, and the whole line stops at 1000.
std::string shortened(const std::string& s) {
  constexpr std::size_t kQuote = 80, kLine = 1000;
  std::string out;
  std::size_t open = std::string::npos;  // where the current quoted piece starts in `out`
  for (char c : s) {
    if (c == '\'') {
      if (open != std::string::npos && out.size() - open > kQuote) out.resize(open + kQuote - 3), out += "...";
      open = open == std::string::npos ? out.size() + 1 : std::string::npos;
    }
    out += c;
    if (open != std::string::npos && out.size() - open > kQuote + 1024) {
      // a long piece is cut as it grows, so that a huge quote costs no memory
      out.resize(open + kQuote + 1);
    }
  }
  if (open != std::string::npos && out.size() - open > kQuote) out.resize(open + kQuote - 3), out += "...";
  if (out.size() > kLine) out.resize(kLine - 3), out += "...";
  return out;
}

// An InputError's line from its parts (what() would stop at a NUL byte in the message).
std::string inputErrorLine(const ab::InputError& e) {
  std::string s = e.file();
  if (e.line() > 0) s += ":" + std::to_string(e.line());
  if (!s.empty()) s += ": ";
  return s + e.message();
}

}  // namespace

int main(int argc, char** argv) {
  // Huge pages for the heap (app/huge_pages.h): re-executes once, before anything is read; not for --help.
  if (argc >= 2 && argv[1][0] != '-') ab::useHugePages(argc, argv);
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
  ab::refuseNonFiniteNumbers(app);
  try {
    checkSubcommandName(app, argc, argv);
    gMainThread = std::this_thread::get_id();
    app.parse_complete_callback([&app] {
      gOutOfMemoryLine = ab::oneLine(outOfMemoryMessage(app)) + "\n";
      std::set_new_handler(onOutOfMemory);
    });
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "attrblocks: " << ab::oneLine(shortened(e.what())) << " (see --help)\n";
    return 2;
  } catch (const ab::InputError& e) {
    std::cout.flush();
    std::cerr << ab::oneLine(shortened(inputErrorLine(e))) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cout.flush();
    std::cerr << ab::oneLine(outOfMemoryMessage(app)) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cout.flush();
    std::cerr << "attrblocks: error: " << ab::oneLine(shortened(e.what())) << "\n";
    return 1;
  }
  return 0;
}
