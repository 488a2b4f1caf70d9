#pragma once
// Writers of a Tessellation (and of regular uv grids) for other tools: PLY for mesh viewers, VTU for
// ParaView / VTK, CSV for scripts. Stream writers take any std::ostream (tests need no files); the path
// writers go through writeStreamAtomically, so an existing output is replaced only on success.
//
// Per-vertex data in both mesh formats: position, the exact unit normal along Su x Sv (NaN where it is
// undefined, e.g. at poles: the data is exact, not smoothed), face, u, v (native parameters, double),
// one float array per attribute, named by its CLI key (K, H, su, ...), and one per non-geometric attribute
// (Tessellation::addField), named by its scene name.
#include "geometry/model/attribute_sampler.h"
#include "geometry/model/attributes.h"
#include "geometry/model/scalar_field.h"
#include "geometry/model/surface_model.h"
#include "geometry/tessellation/tessellation.h"

#include <ostream>
#include <string>
#include <vector>

namespace ab {

enum class ExportFormat { Ply, Vtu, Csv };

// By extension (.ply, .vtu, .csv, any case). Throws InputError naming the path for any other.
ExportFormat exportFormatFromPath(const std::string& path);

// Binary little-endian PLY: vertex properties float x y z nx ny nz, int face, double u v, one float per
// attribute; faces as uchar count + int indices.
void writePly(const Tessellation& t, std::ostream& out);

// VTK XML UnstructuredGrid, raw appended binary (UInt64 headers): Points (Float64), PointData arrays
// Normals (Float64 x3), face (Int32), u, v (Float64), one Float32 array per attribute; triangle cells.
void writeVtu(const Tessellation& t, std::ostream& out);

// A regular nu x nv grid of (u,v) over each face's domain (ends included; nu, nv >= 2), columns
// face,u,v,x,y,z, one per attribute, one per field (evaluated at the grid point) and `inside` (1, or 0 where a trimmed
// face's loops cut the point away; such points are evaluated on the untrimmed surface all the same), every number with
// round-trip precision (NaN as "nan"). Every face has nu x nv rows. Evaluation runs on `threads` threads (0: all),
// through the batch evaluator for plain NURBS faces unless `path` says otherwise (the same numbers either way).
// `progress` (may be null) gets a phase "exporting" counting the grid points written.
void writeGridCsv(const SurfaceModel& model, const std::vector<Attribute>& attributes, int nu, int nv,
                  std::ostream& out, int threads = 0, EvaluationPath path = EvaluationPath::Batch,
                  const std::vector<NamedField>& fields = {}, Progress* progress = nullptr);

void writePlyFile(const Tessellation& t, const std::string& path);
void writeVtuFile(const Tessellation& t, const std::string& path);
void writeGridCsvFile(const SurfaceModel& model, const std::vector<Attribute>& attributes, int nu, int nv,
                      const std::string& path, int threads = 0, const std::vector<NamedField>& fields = {},
                      Progress* progress = nullptr);

}  // namespace ab
