#pragma once
// PreparedScene: a Scene bound to its model, ready for either renderer: the tessellation flattened into
// the storage-buffer layouts of kernels/gpu_layout.h (vertices, per-vertex attribute values, triangle indices), the
// per-face data of exact evaluation and span overlays (degrees, knots, homogeneous control points, span
// breaks), the resolved attribute ranges and ramps. Built once; frames differ only in the UniformBlock
// (phase moves with crawl) and the camera.
#include "kernels/gpu_layout.h"
#include "render/attribute_display.h"
#include "render/auto_range.h"
#include "render/scene.h"

#include "geometry/model/scalar_field.h"
#include "geometry/model/surface_model.h"
#include "geometry/tessellation/tessellation.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace ab {

class Progress;
using shared::RenderVertex;

struct PreparedScene {
  Scene scene;
  int slotCount = 0;  // = scene.attributes.size()
  std::vector<RenderVertex> vertices;
  std::vector<float> values;  // slotCount values per vertex
  std::vector<std::uint32_t> indices;
  // Per triangle, the NURBS knot spans (u, v) it lies in (exact evaluation in that span, no per-pixel
  // search; a point on a knot line gets the triangle's one-sided limit), -1 where that is not proven (the
  // fragment searches) or the face is not a NURBS; `trianglesWithoutSpans` counts those of NURBS faces.
  std::vector<glm::ivec2> triangleSpans;
  int trianglesWithoutSpans = 0;
  std::vector<shared::FaceParams> faces;
  std::vector<float> breaks;
  std::vector<double> knots;
  std::vector<glm::dvec4> controlPoints;
  // Subdivision faces evaluated through OpenSubdiv's patch table (kernels/patch_eval.h): one PatchFace per
  // visible face (count 0 for the others), their patches, and the faces' surfaces for the C++ evaluator
  // (makeContext: the CPU renderer and picking evaluate them through Bfr).
  std::vector<shared::PatchFace> patchFaces;
  std::vector<shared::SubPatch> subPatches;
  std::vector<int> patchPoints;  // per patch control point, its index into controlPoints (gpu_layout.h)
  std::vector<std::shared_ptr<const Surface>> patchSurfaces;
  glm::dvec3 boundsMin{0.0}, boundsMax{0.0};
  double radius = 0.0;  // largest vertex distance from the bounding-box centre (camera framing)
  // Per attribute slot: its resolved range, a manual one, and from them its ramp (render/attribute_display.h).
  std::vector<AttributeDisplay> displays;
  bool allFacesExact = true;  // every face is evaluated per pixel in exact mode (else per-vertex values there)
  int exactFaces = 0;         // faces evaluated per pixel in exact mode
  int exactDegree = 1;        // largest degree of those (the GL program's loop bound)
  bool exactInFloat = false;  // the scene's precision, "auto" resolved (docs/gpu-precision.md)
  // Continuity bands (Scene::continuity): lines per face (FaceParams::firstBandLine) and their samples of
  // the shown attribute; `bandPolylines` counts the lines drawn as (u,v) polylines (B-rep edges' pcurves,
  // slanted tile edges), each as pieces of up to 16 segments (kernels/gpu_layout.h kBandPolyline).
  std::vector<shared::BandLine> bandLines;
  std::vector<float> bandSamples;
  int bandPolylines = 0;
  // The tessellation's grid per visible face (PrepareOptions::grids reuses them); only with
  // PrepareOptions::keepGrids (four vectors per face: 330 MB for a million faces a render does not need).
  std::vector<FaceGrid> grids;
  // The non-geometric attributes, one per Scene::fields entry (PrepareOptions::fields; not owned): picking
  // evaluates them at the refined location.
  std::vector<const ScalarField*> fields;
};

// Whether float evaluation meets the plan of docs/gpu-precision.md (p99 relative error < 1e-4 above the
// noise floor) for these exact faces and attribute codes: only first-order attributes (the catalogue's
// floatIsEnough: su, sv, n; second
// derivatives and curvatures lose up to 1e-3 in float at umbilics, near poles and on fitted subdivision
// patches) and faces whose knots are well represented in float (largest |knot| over the smallest span
// at most kFloatKnotRatio). `faces`/`knots` as in PreparedScene.
inline constexpr double kFloatKnotRatio = 64.0;
double floatKnotRatio(const std::vector<shared::FaceParams>& faces, const std::vector<double>& knots);
bool floatIsEnough(const std::vector<int>& shownCodes, const std::vector<shared::FaceParams>& faces,
                   const std::vector<double>& knots);

// Options that override the scene (tests use coarse tessellations).
struct PrepareOptions {
  double tolerance = -1.0;  // < 0: the scene's
  int maxTriangles = 0;     // 0: the scene's
  // Tessellate on these grids (an earlier PreparedScene::grids of faces with the same span breaks): the
  // viewer's control point edits keep the triangles, so what did not change stays pixel for pixel.
  const std::vector<FaceGrid>* grids = nullptr;
  // Keep the tessellation's grids in PreparedScene::grids (the viewer, for the next reprepare).
  bool keepGrids = false;
  // The non-geometric attributes of the scene, one per Scene::fields entry (app/scene_fields.h builds
  // them from the sample and reference files); they must outlive the prepared scene.
  std::vector<const ScalarField*> fields;
  // The tessellation's phases, "encoding faces" and "ranges" (base/progress.h); null: not reported.
  Progress* progress = nullptr;
};

// Tessellates the scene's faces of `model`, evaluates the fields at the vertices and resolves ranges.
// Throws InputError for a face index out of range or a log-scale attribute without positive values;
// options.fields must hold one field per Scene::fields entry (CHECK).
PreparedScene prepareScene(const Scene& scene, const SurfaceModel& model, const PrepareOptions& options = {});

// prepareScene step by step, for callers that need less than a render (pickPixels: the exact data of the faces
// under its pixels only, no ranges where nothing is hit). prepareScene is the constructor, encodeFaces() and
// resolveRanges(), and any other order of those gives the same data for what it prepared.
class ScenePreparation {
 public:
  // The tessellation, vertices, values, bounds, the faces' domains and span breaks (every face kFaceInterpolated
  // until encoded) and the continuity bands. Throws as prepareScene. `model` must outlive the preparation.
  ScenePreparation(const Scene& scene, const SurfaceModel& model, const PrepareOptions& options = {});
  ~ScenePreparation();
  ScenePreparation(const ScenePreparation&) = delete;
  ScenePreparation& operator=(const ScenePreparation&) = delete;

  PreparedScene& prepared();
  // The exact evaluation data of these visible faces (each once; null: all, in order) and the triangles' knot
  // spans; call once.
  void encodeFaces(const std::vector<int>* faces = nullptr);
  // Ranges and ramps of every slot; call once. Releases the tessellation (nothing after it reads it), so
  // prepareScene resolves the ranges before it encodes. Throws InputError as prepareScene.
  void resolveRanges();
  PreparedScene take();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Parameters of one frame: viewport size in px and time in seconds (phase = phase + crawl * seconds).
shared::UniformBlock makeUniformBlock(const PreparedScene& prepared, int viewportWidth, int viewportHeight,
                                      double seconds);

// The C++ view of the buffers (for the CPU renderer and tests); `block` must outlive the context.
shared::Context makeContext(const PreparedScene& prepared, const shared::UniformBlock& block);

}  // namespace ab
