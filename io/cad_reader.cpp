#include "io/cad_reader.h"

#include "base/format.h"
#include "base/input_error.h"
#include "io/cad_face.h"
#include "io/cad_topology.h"
#include "io/unconverted_surface.h"

#include <IGESControl_Reader.hxx>
#include <IGESData_BasicEditor.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <Standard_OutOfMemory.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shape.hxx>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <new>
#include <optional>

namespace ab {
namespace {

// A length unit as OpenCASCADE names it for xstep.cascade.unit, and as we print it.
struct LengthUnit {
  const char* occt;
  const char* name;
};

// OCCT's cascade-unit names (the IGES unit flags' names) with the spellings STEP files use.
constexpr struct {
  const char* spelling;
  LengthUnit unit;
} kUnits[] = {
    {"mm", {"MM", "mm"}},          {"millimetre", {"MM", "mm"}},
    {"millimeter", {"MM", "mm"}},  {"m", {"M", "m"}},
    {"metre", {"M", "m"}},         {"meter", {"M", "m"}},
    {"cm", {"CM", "cm"}},          {"centimetre", {"CM", "cm"}},
    {"centimeter", {"CM", "cm"}},  {"km", {"KM", "km"}},
    {"kilometre", {"KM", "km"}},   {"kilometer", {"KM", "km"}},
    {"um", {"UM", "um"}},          {"micrometre", {"UM", "um"}},
    {"micrometer", {"UM", "um"}},  {"micron", {"UM", "um"}},
    {"inch", {"INCH", "inch"}},    {"in", {"INCH", "inch"}},
    {"ft", {"FT", "ft"}},          {"foot", {"FT", "ft"}},
    {"feet", {"FT", "ft"}},        {"mi", {"MI", "mile"}},
    {"mile", {"MI", "mile"}},      {"mil", {"MIL", "mil"}},
    {"uin", {"UIN", "microinch"}}, {"microinch", {"UIN", "microinch"}},
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::optional<LengthUnit> unitFromName(const std::string& name) {
  const std::string n = lower(name);
  for (const auto& u : kUnits)
    if (n == u.spelling) return u.unit;
  return std::nullopt;
}

// OpenCASCADE's readers report through the default messenger, whose printer writes to stdout; stdout is
// our output channel (probe records), so the stream printers go. Errors reach us as return values.
void silenceOcctMessages() {
  static const bool done = [] {
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    return true;
  }();
  (void)done;
}

struct ReadShape {
  TopoDS_Shape shape;
  std::string fileUnit;  // as the file names it
  std::optional<LengthUnit> unit;
  double resolution = 0.0;  // IGES: the file's minimum user-intended resolution (model units); 0: none
};

// Transfers all roots with xstep.cascade.unit set to the file's unit, so OpenCASCADE does not scale the
// geometry to millimetres; the previous value is restored afterwards.
template <class Reader>
TopoDS_Shape transferInUnit(Reader& reader, const std::optional<LengthUnit>& unit, const std::string& path) {
  if (reader.NbRootsForTransfer() <= 0) throw InputError(path, 0, "reader failure: no transferable entities");
  const std::string previous = Interface_Static::CVal("xstep.cascade.unit");
  Interface_Static::SetCVal("xstep.cascade.unit", unit ? unit->occt : "MM");
  reader.TransferRoots();
  Interface_Static::SetCVal("xstep.cascade.unit", previous.c_str());
  if (reader.NbShapes() <= 0)
    throw InputError(path, 0,
                     "reader failure: transfer produced no shape (only B-rep surfaces are read; tessellated-only "
                     "shapes, e.g. AP242 TESSELLATED_SHAPE_REPRESENTATION, are not supported)");
  return reader.OneShape();
}

void checkStatus(IFSelect_ReturnStatus status, const std::string& path, const char* format) {
  if (status == IFSelect_RetDone) return;
  const char* what = status == IFSelect_RetVoid ? "no data" : status == IFSelect_RetError ? "syntax error" : "failed";
  throw InputError(path, 0, std::string("reader failure: ") + format + " reader: " + what);
}

ReadShape readStep(const std::string& path) {
  STEPControl_Reader reader;
  checkStatus(reader.ReadFile(path.c_str()), path, "STEP");
  ReadShape out;
  TColStd_SequenceOfAsciiString lengths, angles, solidAngles;
  reader.FileUnits(lengths, angles, solidAngles);
  if (lengths.Length() > 0) out.fileUnit = lengths.First().ToCString();
  out.unit = unitFromName(out.fileUnit);
  out.shape = transferInUnit(reader, out.unit, path);
  return out;
}

ReadShape readIges(const std::string& path) {
  IGESControl_Reader reader;  // registers the read.iges.* parameters on first use
  // Keep B-spline surfaces as written: with the default (1) the IGES reader may remove full-multiplicity
  // knots within its tolerance to raise continuity (IGESConvGeom::IncreaseSurfaceContinuity).
  Interface_Static::SetIVal("read.iges.bspline.continuity", 0);
  checkStatus(reader.ReadFile(path.c_str()), path, "IGES");
  ReadShape out;
  const IGESData_GlobalSection& global = reader.IGESModel()->GlobalSection();
  int flag = global.UnitFlag();
  if (flag == 3 && !global.UnitName().IsNull())
    flag = IGESData_BasicEditor::UnitNameFlag(global.UnitName()->ToCString());
  const char* flagName = IGESData_BasicEditor::UnitFlagName(flag);
  out.fileUnit = flagName && *flagName ? flagName : std::to_string(flag);
  out.unit = unitFromName(out.fileUnit);
  out.shape = transferInUnit(reader, out.unit, path);
  out.resolution = global.Resolution();
  return out;
}

std::string joinCounts(const std::map<std::string, int>& counts) {
  std::string s;
  for (const auto& [type, n] : counts) s += (s.empty() ? "" : ", ") + type + " " + std::to_string(n);
  return s;
}

}  // namespace

bool isCadExtension(const std::string& ext) {
  return ext == ".igs" || ext == ".iges" || ext == ".stp" || ext == ".step";
}

SurfaceModel readCadFileInProcess(const std::string& path) {
  silenceOcctMessages();
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  const bool iges = ext == ".igs" || ext == ".iges";
  if (!iges && ext != ".stp" && ext != ".step") throw InputError(path, 0, "not an IGES or STEP file name");
  ReadShape read;
  try {
    read = iges ? readIges(path) : readStep(path);
  } catch (const Standard_OutOfMemory&) {
    throw std::bad_alloc();
  } catch (const Standard_Failure& e) {
    throw InputError(path, 0, std::string("reader failure: ") + e.GetMessageString());
  }

  SurfaceModel model;
  model.source = path;
  model.lengthUnit = read.unit ? read.unit->name : "mm";
  model.properties.emplace_back("format", iges ? "IGES" : "STEP");
  if (read.unit)
    model.properties.emplace_back("file unit", read.fileUnit + " (kept, coordinates not scaled)");
  else
    model.properties.emplace_back("file unit", (read.fileUnit.empty() ? "none" : "'" + read.fileUnit + "' unknown") +
                                                   std::string(", converted to mm by OpenCASCADE"));
  std::map<std::string, int> types;
  int angular = 0;
  std::string skipped, firstSkip;
  int skippedCount = 0;
  std::vector<TopoDS_Face> faces = cad::shapeFaces(read.shape);
  if (iges) {
    // Trimmed IGES surfaces rarely share edges: sew them as CAD viewers do (docs/cad-import.md).
    const cad::SewingTolerance tolerance = cad::sewingTolerance(read.shape, read.resolution);
    const cad::EdgeSharing before = cad::countSharedEdges(faces);
    faces = cad::sewFaces(faces, tolerance.value);
    char buf[160];
    std::snprintf(buf, sizeof buf, "tolerance %g (%s), shared edges before %d", tolerance.value,
                  tolerance.source.c_str(), before.shared);
    model.properties.emplace_back("sewing", buf);
  }
  const cad::EdgeSharing sharing = cad::countSharedEdges(faces);
  model.properties.emplace_back(
      "shared edges", std::to_string(sharing.shared) + " of " + std::to_string(sharing.total) +
                          " edges bound two faces (seams of one face: " + std::to_string(sharing.seams) + ")");
  std::vector<bool> converted;
  for (const TopoDS_Face& face : faces) {
    const int index = static_cast<int>(model.faces.size());
    cad::FaceConversion c = cad::convertFace(face);
    ++types[c.type];
    angular += c.angular;
    c.face.name = c.type;
    converted.push_back(c.face.surface != nullptr);
    if (!c.face.surface) {
      model.warnings.push_back("warning: " + path + ": face " + std::to_string(index) + " (" + c.type +
                               ") skipped: " + c.skipReason);
      c.face.surface = std::make_shared<UnconvertedSurface>(c.face.domain);
      c.face.trims.clear();
      if (skipped.empty()) firstSkip = "face " + std::to_string(index) + " (" + c.type + "): " + c.skipReason;
      skipped += (skipped.empty() ? "" : ", ") + std::to_string(index);
      ++skippedCount;
    }
    model.faces.push_back(std::move(c.face));
  }
  if (model.faces.empty()) throw InputError(path, 0, "reader failure: the file holds no faces");
  // Nothing to draw, measure or export: one line with the first cause instead of NaN boxes and empty files.
  if (skippedCount == static_cast<int>(model.faces.size()))
    throw InputError(path, 0,
                     "no face could be converted: " + firstSkip +
                         (skippedCount > 1 ? " (and " + countOf(skippedCount - 1, "more face") + ")" : ""));
  cad::buildEdgeTopology(faces, converted, cad::edgeSampleDeflection(faces), model);
  model.properties.emplace_back("surface types", joinCounts(types));
  if (angular > 0)
    model.properties.emplace_back("angular parameters",
                                  std::to_string(angular) + " faces keep native angles through the half-angle map");
  if (skippedCount > 0)
    model.properties.emplace_back("skipped faces", std::to_string(skippedCount) + " (faces " + skipped +
                                                       "; placeholders that evaluate to NaN, reasons on stderr)");
  return model;
}

}  // namespace ab
