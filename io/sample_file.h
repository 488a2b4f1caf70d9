#pragma once
// Sample files: scattered measurements for the non-geometric attributes. A CSV file with a header row,
// either `x,y,z,NAME1[,NAME2...]` (points in space, projected onto the model with the closest-point query)
// or `face,u,v,NAME1,...` (points in a face's native parameters). Each further column is one attribute.
// Blank lines and lines starting with '#' are skipped. Bad input throws InputError naming file and line.
// PLY point sets (vertex x,y,z plus scalar properties) are sample files too, and a PLY that carries the
// placement properties (written by writeSamplePly) is read as samples already placed at its (face,u,v).
#include "geometry/fields/sample_field.h"
#include "geometry/model/surface_model.h"

#include <istream>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace ab {

// The vertex properties of a placed sample set in a PLY file: the face index (int), the face's native
// parameters (double; not "u"/"v", which OpenMesh's PLY reader takes for texture coordinates) and the
// distance from the sample's point to its place on the surface (double).
// At most this many value columns (CSV) or vertex properties besides x, y, z (PLY) are read.
inline constexpr std::size_t kMaxSampleColumns = 4096;
inline constexpr const char* kSampleFaceProperty = "face";
inline constexpr const char* kSampleUProperty = "face_u";
inline constexpr const char* kSampleVProperty = "face_v";
inline constexpr const char* kSampleDistanceProperty = "distance";

// The loaded samples, kept as an OpenMesh vertex-only mesh (io/sample_mesh.h, private to io): the vertex
// point is the sample's point in space, one double vertex property per value column, and once placed
// (placeSamples) the properties face, face_u, face_v and distance, which writeSamplePly writes with
// OpenMesh's PLY writer. No OpenMesh type appears in this header.
class SampleSet {
 public:
  enum class Kind { Points, Parameters };  // rows given as x,y,z or as (face,u,v)
  struct Mesh;

  SampleSet(std::string file, Kind kind, int headerLine, std::vector<std::string> columns);
  ~SampleSet();
  SampleSet(SampleSet&&) noexcept;
  SampleSet& operator=(SampleSet&&) noexcept;

  const std::string& file() const;
  Kind kind() const;
  int headerLine() const;  // 1-based line of the CSV header row; 0 for PLY
  const std::vector<std::string>& columns() const;
  // The index of a value column; throws InputError at the header line naming the columns there are.
  std::size_t column(const std::string& name) const;
  std::size_t size() const;

  // Row i as read: (x, y, z), or (face, u, v) for parameter rows.
  glm::dvec3 coordinates(std::size_t i) const;
  const std::vector<double>& values(std::size_t column) const;
  int line(std::size_t i) const;  // 1-based file line of row i; 0 for PLY

  // After placeSamples: where row i lies on the model, the surface point there, and the distance from
  // the row's point in space to it (0 for parameter rows of a CSV file).
  bool placed() const;
  SurfaceLocation location(std::size_t i) const;
  glm::dvec3 point(std::size_t i) const;  // the row's point in space (the vertex point)
  glm::dvec3 surfacePoint(std::size_t i) const;
  double distance(std::size_t i) const;

  // Appends a row (readers): `values` holds one number per value column.
  void addRow(const glm::dvec3& coordinates, std::span<const double> values, int line);

  Mesh& mesh();
  const Mesh& mesh() const;

 private:
  std::unique_ptr<Mesh> mesh_;
};

SampleSet readSampleTable(std::istream& in, const std::string& file);
// By extension: .ply is a PLY point set (readPlySampleTable), anything else CSV.
SampleSet readSampleTable(const std::string& path);
// A PLY point set (ASCII or binary), read with OpenMesh's PLY reader: vertex x, y, z are the points (projected
// like CSV points) and every further scalar vertex property (any PLY number type) is a value column; faces,
// if any, are ignored. When the vertices carry int `face` and double `face_u`, `face_v` (a file of
// writeSamplePly) they are parameter rows at those places, and `distance` is not a value column. Coordinates
// pass through OpenMesh's reader in float precision. Errors name the file, the vertex index and, for ASCII
// files, the line.
SampleSet readPlySampleTable(const std::string& path);

// Places every row on the model: points are projected (closest point), parameter rows are checked against
// the face's domain and evaluated. A point farther from the model than 1% of the model's size (also a
// placed PLY row's point from its place) adds a warning `FILE:LINE: warning: sample projected onto the
// surface from distance D` (PLY: `FILE: vertex I: warning: ...`; at most 5, then a count). Throws InputError
// when a parameter row is off the model.
void placeSamples(SampleSet& samples, const SurfaceModel& model, std::vector<std::string>* warnings = nullptr);

// The placed samples of one value column, as SampleField takes them. Throws InputError when the column is
// missing (at the header line).
std::vector<SurfaceDatum> sampleData(const SampleSet& samples, const std::string& column);

// Writes a placed sample set as a PLY point set with OpenMesh's PLY writer (binary little-endian, or ASCII
// with 17 significant digits): x, y, z (float, as OpenMesh writes points), one double property per value
// column, then face, face_u, face_v and distance. Atomic (io/atomic_file.h). Throws InputError naming the
// sample file's header when a value column has the name of a placement property, and naming `path` when it
// cannot be written.
void writeSamplePly(const SampleSet& samples, const std::string& path, bool ascii = false);

}  // namespace ab
