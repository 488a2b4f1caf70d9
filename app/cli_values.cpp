#include "app/cli_values.h"

#include "geometry/model/attribute_catalogue.h"

#include "base/file_checks.h"
#include "base/input_error.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace ab {
namespace {

bool parseDouble(const std::string& token, double& out) {
  if (token.empty()) return false;
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (*begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',' || c == ' ' || c == '\t' || c == '\r') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

}  // namespace

void refuseNonFiniteNumbers(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& text) {
        double x = 0.0;
        if (CLI::detail::lexical_cast(text, x) && !std::isfinite(x)) return "'" + text + "' is not a finite number";
        return std::string();
      },
      "", "FINITE");
  for (CLI::Option* option : app.get_options())
    if (option->get_type_name().rfind("FLOAT", 0) == 0) option->check(finite);  // "FLOAT:<validators>"
  for (CLI::App* sub : app.get_subcommands({})) refuseNonFiniteNumbers(*sub);
}

void addFormatOption(CLI::App& sub, std::string& format) {
  sub.add_option("--format", format, "Output format: json (one JSON object per line) or csv")
      ->check(CLI::IsMember({"json", "csv"}))
      ->capture_default_str();
}

void addQuietFlag(CLI::App& sub, bool& quiet) {
  sub.add_flag("-q,--quiet", quiet,
               "No progress line on stderr (shown otherwise while stderr is a terminal and the work has run\n"
               "about 2 s: the phase, a percentage and the time left)");
}

void addSchemeOption(CLI::App& sub, std::string& scheme) {
  sub.add_option("--scheme", scheme,
                 "Subdivision scheme for control meshes: catmark, loop or bilinear (default: loop for\n"
                 "all-triangle meshes, catmark otherwise)")
      ->check(CLI::IsMember({"catmark", "loop", "bilinear"}));
}

WarningsOnSuccess::WarningsOnSuccess() : exceptions_(std::uncaught_exceptions()) {}

WarningsOnSuccess::~WarningsOnSuccess() {
  if (std::uncaught_exceptions() > exceptions_) return;
  std::cout.flush();
  for (const std::string& line : lines_) std::cerr << line << '\n';
}

void WarningsOnSuccess::add(const SurfaceModel& model) {
  lines_.insert(lines_.end(), model.warnings.begin(), model.warnings.end());
}

GlContextOptions glContextOptions() {
  const char* devices = std::getenv("AB_EGL_DEVICE");
  return GlContextOptions{devices != nullptr && *devices != '\0'};
}

std::optional<SubdivScheme> parseScheme(const std::string& s) {
  if (s.empty()) return std::nullopt;
  if (s == "catmark") return SubdivScheme::Catmark;
  if (s == "loop") return SubdivScheme::Loop;
  if (s == "bilinear") return SubdivScheme::Bilinear;
  throw InputError("", 0, "--scheme '" + s + "': expected catmark, loop or bilinear");
}

std::vector<double> parseNumberList(const std::string& text, size_t count, const std::string& what) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double x;
    if (!parseDouble(item, x)) throw InputError("", 0, what + " '" + text + "': '" + item + "' is not a finite number");
    out.push_back(x);
  }
  if (out.size() != count || (!text.empty() && text.back() == ','))
    throw InputError("", 0, what + " '" + text + "': expected " + std::to_string(count) + " comma-separated numbers");
  return out;
}

std::pair<int, int> parsePixel(const std::string& text, const std::string& what, const std::string& file) {
  const std::vector<double> p = parseNumberList(text, 2, what);
  if (p[0] != std::floor(p[0]) || p[1] != std::floor(p[1]) || p[0] < 0 || p[1] < 0 || p[0] > 1e6 || p[1] > 1e6)
    throw InputError(file, 0, what + " " + text + " is not a pixel (non-negative integers X,Y)");
  return {static_cast<int>(p[0]), static_cast<int>(p[1])};
}

std::vector<NumberRow> readNumberRows(const std::string& path, size_t minCols, size_t maxCols) {
  checkInputFile(path, "not a file of numbers");
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open for reading");
  std::vector<NumberRow> rows;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::vector<std::string> f = splitFields(line);
    if (f.empty()) continue;
    if (f.size() < minCols || f.size() > maxCols)
      throw InputError(path, lineNo,
                       "expected " + std::to_string(minCols) +
                           (maxCols > minCols ? " to " + std::to_string(maxCols) : std::string()) + " numbers, found " +
                           std::to_string(f.size()) + " fields");
    std::vector<double> row(f.size());
    for (size_t i = 0; i < f.size(); ++i)
      if (!parseDouble(f[i], row[i])) throw InputError(path, lineNo, "'" + f[i] + "' is not a finite number");
    rows.push_back({lineNo, std::move(row)});
  }
  return rows;
}

std::vector<SurfaceLocation> readUvFile(const std::string& path, int defaultFace) {
  std::vector<SurfaceLocation> out;
  for (const NumberRow& row : readNumberRows(path, 2, 3)) {
    const std::vector<double>& x = row.values;
    if (x.size() == 2) {
      out.push_back({defaultFace, x[0], x[1]});
      continue;
    }
    if (x[0] != std::floor(x[0]) || x[0] < 0 || x[0] > 2e9)
      throw InputError(path, row.line, "face index " + formatNumber(x[0]) + " is not a non-negative integer");
    out.push_back({static_cast<int>(x[0]), x[1], x[2]});
  }
  return out;
}

void checkFaceIndex(const SurfaceModel& model, int face, const std::string& file) {
  const int count = static_cast<int>(model.faces.size());
  if (face < 0 || face >= count)
    throw InputError(file, 0,
                     "face " + std::to_string(face) + " out of range (the model has " + std::to_string(count) +
                         " face" + (count == 1 ? "" : "s") + ", 0.." + std::to_string(count - 1) + ")");
}

const ModelFace& checkedFace(const SurfaceModel& model, const SurfaceLocation& loc, const std::string& file) {
  checkFaceIndex(model, loc.face, file);
  const ModelFace& face = model.faces[static_cast<size_t>(loc.face)];
  const ParamDomain& d = face.domain;
  if (!d.contains(loc.u, loc.v))
    throw InputError(file, 0,
                     "(u,v) = (" + formatNumber(loc.u) + ", " + formatNumber(loc.v) +
                         ") is outside the domain of face " + std::to_string(loc.face) + ": u in [" +
                         formatNumber(d.u0) + ", " + formatNumber(d.u1) + "], v in [" + formatNumber(d.v0) + ", " +
                         formatNumber(d.v1) + "]");
  if (face.surface->isTriangular() && loc.u + loc.v > 1.0 + 1e-12)
    throw InputError(file, 0,
                     "(s,t) = (" + formatNumber(loc.u) + ", " + formatNumber(loc.v) +
                         ") is outside the triangle of face " + std::to_string(loc.face) +
                         " (Loop): s >= 0, t >= 0, s + t <= 1");
  if (!face.surface->coversParameter(loc.u, loc.v)) {
    const std::string n = std::to_string(face.surface->controlFace().corners.size());
    throw InputError(file, 0,
                     "(s,t) = (" + formatNumber(loc.u) + ", " + formatNumber(loc.v) + ") is in none of the " + n +
                         " sub-face tiles of face " + std::to_string(loc.face) + " (" + n + " corners)");
  }
  return face;
}

AttributeChoice parseAttributeList(const std::string& text, const std::vector<std::string>& fieldNames) {
  AttributeChoice out;
  std::stringstream ss(text);
  std::string name;
  std::vector<std::string> seen;
  while (std::getline(ss, name, ',')) {
    if (std::find(seen.begin(), seen.end(), name) != seen.end())
      throw InputError("", 0, "--attributes: '" + name + "' is listed twice");
    seen.push_back(name);
    if (std::find(fieldNames.begin(), fieldNames.end(), name) != fieldNames.end()) {
      out.fields.push_back(name);
      continue;
    }
    const std::optional<Attribute> a = attributeFromName(name);
    if (!a) {
      std::string known = catalogueNames(AttributeFamily::Surface);
      for (const std::string& f : fieldNames) known += " " + f;
      throw InputError("", 0, "--attributes: unknown attribute '" + name + "' (known: " + known + ")");
    }
    out.geometric.push_back(*a);
  }
  if (out.empty() || text.back() == ',') throw InputError("", 0, "--attributes '" + text + "': expected K,H,...");
  return out;
}

}  // namespace ab
