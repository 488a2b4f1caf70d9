#include "app/scene_fields.h"

#include "base/input_error.h"
#include "geometry/fields/reference_distance.h"
#include "geometry/fields/sample_field.h"
#include "geometry/model/attributes.h"
#include "io/sample_file.h"

#include <algorithm>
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

namespace {

// A surface attribute with its entry's parameters, as a field: an exact evaluation at the location.
class EntryField : public ScalarField {
 public:
  EntryField(const SurfaceModel& model, Attribute attribute, const glm::dvec4& params)
      : attribute_(attribute), params_(params) {
    for (const ModelFace& f : model.faces) faces_.push_back({f.surface, f.domain});
  }
  double evaluate(const SurfaceLocation& where, const glm::dvec3&) const override {
    const auto& [surface, d] = faces_.at(static_cast<std::size_t>(where.face));
    const SurfaceSample s = surface->evaluate(std::clamp(where.u, d.u0, d.u1), std::clamp(where.v, d.v0, d.v1));
    return computeAttributes(s).value(attribute_, params_);
  }

 private:
  std::vector<std::pair<std::shared_ptr<const Surface>, ParamDomain>> faces_;
  Attribute attribute_;
  glm::dvec4 params_;
};

}  // namespace

bool isLabelledEntry(const AttributeSpec& spec) {
  return spec.field < 0 && shared::isSurfaceCode(spec.code) &&
         (spec.code >= shared::kGeometricAttributeCount || spec.name != spec.kind);
}

std::vector<SceneField> labelledEntryFields(const Scene& scene, const SurfaceModel& model) {
  std::vector<SceneField> out;
  for (const AttributeSpec& a : scene.attributes)
    if (isLabelledEntry(a))
      out.push_back({a.name, nullptr, std::make_unique<EntryField>(model, a.attribute, a.params)});
  return out;
}

std::vector<const ScalarField*> fieldPointers(const std::vector<SceneField>& fields) {
  std::vector<const ScalarField*> out;
  for (const SceneField& f : fields) out.push_back(f.field.get());
  return out;
}

}  // namespace ab
