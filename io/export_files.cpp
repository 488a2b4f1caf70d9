// The file-path side of the exports: format by extension, atomic writes.
#include "base/input_error.h"
#include "io/atomic_file.h"
#include "io/export_formats.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace ab {

ExportFormat exportFormatFromPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".ply") return ExportFormat::Ply;
  if (ext == ".vtu") return ExportFormat::Vtu;
  if (ext == ".csv") return ExportFormat::Csv;
  throw InputError(path, 0, "unknown output type '" + ext + "' (expected .ply, .vtu or .csv)");
}

void writePlyFile(const Tessellation& t, const std::string& path) {
  writeStreamAtomically(path, [&](std::ostream& out) { writePly(t, out); });
}

void writeVtuFile(const Tessellation& t, const std::string& path) {
  writeStreamAtomically(path, [&](std::ostream& out) { writeVtu(t, out); });
}

void writeGridCsvFile(const SurfaceModel& model, const std::vector<Attribute>& attributes, int nu, int nv,
                      const std::string& path, int threads, const std::vector<NamedField>& fields, Progress* progress) {
  writeStreamAtomically(path, [&](std::ostream& out) {
    writeGridCsv(model, attributes, nu, nv, out, threads, EvaluationPath::Batch, fields, progress);
  });
}

}  // namespace ab
