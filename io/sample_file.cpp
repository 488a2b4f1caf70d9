#include "io/sample_file.h"

#include "base/file_checks.h"
#include "base/input_error.h"
#include "geometry/analysis/closest_point.h"
#include "geometry/model/model_size.h"
#include "io/sample_mesh.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>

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
  // Values are drawn in single precision and points lie on models that stay within 1e30: beyond that a
  // value of 1e300 drew a "[0, 0] (flat)" range.
  if (!(std::abs(value) <= 1e30))
    throw InputError(file, line, "column '" + column + "': " + field + " is beyond the 1e30 that is drawn and placed");
  return value;
}

}  // namespace

SampleSet::SampleSet(std::string file, Kind kind, int headerLine, std::vector<std::string> columns)
    : mesh_(std::make_unique<Mesh>()) {
  Mesh& m = *mesh_;
  m.file = std::move(file);
  m.kind = kind;
  m.headerLine = headerLine;
  m.columns = std::move(columns);
  m.hasPoints = kind == Kind::Points;
  auto persistent = [&](auto& handle, const std::string& name) {
    m.points.add_property(handle, name);
    m.points.property(handle).set_persistent(true);
  };
  m.values.resize(m.columns.size());
  for (std::size_t c = 0; c < m.columns.size(); ++c) persistent(m.values[c], m.columns[c]);
  persistent(m.face, kSampleFaceProperty);
  persistent(m.u, kSampleUProperty);
  persistent(m.v, kSampleVProperty);
  persistent(m.distance, kSampleDistanceProperty);
  m.points.add_property(m.surfacePoint, "<surface point>");
  m.points.add_property(m.line, "<line>");
}

SampleSet::~SampleSet() = default;
SampleSet::SampleSet(SampleSet&&) noexcept = default;
SampleSet& SampleSet::operator=(SampleSet&&) noexcept = default;

const std::string& SampleSet::file() const { return mesh_->file; }
SampleSet::Kind SampleSet::kind() const { return mesh_->kind; }
int SampleSet::headerLine() const { return mesh_->headerLine; }
const std::vector<std::string>& SampleSet::columns() const { return mesh_->columns; }
std::size_t SampleSet::size() const { return mesh_->points.n_vertices(); }
SampleSet::Mesh& SampleSet::mesh() { return *mesh_; }
const SampleSet::Mesh& SampleSet::mesh() const { return *mesh_; }
bool SampleSet::placed() const { return mesh_->placed; }

std::size_t SampleSet::column(const std::string& name) const {
  const std::vector<std::string>& cols = columns();
  auto col = std::find(cols.begin(), cols.end(), name);
  if (col == cols.end()) {
    std::string names;
    for (const std::string& c : cols) names += (names.empty() ? "" : ", ") + c;
    throw InputError(file(), headerLine(), "no column '" + name + "' (value columns: " + names + ")");
  }
  return static_cast<std::size_t>(col - cols.begin());
}

namespace {
OpenMesh::VertexHandle vertex(std::size_t i) { return OpenMesh::VertexHandle(static_cast<int>(i)); }
glm::dvec3 toGlm(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }
}  // namespace

glm::dvec3 SampleSet::coordinates(std::size_t i) const {
  const Mesh& m = *mesh_;
  if (m.kind == Kind::Points) return point(i);
  return {static_cast<double>(m.points.property(m.face, vertex(i))), m.points.property(m.u, vertex(i)),
          m.points.property(m.v, vertex(i))};
}
const std::vector<double>& SampleSet::values(std::size_t column) const {
  return mesh_->points.property(mesh_->values.at(column)).data_vector();
}
int SampleSet::line(std::size_t i) const { return mesh_->points.property(mesh_->line, vertex(i)); }
SurfaceLocation SampleSet::location(std::size_t i) const {
  const Mesh& m = *mesh_;
  return {m.points.property(m.face, vertex(i)), m.points.property(m.u, vertex(i)), m.points.property(m.v, vertex(i))};
}
glm::dvec3 SampleSet::point(std::size_t i) const { return toGlm(mesh_->points.point(vertex(i))); }
glm::dvec3 SampleSet::surfacePoint(std::size_t i) const {
  return toGlm(mesh_->points.property(mesh_->surfacePoint, vertex(i)));
}
double SampleSet::distance(std::size_t i) const { return mesh_->points.property(mesh_->distance, vertex(i)); }

void SampleSet::addRow(const glm::dvec3& c, std::span<const double> rowValues, int lineNo) {
  Mesh& m = *mesh_;
  const bool parameters = m.kind == Kind::Parameters && !m.hasPoints;
  const OpenMesh::VertexHandle vh =
      m.points.add_vertex(parameters ? OpenMesh::Vec3d(0.0) : OpenMesh::Vec3d(c.x, c.y, c.z));
  for (std::size_t k = 0; k < m.values.size(); ++k) m.points.property(m.values[k], vh) = rowValues[k];
  m.points.property(m.face, vh) = parameters ? static_cast<int>(c.x) : -1;
  m.points.property(m.u, vh) = parameters ? c.y : 0.0;
  m.points.property(m.v, vh) = parameters ? c.z : 0.0;
  m.points.property(m.distance, vh) = 0.0;
  m.points.property(m.line, vh) = lineNo;
}

SampleSet readSampleTable(std::istream& in, const std::string& file) {
  std::optional<SampleSet> t;
  std::vector<double> rowValues;
  std::string line;
  int lineNo = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++lineNo;
    // Spreadsheets save CSV with a UTF-8 byte order mark before the header.
    if (lineNo == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    std::vector<std::string> fields = splitCsv(s);
    if (header.empty()) {
      header = fields;
      std::set<std::string> seen;
      for (const std::string& h : header) {
        if (h.empty()) throw InputError(file, lineNo, "empty column name in the header");
        if (!seen.insert(h).second) throw InputError(file, lineNo, "duplicated column '" + h + "' in the header");
      }
      auto starts = [&](const char* a, const char* b, const char* c) {
        return header.size() >= 3 && header[0] == a && header[1] == b && header[2] == c;
      };
      SampleSet::Kind kind;
      if (starts("x", "y", "z"))
        kind = SampleSet::Kind::Points;
      else if (starts("face", "u", "v"))
        kind = SampleSet::Kind::Parameters;
      else
        throw InputError(file, lineNo, "header must start with x,y,z or face,u,v (got '" + s + "')");
      // Each value column is an OpenMesh property, and OpenMesh adds a property by a linear search of the
      // ones it has: 1e6 columns would take hours. No field needs thousands.
      if (header.size() > 3 + kMaxSampleColumns)
        throw InputError(file, lineNo,
                         "header names " + std::to_string(header.size() - 3) + " value columns; at most " +
                             std::to_string(kMaxSampleColumns) + " are read");
      if (header.size() < 4)
        throw InputError(file, lineNo,
                         "header names no value column after " + header[0] + "," + header[1] + "," + header[2]);
      t.emplace(file, kind, lineNo, std::vector<std::string>(header.begin() + 3, header.end()));
      continue;
    }
    if (fields.size() != header.size())
      throw InputError(file, lineNo,
                       "expected " + std::to_string(header.size()) + " fields, got " + std::to_string(fields.size()));
    glm::dvec3 c;
    for (int k = 0; k < 3; ++k)
      c[k] = parseNumber(fields[static_cast<size_t>(k)], header[static_cast<size_t>(k)], file, lineNo);
    if (t->kind() == SampleSet::Kind::Parameters &&
        (c.x != std::floor(c.x) || std::abs(c.x) > std::numeric_limits<int>::max()))
      throw InputError(file, lineNo, "column 'face': not a face index: '" + fields[0] + "'");
    rowValues.clear();
    for (size_t k = 3; k < fields.size(); ++k) rowValues.push_back(parseNumber(fields[k], header[k], file, lineNo));
    t->addRow(c, rowValues, lineNo);
  }
  if (header.empty()) throw InputError(file, 0, "empty sample file (no header row)");
  if (t->size() == 0) throw InputError(file, lineNo, "no sample rows after the header");
  return std::move(*t);
}

SampleSet readSampleTable(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  checkInputFile(path, "not a sample file");
  if (ext == ".ply") return readPlySampleTable(path);
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open sample file");
  return readSampleTable(in, path);
}

void placeSamples(SampleSet& samples, const SurfaceModel& model, std::vector<std::string>* warnings) {
  SampleSet::Mesh& m = samples.mesh();
  // "vertex I: " before a message about a PLY row (no line to name), nothing for CSV rows.
  auto row = [&](std::size_t i) { return samples.line(i) == 0 ? "vertex " + std::to_string(i) + ": " : std::string(); };
  const double size = sampledModelSize(model);
  const double far = 0.01 * (size > 0.0 ? size : 1.0);
  int farCount = 0;
  auto place = [&](std::size_t i, const SurfaceLocation& at, const glm::dvec3& surface, double distance) {
    const OpenMesh::VertexHandle vh = vertex(i);
    m.points.property(m.face, vh) = at.face;
    m.points.property(m.u, vh) = at.u;
    m.points.property(m.v, vh) = at.v;
    m.points.property(m.surfacePoint, vh) = OpenMesh::Vec3d(surface.x, surface.y, surface.z);
    m.points.property(m.distance, vh) = distance;
    if (distance > far && warnings && ++farCount <= 5) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6g", distance);
      const std::string line = samples.line(i) > 0 ? ":" + std::to_string(samples.line(i)) : std::string();
      warnings->push_back(samples.file() + line + ": " + row(i) +
                          "warning: sample projected onto the surface from distance " + buf);
    }
  };
  const std::size_t n = samples.size();
  if (samples.kind() == SampleSet::Kind::Parameters) {
    // Parameter rows: CSV (face,u,v) lie on the surface; a placed PLY's points keep their distance.
    for (size_t i = 0; i < n; ++i) {
      const SurfaceLocation at = samples.location(i);
      if (at.face < 0 || at.face >= static_cast<int>(model.faces.size()))
        throw InputError(samples.file(), samples.line(i),
                         row(i) + "face " + std::to_string(at.face) + " out of range (model has " +
                             std::to_string(model.faces.size()) + " faces)");
      const ModelFace& f = model.faces[static_cast<size_t>(at.face)];
      if (!f.domain.contains(at.u, at.v))
        throw InputError(samples.file(), samples.line(i),
                         row(i) + "(u,v) outside face " + std::to_string(at.face) + "'s domain");
      const glm::dvec3 s = f.surface->evaluate(at.u, at.v).p;
      if (!m.hasPoints) m.points.point(vertex(i)) = OpenMesh::Vec3d(s.x, s.y, s.z);
      place(i, at, s, glm::distance(samples.point(i), s));
    }
  } else {
    const ClosestPointFinder finder(model);
    for (size_t i = 0; i < n; ++i) {
      const std::optional<ClosestPoint> cp = finder.find(samples.point(i));
      if (!cp) throw InputError(samples.file(), samples.line(i), "the model has no face to project samples onto");
      place(i, cp->location, cp->point, cp->distance);
    }
  }
  if (warnings && farCount > 5)
    warnings->push_back(samples.file() + ": warning: " + std::to_string(farCount - 5) +
                        " more samples projected from farther than " + std::to_string(far));
  m.placed = true;
}

std::vector<SurfaceDatum> sampleData(const SampleSet& samples, const std::string& column) {
  const std::vector<double>& values = samples.values(samples.column(column));
  if (!samples.placed()) throw std::logic_error("sampleData: the samples are not placed");
  std::vector<SurfaceDatum> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = {samples.location(i), samples.surfacePoint(i), values[i]};
  return out;
}

}  // namespace ab
