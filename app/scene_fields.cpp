#include "app/scene_fields.h"

#include "base/input_error.h"
#include "geometry/fields/reference_distance.h"
#include "geometry/fields/sample_field.h"
#include "io/sample_file.h"

#include <filesystem>
#include <map>

namespace ab {

std::vector<SceneField> loadSceneFields(const Scene& scene, const SurfaceModel& model, const LoadOptions& load,
                                        std::vector<std::string>& warnings) {
  std::vector<SceneField> out;
  std::map<std::string, SampleSet> sampleSets;  // by path: entries that share a file project it once
  for (const FieldSpec& f : scene.fields) {
    SceneField sf;
    sf.name = f.name;
    const std::string path = scenePath(scene, f.samples.empty() ? f.reference : f.samples);
    std::error_code missing;  // a symlink loop or special file is left to checkInputFile, with its reason
    if (!std::filesystem::exists(path, missing) && !missing)
      throw InputError(scene.file, f.line, "attribute '" + f.name + "': file '" + path + "' does not exist");
    if (!f.samples.empty()) {
      auto set = sampleSets.find(path);
      if (set == sampleSets.end()) {
        SampleSet samples = readSampleTable(path);
        (void)samples.column(f.column);  // a missing column fails before the projection
        placeSamples(samples, model, &warnings);
        set = sampleSets.emplace(path, std::move(samples)).first;
      }
      IdwOptions opt;
      opt.power = f.power;
      opt.neighbours = f.neighbours;
      opt.space = f.parameterSpace ? IdwSpace::Parameter : IdwSpace::Space;
      sf.field = std::make_unique<SampleField>(sampleData(set->second, f.column), opt);
    } else {
      sf.reference = std::make_unique<SurfaceModel>(loadModel(path, load));
      if (sf.reference->faces.empty()) throw InputError(path, 0, "reference surface has no faces");
      sf.field = std::make_unique<ReferenceDistance>(*sf.reference, f.scale);
    }
    out.push_back(std::move(sf));
  }
  return out;
}

std::vector<const ScalarField*> fieldPointers(const std::vector<SceneField>& fields) {
  std::vector<const ScalarField*> out;
  for (const SceneField& f : fields) out.push_back(f.field.get());
  return out;
}

}  // namespace ab
