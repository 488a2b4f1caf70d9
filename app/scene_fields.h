#pragma once
// The non-geometric attributes of a scene, made ready to evaluate on its model: each `samples` entry read
// from its CSV file, placed on the model and turned into an IDW field; each `reference` entry's surface
// file loaded (any supported type) into a signed-distance field. Owns the reference models.
#include "geometry/model/scalar_field.h"
#include "geometry/model/surface_model.h"
#include "io/model_loader.h"
#include "render/scene.h"

#include <memory>
#include <string>
#include <vector>

namespace ab {

struct SceneField {
  std::string name;
  std::unique_ptr<SurfaceModel> reference;  // reference fields only; outlives `field`
  std::unique_ptr<ScalarField> field;
};

// Throws InputError for a missing or bad sample or reference file (naming that file and line). Warnings
// (samples far from the surface) go to `warnings`, one line each.
std::vector<SceneField> loadSceneFields(const Scene& scene, const SurfaceModel& model, const LoadOptions& load,
                                        std::vector<std::string>& warnings);

// The surface entries of a scene that the probe record does not hold (geometry/model/attribute_catalogue.h:
// the attributes past the record's su .. k2, and any entry with a label of its own): `probe`, `pick` and
// `export` print them under their labels, after the record, as they do the fields.
bool isLabelledEntry(const AttributeSpec& spec);
// Those entries as fields that evaluate the surface at a location (the model's faces are shared, not copied),
// in scene order.
std::vector<SceneField> labelledEntryFields(const Scene& scene, const SurfaceModel& model);

// The fields as PrepareOptions::fields and the exports take them.
std::vector<const ScalarField*> fieldPointers(const std::vector<SceneField>& fields);

}  // namespace ab
