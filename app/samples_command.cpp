// `attrblocks samples`: a scene's (or a surface's) scattered samples placed on the model and written as a
// PLY point set with OpenMesh's writer (io/sample_file.h writeSamplePly): each sample's point, its value
// columns and where it lies on the surface (face, face_u, face_v) with the projected distance. The file is
// itself a sample file: a scene that names it skips the projection.
#include "app/cli_values.h"
#include "app/commands.h"
#include "app/progress_line.h"
#include "app/scene_model.h"
#include "base/file_checks.h"
#include "base/input_error.h"
#include "io/atomic_file.h"
#include "io/sample_file.h"
#include "render/scene.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace ab {
namespace {

struct SamplesOptions {
  std::string input;
  std::string attribute;
  std::string samples;
  std::string output;
  std::string scheme;
  bool ascii = false;
  bool quiet = false;
};

// The sample file of the scene's `samples` entry named `attribute` (without one: the file all its entries
// name, when they name one).
std::string sceneSampleFile(const Scene& scene, const std::string& attribute) {
  std::vector<const FieldSpec*> entries;
  std::string names;
  for (const FieldSpec& f : scene.fields)
    if (!f.samples.empty()) {
      entries.push_back(&f);
      names += (names.empty() ? "" : ", ") + f.name;
    }
  if (entries.empty()) throw InputError(scene.file, 0, "the scene has no attribute with \"samples\"");
  const bool oneFile = std::all_of(entries.begin(), entries.end(),
                                   [&](const FieldSpec* f) { return f->samples == entries[0]->samples; });
  if (attribute.empty()) {
    if (!oneFile)
      throw InputError(
          scene.file, 0,
          "the scene's sample attributes (" + names + ") name different files: choose one with --attribute");
    return scenePath(scene, entries[0]->samples);
  }
  for (const FieldSpec* f : entries)
    if (f->name == attribute) return scenePath(scene, f->samples);
  throw InputError(scene.file, 0,
                   "no attribute '" + attribute + "' with \"samples\" (sample attributes: " + names + ")");
}

void runSamples(const SamplesOptions& o) {
  checkOutputLocation(o.output);
  std::optional<ProgressLine> progress(std::in_place, o.quiet);
  LoadOptions load;
  load.scheme = parseScheme(o.scheme);
  load.progress = progress->progress();
  SurfaceModel model;
  std::string file = o.samples;
  if (isSceneFile(o.input)) {
    const Scene scene = loadScene(o.input);
    if (file.empty()) file = sceneSampleFile(scene, o.attribute);
    model = loadSceneSurfaces(scene, load);
  } else {
    if (file.empty()) throw InputError(o.input, 0, "a surface file needs --samples FILE (a scene names its own)");
    model = loadModel(o.input, load);
  }
  checkInputFile(file, "not a sample file");
  SampleSet samples = readSampleTable(file);
  placeSamples(samples, model, &model.warnings);
  writeSamplePly(samples, o.output, o.ascii);
  progress.reset();
  WarningsOnSuccess warnings;
  warnings.add(model);
  double farthest = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    farthest = std::max(farthest, samples.distance(i));
    sum += samples.distance(i);
  }
  nlohmann::ordered_json j;
  j["samples"] = file;
  j["output"] = o.output;
  j["count"] = samples.size();
  j["rows"] = samples.kind() == SampleSet::Kind::Points ? "points" : "parameters";
  j["columns"] = samples.columns();
  j["max_distance"] = farthest;
  j["mean_distance"] = sum / static_cast<double>(samples.size());
  std::cout << j.dump() << "\n";
}

}  // namespace

void addSamplesCommand(CLI::App& app) {
  auto o = std::make_shared<SamplesOptions>();
  CLI::App* sub = app.add_subcommand(
      "samples", "Place a sample file's points on the surface and write them as a PLY point set (OpenMesh)");
  sub->footer(
      "Reads the sample file (CSV x,y,z,... or face,u,v,..., or a PLY point set) of a scene's \"samples\"\n"
      "attribute (--attribute NAME; not needed when the scene has one), or --samples FILE for a bare surface\n"
      "file, places every sample on the model as render and probe do (closest point for x,y,z rows) and writes\n"
      "a PLY point set with OpenMesh's writer, binary unless --ascii: float x, y, z (the sample's point), one\n"
      "double property per value column, int face, double face_u, face_v (where it lies on the surface, in\n"
      "the face's native parameters) and double distance (from the point to the surface). The PLY is a\n"
      "sample file too: a scene naming it uses its (face, face_u, face_v) without projecting again. Prints\n"
      "one JSON line: count, columns, the largest and mean projected distance. Far samples warn as in render.");
  sub->add_option("input", o->input, "Scene file (.json) or surface file")->required();
  sub->add_option("--attribute", o->attribute, "The scene's \"samples\" attribute whose file to place");
  sub->add_option("--samples", o->samples, "Sample file to place (instead of the scene's)");
  sub->add_option("-o,--output", o->output, "Output PLY file (written atomically)")->required();
  sub->add_flag("--ascii", o->ascii, "Write ASCII PLY (17 significant digits) instead of binary");
  addSchemeOption(*sub, o->scheme);
  addQuietFlag(*sub, o->quiet);
  sub->callback([o] { runSamples(*o); });
}

}  // namespace ab
