#pragma once
// Sample files: scattered measurements for the non-geometric attributes. A CSV file with a header row,
// either `x,y,z,NAME1[,NAME2...]` (points in space, projected onto the model with the closest-point query)
// or `face,u,v,NAME1,...` (points in a face's native parameters). Each further column is one attribute.
// Blank lines and lines starting with '#' are skipped. Bad input throws InputError naming file and line.
// PLY point sets (vertex x,y,z plus scalar properties) are sample files too.
#include "geometry/sample_field.h"
#include "geometry/surface_model.h"

#include <istream>
#include <string>
#include <vector>

namespace ab {

struct SampleTable {
  enum class Kind { Points, Parameters };
  std::string file;
  Kind kind = Kind::Points;
  int headerLine = 1;                       // 1-based line of the header row
  std::vector<std::string> columns;         // value column names, in file order
  std::vector<glm::dvec3> coords;           // x,y,z or (face,u,v) per row
  std::vector<std::vector<double>> values;  // values[column][row]
  std::vector<int> lines;                   // 1-based file line of each row
};

SampleTable readSampleTable(std::istream& in, const std::string& file);
// By extension: .ply is a PLY point set (readPlySampleTable), anything else CSV.
SampleTable readSampleTable(const std::string& path);
// A PLY point set (ASCII or binary), read with OpenMesh's PLY reader: vertex x, y, z are the points (projected
// like CSV points) and every further scalar vertex property (any PLY number type) is a value column; faces,
// if any, are ignored. Coordinates pass through OpenMesh's reader in float precision. Errors name the file,
// the vertex index and, for ASCII files, the line.
SampleTable readPlySampleTable(const std::string& path);

// The samples of one column placed on the model: points are projected (closest point), parameter rows are
// checked against the face's domain and evaluated. A point farther from the model than 1% of the model's
// size adds a warning `FILE:LINE: warning: sample projected from distance D` (at most 5, then a count).
// Throws InputError when the column is missing (the header line) or a parameter row is off the model.
std::vector<SurfaceDatum> placeSamples(const SampleTable& table, const SurfaceModel& model, const std::string& column,
                                       std::vector<std::string>* warnings = nullptr);

}  // namespace ab
