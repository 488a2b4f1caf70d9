#include "io/sample_file.h"

#include "base/input_error.h"
#include "geometry/closest_point.h"
#include "geometry/model_size.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

namespace ab {
namespace {

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

double parseNumber(const std::string& field, const std::string& column, const std::string& file, int line) {
  double value = 0.0;
  const char* end = field.data() + field.size();
  auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (field.empty() || ec != std::errc() || ptr != end)
    throw InputError(file, line, "column '" + column + "': not a number: '" + field + "'");
  if (!std::isfinite(value))
    throw InputError(file, line, "column '" + column + "': value is not finite: '" + field + "'");
  return value;
}

}  // namespace

SampleTable readSampleTable(std::istream& in, const std::string& file) {
  SampleTable t;
  t.file = file;
  std::string line;
  int lineNo = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    std::vector<std::string> fields = splitCsv(s);
    if (header.empty()) {
      header = fields;
      t.headerLine = lineNo;
      std::set<std::string> seen;
      for (const std::string& h : header) {
        if (h.empty()) throw InputError(file, lineNo, "empty column name in the header");
        if (!seen.insert(h).second) throw InputError(file, lineNo, "duplicated column '" + h + "' in the header");
      }
      auto starts = [&](const char* a, const char* b, const char* c) {
        return header.size() >= 3 && header[0] == a && header[1] == b && header[2] == c;
      };
      if (starts("x", "y", "z"))
        t.kind = SampleTable::Kind::Points;
      else if (starts("face", "u", "v"))
        t.kind = SampleTable::Kind::Parameters;
      else
        throw InputError(file, lineNo, "header must start with x,y,z or face,u,v (got '" + s + "')");
      if (header.size() < 4)
        throw InputError(file, lineNo,
                         "header names no value column after " + header[0] + "," + header[1] + "," + header[2]);
      t.columns.assign(header.begin() + 3, header.end());
      t.values.resize(t.columns.size());
      continue;
    }
    if (fields.size() != header.size())
      throw InputError(file, lineNo,
                       "expected " + std::to_string(header.size()) + " fields, got " + std::to_string(fields.size()));
    glm::dvec3 c;
    for (int k = 0; k < 3; ++k)
      c[k] = parseNumber(fields[static_cast<size_t>(k)], header[static_cast<size_t>(k)], file, lineNo);
    if (t.kind == SampleTable::Kind::Parameters && c.x != std::floor(c.x))
      throw InputError(file, lineNo, "column 'face': not a face index: '" + fields[0] + "'");
    t.coords.push_back(c);
    for (size_t k = 3; k < fields.size(); ++k)
      t.values[k - 3].push_back(parseNumber(fields[k], header[k], file, lineNo));
    t.lines.push_back(lineNo);
  }
  if (header.empty()) throw InputError(file, 0, "empty sample file (no header row)");
  if (t.coords.empty()) throw InputError(file, lineNo, "no sample rows after the header");
  return t;
}

SampleTable readSampleTable(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".ply") return readPlySampleTable(path);
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open sample file");
  return readSampleTable(in, path);
}

std::vector<SurfaceDatum> placeSamples(const SampleTable& table, const SurfaceModel& model, const std::string& column,
                                       std::vector<std::string>* warnings) {
  auto col = std::find(table.columns.begin(), table.columns.end(), column);
  if (col == table.columns.end()) {
    std::string names;
    for (const std::string& c : table.columns) names += (names.empty() ? "" : ", ") + c;
    throw InputError(table.file, table.headerLine, "no column '" + column + "' (value columns: " + names + ")");
  }
  const std::vector<double>& values = table.values[static_cast<size_t>(col - table.columns.begin())];
  std::vector<SurfaceDatum> out(values.size());
  if (table.kind == SampleTable::Kind::Parameters) {
    for (size_t i = 0; i < values.size(); ++i) {
      const glm::dvec3& c = table.coords[i];
      const int face = static_cast<int>(c.x);
      if (face < 0 || face >= static_cast<int>(model.faces.size()))
        throw InputError(table.file, table.lines[i],
                         "face " + std::to_string(face) + " out of range (model has " +
                             std::to_string(model.faces.size()) + " faces)");
      const ModelFace& f = model.faces[static_cast<size_t>(face)];
      if (!f.domain.contains(c.y, c.z))
        throw InputError(table.file, table.lines[i], "(u,v) outside face " + std::to_string(face) + "'s domain");
      out[i] = {{face, c.y, c.z}, f.surface->evaluate(c.y, c.z).p, values[i]};
    }
    return out;
  }
  const ClosestPointFinder finder(model);
  const double size = sampledModelSize(model);
  const double far = 0.01 * (size > 0.0 ? size : 1.0);
  int farCount = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    const std::optional<ClosestPoint> cp = finder.find(table.coords[i]);
    if (!cp) throw InputError(table.file, table.lines[i], "the model has no face to project samples onto");
    out[i] = {cp->location, cp->point, values[i]};
    if (cp->distance > far && warnings && ++farCount <= 5) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6g", cp->distance);
      warnings->push_back(table.file + ":" + std::to_string(table.lines[i]) +
                          ": warning: sample projected onto the surface from distance " + buf);
    }
  }
  if (warnings && farCount > 5)
    warnings->push_back(table.file + ": warning: " + std::to_string(farCount - 5) +
                        " more samples projected from farther than " + std::to_string(far));
  return out;
}

}  // namespace ab
