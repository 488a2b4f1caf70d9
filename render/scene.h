#pragma once
// Scene: everything that makes an Attribute Blocks view reproducible, as read from a scene JSON file
// (docs/scene-format.md, docs/scene.schema.json): which surface files and faces, the attributes with their
// ramps and ranges, the kr x kc lens layout, tiling, lens size/phase/crawl, background, lighting,
// overlays, evaluation mode, camera and image size. The scene only names its surface files (relative to
// the scene file); the caller loads them, since render does not read model files.
#include "base/input_error.h"
#include "geometry/model/attributes.h"
#include "kernels/attribute_codes.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ab {

enum class TilingSpace { Parameter, Pixel };
enum class BackgroundMode { Shaded, Attribute, None };
enum class Evaluation { Exact, Interpolated };
// Arithmetic of exact per-pixel evaluation on the GPU (docs/gpu-precision.md); the CPU renderer is double.
enum class Precision { Auto, Float, Double };
enum class RangeKind { Auto, Explicit, Percentile, Minmax };

struct RangeSpec {
  RangeKind kind = RangeKind::Auto;
  double a = 0.0, b = 1.0;  // explicit min/max, or the two percentiles (0..100); unused by auto and minmax
};

struct ColorStop {
  double value = 0.0;  // attribute value
  glm::vec3 color{0.0f};
};

// Attributes that are not surface properties but computed per pixel from the normal and the view
// (kernels/attribute_blocks.h highlightValue): zebra stripes and isophotes.
enum class Highlight { None, Zebra, Isophotes };

// Continuity attributes (geometry/analysis/continuity.h): defined on knot lines and shared edges only, so they are
// drawn as bands on those lines ("continuity" in the scene file), never in a lens.
enum class LineAttribute { None, C1Jump, C2Jump, C3Jump, G1Angle, G2Jump, Multiplicity, Class };

// One entry of "attributes": an attribute of the catalogue (geometry/model/attribute_catalogue.h) with its
// parameters, the label that calls it, and its ramp.
struct AttributeSpec {
  std::string name;  // the entry's label ("label", default the kind's name): the key of layouts, legends, records
  std::string kind;  // the catalogue name ("name" in the file); empty for fields
  int code = shared::kAttrK;  // kernels/attribute_codes.h
  glm::dvec4 params{0.0};     // the catalogue's parameters (RampParams::attributeParams)
  bool limited = false;       // values below `below` take the ramp's lowest colour
  double below = 0.0;
  Attribute attribute = Attribute::K;  // the surface attribute; for highlights and fields a stand-in, not evaluated
  Highlight highlight = Highlight::None;
  LineAttribute line = LineAttribute::None;
  int field = -1;                 // >= 0: a non-geometric attribute, index into Scene::fields
  std::string ramp = "viridis";   // named ramp, or "colors" / "stops" when those keys define it
  std::vector<glm::vec3> colors;  // 2: single (lo..hi), 3: double (lo..center..hi)
  std::vector<ColorStop> stops;   // user-defined multi-stop ramp
  bool diverging = false;
  double center = 0.0;
  bool symmetric = true;  // diverging auto/percentile ranges are made symmetric about center
  RangeSpec range;
  bool logScale = false;
  int steps = 0;  // 0: continuous; N: N bands
};

// What a non-geometric entry of "attributes" is computed from: scattered samples interpolated by
// inverse-distance weighting (`samples`, a CSV or PLY file) or the signed distance to a reference surface
// (`reference`). Paths are as written (relative to the scene file's folder: scenePath resolves them). The
// entry is also an AttributeSpec in Scene::attributes (its ramp, range and lens slot) whose `field` indexes
// this list; the app builds the fields (app/scene_fields.h) and every output evaluates them.
struct FieldSpec {
  std::string name;
  int line = 0;         // line of the entry in the scene file
  std::string samples;  // sample file, or empty
  std::string column;   // value column (default: the name)
  double power = 2.0;
  int neighbours = 0;  // 0: all below 256 samples, else 32
  bool parameterSpace = false;
  std::string reference;  // reference surface file, or empty
  double scale = 1.0;
};

struct CameraSpec {
  bool autoFrame = true;
  double azimuth = 30.0, elevation = 25.0;  // degrees, z up
  double fov = 35.0;                        // vertical, degrees
  double zoom = 1.0;                        // > 1 moves the auto camera closer
  glm::dvec3 eye{0.0}, target{0.0}, up{0.0, 0.0, 1.0};
};

// The light set-ups of the highlight attributes ("highlights" in the scene file).
struct HighlightSpec {
  glm::dvec3 zebraAxis{0.0, 0.0, 1.0};  // direction of the parallel light strips (world, any length)
  int zebraStripes = 8;                 // black-white pairs per half turn of reflected directions
  glm::dvec3 light{1.0, 0.0, 0.0};      // isophotes: light direction (world, any length)
  int isophoteBands = 8;                // bands over N.L in [-1, 1]
};

// The "continuity" section: bands on knot lines and shared edges, coloured by one continuity attribute
// through its ramp (an entry of `attributes`).
struct ContinuityBandSpec {
  int attribute = -1;  // index into Scene::attributes; -1: no bands
  double width = 6.0;  // px
  bool knotLines = true, sharedEdges = true;
  int samples = 129;  // evaluation points per line (the band interpolates linearly between them)
};
inline constexpr double kFieldEdgeDivisions = 100.0;

struct Scene {
  std::string file;                             // the scene file (errors, relative paths)
  std::vector<std::string> surfaces;            // as written: relative to the scene file's folder
  std::vector<int> faces;                       // empty: all faces
  int facesLine = 0;                            // line of "faces" in the file (errors found later name it)
  std::vector<AttributeSpec> attributes;        // every entry of "attributes" in file order: the lens slots
  std::vector<FieldSpec> fields;                // the inputs of the non-geometric entries, in file order
  std::vector<std::vector<int>> cells = {{0}};  // layout: attribute index per cell, -1 blank; [row][column]
  TilingSpace space = TilingSpace::Parameter;
  glm::dvec2 blocks{6.0, 6.0};  // per face (parameter) or block size in px (pixel)
  double lensSize = 0.8;
  glm::dvec2 phase{0.0}, crawl{0.0};  // in cells; crawl in cells per second
  BackgroundMode background = BackgroundMode::Shaded;
  int backgroundAttribute = -1;
  bool lighting = true;
  bool edges = false, spans = false;
  int spanDashes = 0;      // 0: solid span lines; N: N dashes per face side
  int isolines = 0;        // iso lines per face in each direction
  double lineWidth = 1.5;  // px
  Evaluation evaluation = Evaluation::Exact;
  Precision precision = Precision::Auto;
  CameraSpec camera;
  HighlightSpec highlights;
  ContinuityBandSpec continuity;
  int width = 1280, height = 960;
  bool legend = true;
  double tolerance = 0.0;  // tessellation chordal tolerance (0: default)
  int maxTriangles = 2'000'000;
  // Longest tessellation edge in model units; 0: automatic (none, or 1/kFieldEdgeDivisions of the model's
  // size when the scene has non-geometric attributes, which are interpolated from the vertices).
  double maxEdge = 0.0;

  int rows() const { return static_cast<int>(cells.size()); }
  int columns() const { return cells.empty() ? 0 : static_cast<int>(cells[0].size()); }
};

// Parses scene JSON text (// and /* */ comments allowed). `file` names the scene in error messages.
// Throws InputError for malformed JSON, unknown keys, unknown attributes, bad ramps or ranges.
Scene parseScene(const std::string& text, const std::string& file);
// Reads and parses a scene file.
Scene loadScene(const std::string& path);
// The path of surface i relative to the current directory (resolved against the scene's folder).
std::string surfacePath(const Scene& scene, std::size_t i);
// A path written in the scene (a field's samples or reference) relative to the current directory.
std::string scenePath(const Scene& scene, const std::string& written);

}  // namespace ab
