#pragma once
// Parsing of command-line values shared by the subcommands: "U,V" pairs, "X,Y,Z" triples, uv files, and
// the checked lookup of a query location in a model (face in range, (u,v) inside the face's domain).
#include "base/format.h"
#include "geometry/model/attributes.h"
#include "geometry/model/surface_model.h"
#include "geometry/subdiv/subdiv_surface.h"
#include "render/gl_context.h"

#include <optional>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace ab {

// Collects a model's warnings (e.g. skipped CAD faces) and prints them to stderr when it goes out of scope,
// unless an exception is on its way: a command that fails prints its one error line and nothing else.
class WarningsOnSuccess {
 public:
  WarningsOnSuccess();
  ~WarningsOnSuccess();
  WarningsOnSuccess(const WarningsOnSuccess&) = delete;
  WarningsOnSuccess& operator=(const WarningsOnSuccess&) = delete;
  void add(const SurfaceModel& model);

 private:
  int exceptions_;
  std::vector<std::string> lines_;
};

// Adds to every floating-point option of `app` and its subcommands (CLI11 type FLOAT) a check that refuses
// nan and inf: CLI::Range lets NaN through (every comparison with it is false).
void refuseNonFiniteNumbers(CLI::App& app);

// Adds -q/--quiet (every command): no progress line (app/progress_line.h).
void addQuietFlag(CLI::App& sub, bool& quiet);
// Adds the --scheme option (catmark|loop|bilinear) of commands that read control meshes.
void addSchemeOption(CLI::App& sub, std::string& scheme);
// Adds --format json|csv (the record commands' output choice); `format` holds the default.
void addFormatOption(CLI::App& sub, std::string& format);
// "" -> automatic choice; otherwise the named scheme. Throws InputError on an unknown name.
std::optional<SubdivScheme> parseScheme(const std::string& name);

// The headless GL context's display order: AB_EGL_DEVICE set to anything non-empty (scripts/bench --gpu sets
// it) tries EGL devices before Mesa's surfaceless platform, so a GPU wins over llvmpipe where both exist.
GlContextOptions glContextOptions();

// What --attributes (or a scene) asks for: geometric keys and names of a scene's fields.
struct AttributeChoice {
  std::vector<Attribute> geometric;
  std::vector<std::string> fields;
  bool empty() const { return geometric.empty() && fields.empty(); }
};

// Parses "K,H,..." (attribute keys, or names among `fieldNames`); throws InputError naming the unknown
// attribute and listing the known ones.
AttributeChoice parseAttributeList(const std::string& text, const std::vector<std::string>& fieldNames);

// Parses `count` comma-separated numbers; throws InputError naming `what` (e.g. "--uv") on failure.
std::vector<double> parseNumberList(const std::string& text, size_t count, const std::string& what);

// Parses "X,Y" as a pixel (two non-negative integers); throws InputError naming `file` and `what`.
std::pair<int, int> parsePixel(const std::string& text, const std::string& what, const std::string& file);

// Reads rows of minCols..maxCols numbers (spaces or commas; blank lines and # comments skipped);
// throws InputError with the file and line on a malformed row.
struct NumberRow {
  int line;
  std::vector<double> values;
};
std::vector<NumberRow> readNumberRows(const std::string& path, size_t minCols, size_t maxCols);

// Reads `u v` or `face u v` lines (spaces or commas; blank lines and # comments skipped).
std::vector<SurfaceLocation> readUvFile(const std::string& path, int defaultFace);

// Throws InputError (naming `file`) when the face index is out of range.
void checkFaceIndex(const SurfaceModel& model, int face, const std::string& file);

// Throws InputError (naming `file`) when the face index is out of range or (u,v) lies outside the
// face's parameter domain.
const ModelFace& checkedFace(const SurfaceModel& model, const SurfaceLocation& loc, const std::string& file);

}  // namespace ab
