#include "render/prepared_scene.h"

#include "base/check.h"
#include "base/format.h"
#include "base/free_memory.h"
#include "base/progress.h"
#include "render/ramps.h"
#include "render/range_samples.h"
#include "render/scene_bands.h"
#include "render/visible_triangles.h"

#include "geometry/analysis/continuity.h"
#include "geometry/model/attribute_catalogue.h"
#include "geometry/model/attribute_sampler.h"
#include "geometry/model/attributes.h"
#include "geometry/model/gpu_encoding.h"
#include "geometry/model/model_size.h"
#include "geometry/tessellation/tessellation.h"
#include "kernels/nurbs_eval.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

namespace ab {

namespace {

// The B-rep edges of the model for the visible faces: each use renumbered to its face's visible index, uses
// on hidden faces dropped and the visible faces' loop entries pointing at the renumbered uses, so the
// tessellation meshes CAD faces through their shared edges and the continuity bands find them.
void keepVisibleEdges(const SurfaceModel& model, const std::vector<int>& visibleIndex, SurfaceModel& visible) {
  visible.edges = model.edges;
  std::vector<std::vector<int>> useIndex(model.edges.size());
  for (std::size_t e = 0; e < model.edges.size(); ++e) {
    std::vector<EdgeUse>& uses = visible.edges[e].uses;
    std::vector<EdgeUse> kept;
    for (EdgeUse& u : uses) {
      const int f = u.face >= 0 && u.face < static_cast<int>(visibleIndex.size()) ? visibleIndex[u.face] : -1;
      useIndex[e].push_back(f >= 0 ? static_cast<int>(kept.size()) : -1);
      if (f >= 0) kept.push_back({f, std::move(u.uv)});
    }
    uses = std::move(kept);
  }
  for (ModelFace& face : visible.faces)
    for (std::vector<LoopEdge>& loop : face.boundary)
      for (LoopEdge& le : loop) le.use = useIndex[static_cast<std::size_t>(le.edge)][static_cast<std::size_t>(le.use)];
}

// The faces the scene shows (all when it names none). Throws InputError for an index out of range.
SurfaceModel visibleFaces(const Scene& scene, const SurfaceModel& model) {
  SurfaceModel visible;
  visible.source = model.source;
  if (scene.faces.empty()) {
    visible.faces = model.faces;
    visible.edges = model.edges;
  } else {
    std::vector<int> visibleIndex(model.faces.size(), -1);
    for (int f : scene.faces) {
      if (f < 0 || f >= static_cast<int>(model.faces.size()))
        throw InputError(scene.file, scene.facesLine,
                         "face " + std::to_string(f) + " out of range (the model has " +
                             countOf(static_cast<long long>(model.faces.size()), "face") + ")");
      visibleIndex[static_cast<std::size_t>(f)] = static_cast<int>(visible.faces.size());
      visible.faces.push_back(model.faces[f]);
    }
    keepVisibleEdges(model, visibleIndex, visible);
  }
  return visible;
}

// Where the samples and vertex values of each slot come from: a geometric attribute of the tessellation
// (index into attributes(), also into rangeSamples) or a field (rangeSamples index attributes().size() + i).
struct SlotSource {
  std::size_t sample = 0;  // index into rangeSamples' result
  bool field = false;
  std::size_t index = 0;  // into tess.attributes() or tess.fieldNames()
};

const std::vector<float>& slotValues(const Tessellation& tess, const SlotSource& src) {
  return src.field ? tess.fieldValues(src.index) : tess.attributeValues(src.index);
}

// Vertices (position, face, shading normal, (s,t), (u,v)), per-vertex values, bounds and framing radius.
void flattenVertices(const Tessellation& tess, const SurfaceModel& visible, const std::vector<SlotSource>& sources,
                     PreparedScene& out) {
  const std::size_t nv = tess.vertexCount();
  out.vertices.resize(nv);
  out.values.resize(nv * static_cast<std::size_t>(out.slotCount));
  out.boundsMin = glm::dvec3(std::numeric_limits<double>::max());
  out.boundsMax = glm::dvec3(-std::numeric_limits<double>::max());
  for (std::size_t i = 0; i < nv; ++i) {
    const int f = tess.faceIds()[i];
    const ParamDomain& d = visible.faces[f].domain;
    const double u = tess.u()[i], v = tess.v()[i];
    const glm::dvec3& p = tess.positions()[i];
    out.boundsMin = glm::min(out.boundsMin, p);
    out.boundsMax = glm::max(out.boundsMax, p);
    RenderVertex& rv = out.vertices[i];
    rv.position = glm::vec3(p);
    rv.face = f;
    rv.normal = tess.shadingNormals()[i];
    rv.st = glm::vec2(static_cast<float>((u - d.u0) / (d.u1 - d.u0)), static_cast<float>((v - d.v0) / (d.v1 - d.v0)));
    rv.uv = glm::vec2(static_cast<float>(u), static_cast<float>(v));
    for (int s = 0; s < out.slotCount; ++s) out.values[i * out.slotCount + s] = slotValues(tess, sources[s])[i];
  }
  out.indices = tess.triangles();
  const glm::dvec3 centre = 0.5 * (out.boundsMin + out.boundsMax);
  for (const glm::dvec3& p : tess.positions()) out.radius = std::max(out.radius, glm::length(p - centre));
}

// One face's FaceParams (kind kFaceInterpolated until encodeExact) and an empty PatchFace: its domain and span
// breaks for the overlay, from the tessellation's grid.
void addFaceBreaks(const ModelFace& face, const FaceGrid& g, PreparedScene& out) {
  shared::FaceParams fp{};
  const ParamDomain& d = face.domain;
  fp.u0 = static_cast<float>(d.u0);
  fp.u1 = static_cast<float>(d.u1);
  fp.v0 = static_cast<float>(d.v0);
  fp.v1 = static_cast<float>(d.v1);
  fp.firstBreakU = static_cast<int>(out.breaks.size());
  for (std::size_t i = 0; i < g.u.size(); ++i)
    if (g.uIsBreak[i]) out.breaks.push_back(static_cast<float>(g.u[i]));
  fp.breakCountU = static_cast<int>(out.breaks.size()) - fp.firstBreakU;
  fp.firstBreakV = static_cast<int>(out.breaks.size());
  for (std::size_t i = 0; i < g.v.size(); ++i)
    if (g.vIsBreak[i]) out.breaks.push_back(static_cast<float>(g.v[i]));
  fp.breakCountV = static_cast<int>(out.breaks.size()) - fp.firstBreakV;
  fp.kind = shared::kFaceInterpolated;
  out.faces.push_back(fp);
  out.patchFaces.push_back({0, 0, 0, 0});
  out.patchSurfaces.push_back(nullptr);
}

// What visible face f's surface kind encodes for exact evaluation (Surface::encodeForGpu: a NURBS, OpenSubdiv
// patches, or nothing: per-vertex values), with the kind's tag, into its FaceParams and PatchFace.
void encodeExact(const ModelFace& face, std::size_t f, GpuEncodingCache& cache, PreparedScene& out) {
  shared::FaceParams& fp = out.faces[f];
  shared::PatchFace& pf = out.patchFaces[f];
  pf = {static_cast<int>(out.subPatches.size()), 0, 0, 0};
  GpuFaceEncoder encoder{out.knots, out.controlPoints, out.subPatches, out.patchPoints, fp, pf, cache};
  fp.kind = face.surface->encodeForGpu(face.domain, encoder);
  out.patchSurfaces[f] = fp.kind == shared::kFacePatches ? face.surface : nullptr;
  if (shared::nurbsBasedFace(fp.kind)) out.exactDegree = std::max({out.exactDegree, fp.degreeU, fp.degreeV});
  if (fp.kind != shared::kFaceInterpolated)
    out.exactFaces += 1;
  else
    out.allFacesExact = false;
}

// The C++ evaluator of patch faces (shared::Context::evaluatePatchFace): the face's surface (SubdivFace: its
// patch table through Far::PatchMap).
bool evaluatePatchSurface(const void* user, int face, double u, double v, shared::SurfaceDerivs& s) {
  const auto& surfaces = *static_cast<const std::vector<std::shared_ptr<const Surface>>*>(user);
  const Surface* surface = surfaces[static_cast<std::size_t>(face)].get();
  if (!surface || !surface->coversParameter(u, v)) return false;
  const SurfaceSample r = surface->evaluate(u, v);
  s.p = r.p;
  s.su = r.su;
  s.sv = r.sv;
  s.suu = r.suu;
  s.suv = r.suv;
  s.svv = r.svv;
  return true;
}

// Ranges (render/auto_range.h) from samples of what a picture can show, and the ramps over them. Continuity
// attributes take theirs from the values along the band lines.
void resolveRanges(const Scene& scene, const SurfaceModel& visible, const Tessellation& tess,
                   const std::vector<SlotSource>& sources, const std::vector<ContinuityProfile>& profiles,
                   Progress* progress, PreparedScene& out) {
  // Only the faces on the outside of the model set automatic ranges; a see-through picture (background none)
  // shows all.
  const glm::dvec3 centre = 0.5 * (out.boundsMin + out.boundsMax);
  std::optional<ProgressPhase> visibility(std::in_place, progress, "ranges: visible faces", 0);
  const std::vector<std::uint8_t> inView =
      scene.background == BackgroundMode::None
          ? std::vector<std::uint8_t>{}
          : visibleTriangles(tess.positions(), tess.triangles(), centre, out.radius, &tess.faceIds());
  visibility.reset();
  const std::vector<std::vector<WeightedValue>> samples =
      rangeSamples(visible, tess, inView, kMaxRangeCentroids, progress);
  const double modelSize = glm::length(out.boundsMax - out.boundsMin);
  for (int s = 0; s < out.slotCount; ++s) {
    const AttributeSpec& spec = scene.attributes[s];
    std::vector<WeightedValue> lineSamples;
    if (spec.line != LineAttribute::None)
      for (const ContinuityProfile& p : profiles)
        for (std::size_t i = 0; i < p.values.size(); ++i)
          lineSamples.push_back({lineAttributeValue(spec.line, p, i), 1.0});
    const bool onLines = spec.line != LineAttribute::None;
    const int code = rampAttributeCode(spec);
    AttributeDisplay& d = out.displays.emplace_back();
    d.resolved = resolveAttributeRange(spec, onLines ? lineSamples : samples[sources[s].sample],
                                       attributeNoiseFloor(code, modelSize), scene.file,
                                       attributeFlatFloor(code, modelSize), attributeInfiniteAbove(code, modelSize));
    if (spec.highlight != Highlight::None) {
      // Highlights are computed per fragment, fract(...) in [0, 1) on any curved part, and have no samples of
      // their own (their stand-in attribute's said nothing about them: a [0, 1] zebra got an above-range
      // cap): values lie beyond exactly the part of [0, 1) the range leaves out.
      d.resolved.extendLow = d.resolved.lo > 0.0;
      d.resolved.extendHigh = d.resolved.hi < 1.0;
    }
  }
}

// The knot spans (u, v) of each triangle of a NURBS face (PreparedScene::triangleSpans): the span of the
// triangle's (u,v) centroid, mapped to NURBS parameters as the fragment stage maps them, kept only where all
// three corners lie in it (closed, up to 1e-6 of the span's scale for the float tangents of the half-angle
// maps), else -1 (the fragment searches). The tessellation makes every knot line a chain of mesh edges (the
// face grids copy every break; B-rep faces constrain the knot lines in CGAL), so no triangle should straddle
// a span; this checks it per triangle instead of relying on it. Other faces: -1 (unused).
// The tessellation's per-vertex face and native parameters, what computeTriangleSpans reads of it (kept apart so the
// tessellation can go before the faces are encoded).
struct VertexParams {
  std::vector<std::int32_t> face;
  std::vector<double> u, v;
};

void computeTriangleSpans(const VertexParams& tess, PreparedScene& out) {
  const std::size_t nt = out.indices.size() / 3;
  out.triangleSpans.assign(nt, glm::ivec2(-1));
  out.trianglesWithoutSpans = 0;
  const double* knots = out.knots.data();
  // One direction: native corner parameters -> the span index or -1.
  auto span = [knots](int firstMap, int mapCount, int firstKnot, int p, int count, const double(&t)[3]) {
    double ds = 0.0, dds = 0.0, m[3];
    for (int c = 0; c < 3; ++c) m[c] = shared::mapParameter(knots, firstMap, mapCount, t[c], ds, dds);
    const double centroid = shared::mapParameter(knots, firstMap, mapCount, (t[0] + t[1] + t[2]) / 3.0, ds, dds);
    const int s = shared::findSpan(knots, firstKnot, p, count - 1, centroid);
    const double lo = knots[firstKnot + s], hi = knots[firstKnot + s + 1];
    const double tol = 1e-6 * std::max({std::abs(lo), std::abs(hi), hi - lo});
    for (double x : m)
      if (!(x >= lo - tol && x <= hi + tol)) return -1;
    return s;
  };
  for (std::size_t t = 0; t < nt; ++t) {
    const std::uint32_t* tri = out.indices.data() + 3 * t;
    const shared::FaceParams& fp = out.faces[static_cast<std::size_t>(tess.face[tri[0]])];
    if (!shared::nurbsBasedFace(fp.kind)) continue;
    const double u[3] = {tess.u[tri[0]], tess.u[tri[1]], tess.u[tri[2]]};
    const double v[3] = {tess.v[tri[0]], tess.v[tri[1]], tess.v[tri[2]]};
    glm::ivec2& r = out.triangleSpans[t];
    r.x = span(fp.firstMapU, fp.mapCountU, fp.firstKnotU, fp.degreeU, fp.countU, u);
    r.y = span(fp.firstMapV, fp.mapCountV, fp.firstKnotV, fp.degreeV, fp.countV, v);
    if (r.x < 0 || r.y < 0) out.trianglesWithoutSpans += 1;
  }
  if (out.triangleSpans.empty()) out.triangleSpans.emplace_back(-1);  // storage buffers may not be empty
}

}  // namespace

namespace {

// Where each slot's values come from, and the geometric attributes the tessellation evaluates, in slot order.
struct SlotPlan {
  std::vector<Attribute> attributes;
  std::vector<glm::dvec4> params;  // of each attribute
  std::vector<int> codes;          // of every slot
  std::vector<SlotSource> sources;
};

SlotPlan planSlots(const Scene& scene) {
  SlotPlan plan;
  for (const AttributeSpec& a : scene.attributes) {
    if (a.field >= 0) {
      plan.sources.push_back({0, true, static_cast<std::size_t>(a.field)});
    } else {
      plan.sources.push_back({plan.attributes.size(), false, plan.attributes.size()});
      plan.attributes.push_back(a.attribute);
      plan.params.push_back(a.params);
    }
    plan.codes.push_back(rampAttributeCode(a));
  }
  for (SlotSource& src : plan.sources)
    if (src.field) src.sample = plan.attributes.size() + src.index;
  return plan;
}

// The visible faces' tessellation with the slots' geometric attributes and the scene's fields at its vertices.
// CAD faces are meshed through their shared B-rep edges, as `export` does: neighbouring faces share the
// boundary points, so the picture has no cracks between trimmed faces. The mesh boundary is the edges'
// discretisation, within the chordal tolerance of the trim polylines; the picker accepts refined points
// of a boundary triangle that lie between the two (Picker::pick).
Tessellation tessellateScene(const Scene& scene, const SurfaceModel& visible, const SlotPlan& slots,
                             const PrepareOptions& options) {
  TessellationOptions topt;
  topt.edges = false;  // the picture and the picker read triangles only
  topt.attributeParams = slots.params;
  topt.chordalTolerance = options.tolerance >= 0.0 ? options.tolerance : scene.tolerance;
  topt.maxTriangles = static_cast<std::size_t>(options.maxTriangles > 0 ? options.maxTriangles : scene.maxTriangles);
  topt.grids = options.grids;
  topt.progress = options.progress;
  topt.maxEdgeLength = scene.maxEdge;
  if (scene.maxEdge == 0.0 && !scene.fields.empty())
    topt.maxEdgeLength = sampledModelSize(visible) / kFieldEdgeDivisions;
  std::optional<Tessellation> tessellation;
  try {
    tessellation.emplace(visible, slots.attributes, topt);
  } catch (const GeometryError& e) {
    throw InputError(scene.file, 0, tessellationRefusal(e));
  }
  for (std::size_t i = 0; i < scene.fields.size(); ++i)
    tessellation->addField(scene.fields[i].name, *options.fields[i], scene.faces);
  return std::move(*tessellation);
}

// Positions go to the GPU and to Embree as floats, and the camera frames the bounds: a control point at
// 1e300 would give infinite vertices and rays (Embree asserts on them), so such models are refused here.
void checkFloatSafe(const Scene& scene, const PreparedScene& out) {
  constexpr double kFloatSafe = 1e30;
  // No finite vertex at all (every face a hole, or a model so small that nothing is left): empty bounds,
  // which would read as coordinates of 1.8e308 below.
  if (!(out.boundsMin.x <= out.boundsMax.x))
    throw InputError(scene.file, 0,
                     "nothing to draw: the tessellation has no triangles (every face a hole, or the model below "
                     "the renderers' single-precision resolution)");
  const double extent = std::max({std::abs(out.boundsMin.x), std::abs(out.boundsMin.y), std::abs(out.boundsMin.z),
                                  std::abs(out.boundsMax.x), std::abs(out.boundsMax.y), std::abs(out.boundsMax.z)});
  if (!(extent <= kFloatSafe && out.radius <= kFloatSafe)) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "the surface reaches coordinates of %.3g, beyond the 1e30 that the renderers' "
                  "single-precision positions hold",
                  extent);
    throw InputError(scene.file, 0, buf);
  }
}

// Storage buffers may not be empty.
void padEmptyBuffers(PreparedScene& out) {
  if (out.bandLines.empty()) out.bandLines.push_back({});
  if (out.bandSamples.empty()) out.bandSamples.push_back(0.0f);
  if (out.breaks.empty()) out.breaks.push_back(0.0f);
  if (out.knots.empty()) out.knots.push_back(0.0);
  if (out.controlPoints.empty()) out.controlPoints.emplace_back(0.0);
  if (out.subPatches.empty()) out.subPatches.push_back({});
  if (out.patchPoints.empty()) out.patchPoints.push_back(0);
}

}  // namespace

// What the steps after the constructor need of the first.
struct ScenePreparation::Impl {
  Scene scene;
  PrepareOptions options;
  // The scene's faces: the caller's model itself when the scene shows all of them (no copy of a million faces),
  // else ownVisible, the listed faces.
  SurfaceModel ownVisible;
  const SurfaceModel* visible = nullptr;
  SlotPlan slots;
  std::optional<Tessellation> tess;  // until the ranges are resolved (about 260 bytes a vertex)
  VertexParams vertexParams;         // the triangle spans' share of it
  std::vector<ContinuityProfile> profiles;
  GpuEncodingCache encodingCache;
  PreparedScene out;
};

ScenePreparation::ScenePreparation(const Scene& scene, const SurfaceModel& model, const PrepareOptions& options)
    : impl_(std::make_unique<Impl>()) {
  CHECK_EQ(options.fields.size(), scene.fields.size());  // one field per non-geometric attribute of the scene
  CHECK(std::find(options.fields.begin(), options.fields.end(), nullptr) == options.fields.end());
  Impl& m = *impl_;
  m.scene = scene;
  m.options = options;
  PreparedScene& out = m.out;
  out.scene = scene;
  out.slotCount = static_cast<int>(scene.attributes.size());
  out.fields = options.fields;
  if (scene.faces.empty()) {
    m.visible = &model;
  } else {
    m.ownVisible = visibleFaces(scene, model);
    m.visible = &m.ownVisible;
  }
  m.slots = planSlots(scene);
  m.tess.emplace(tessellateScene(scene, *m.visible, m.slots, options));
  const Tessellation& tess = *m.tess;
  if (options.keepGrids)
    for (int f = 0; f < tess.faceCount(); ++f) out.grids.push_back(tess.faceGrid(f));
  flattenVertices(tess, *m.visible, m.slots.sources, out);
  checkFloatSafe(scene, out);
  for (int f = 0; f < tess.faceCount(); ++f) addFaceBreaks(m.visible->faces[f], tess.faceGrid(f), out);
  m.vertexParams = {tess.faceIds(), tess.u(), tess.v()};
  m.profiles = bandProfiles(scene, *m.visible);
  flattenBands(scene, m.profiles, out);
}

ScenePreparation::~ScenePreparation() = default;

PreparedScene& ScenePreparation::prepared() { return impl_->out; }

void ScenePreparation::encodeFaces(const std::vector<int>* faces) {
  Impl& m = *impl_;
  PreparedScene& out = m.out;
  const std::size_t count = faces ? faces->size() : out.faces.size();
  {
    const ProgressPhase encoding(m.options.progress, "encoding faces", count);
    // The buffers sized once from the first faces' share, plus a margin, instead of a doubling vector's copies
    // (at a million subdivision faces the old and new control points together were 800 MB, and the copies and
    // first touches of the pages took a third of the encoding). Capacity only: the data are the same.
    constexpr std::size_t kSampleFaces = 2048;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t f = faces ? static_cast<std::size_t>(faces->at(k)) : k;
      encodeExact(m.visible->faces.at(f), f, m.encodingCache, out);
      encoding.tick();
      if (k + 1 == kSampleFaces && count > 2 * kSampleFaces) {
        const double scale = 1.05 * static_cast<double>(count) / static_cast<double>(kSampleFaces);
        out.controlPoints.reserve(static_cast<std::size_t>(static_cast<double>(out.controlPoints.size()) * scale) + 64);
        out.subPatches.reserve(static_cast<std::size_t>(static_cast<double>(out.subPatches.size()) * scale) + 64);
        out.patchPoints.reserve(static_cast<std::size_t>(static_cast<double>(out.patchPoints.size()) * scale) + 64);
      }
    }
  }
  if (m.scene.precision == Precision::Auto)
    out.exactInFloat = floatIsEnough(m.slots.codes, out.faces, out.knots);
  else
    out.exactInFloat = m.scene.precision == Precision::Float;
  padEmptyBuffers(out);
  computeTriangleSpans(m.vertexParams, out);
}

void ScenePreparation::resolveRanges() {
  Impl& m = *impl_;
  const ProgressPhase ranges(m.options.progress, "ranges", 0);  // sampling (inner phases), then percentiles
  ab::resolveRanges(m.scene, *m.visible, *m.tess, m.slots.sources, m.profiles, m.options.progress, m.out);
  m.tess.reset();       // nothing after the ranges reads it: a million-face mesh's is a gigabyte
  returnFreedMemory();  // its per-face arrays' pages, before the encoding and the upload allocate theirs
}

PreparedScene ScenePreparation::take() { return std::move(impl_->out); }

PreparedScene prepareScene(const Scene& scene, const SurfaceModel& model, const PrepareOptions& options) {
  ScenePreparation preparation(scene, model, options);
  // The ranges first: the tessellation they read is released before the encoding allocates its buffers.
  preparation.resolveRanges();
  preparation.encodeFaces();
  return preparation.take();
}

shared::UniformBlock makeUniformBlock(const PreparedScene& prepared, int viewportWidth, int viewportHeight,
                                      double seconds) {
  const Scene& s = prepared.scene;
  shared::UniformBlock b{};
  shared::BlockParams& p = b.params;
  p.rows = s.rows();
  p.columns = s.columns();
  p.space = s.space == TilingSpace::Pixel ? shared::kSpacePixel : shared::kSpaceParameter;
  p.evaluation = s.evaluation == Evaluation::Exact ? shared::kEvalExact : shared::kEvalInterpolated;
  p.tilingX = static_cast<float>(s.blocks.x);
  p.tilingY = static_cast<float>(s.blocks.y);
  p.lensSize = static_cast<float>(s.lensSize);
  const glm::dvec2 phase = s.phase + s.crawl * seconds;
  p.phaseX = static_cast<float>(phase.x);
  p.phaseY = static_cast<float>(phase.y);
  p.viewportWidth = static_cast<float>(viewportWidth);
  p.viewportHeight = static_cast<float>(viewportHeight);
  p.background = s.background == BackgroundMode::Shaded ? shared::kBackgroundShaded
                 : s.background == BackgroundMode::None ? shared::kBackgroundNone
                                                        : shared::kBackgroundAttribute;
  p.backgroundSlot = s.backgroundAttribute;
  p.lighting = s.lighting ? 1 : 0;
  p.slotCount = prepared.slotCount;
  p.edges = s.edges ? 1 : 0;
  p.spans = s.spans ? 1 : 0;
  p.isolines = s.isolines;
  p.spanDashes = s.spanDashes;
  const float w = static_cast<float>(s.lineWidth);
  p.edgeWidth = w;
  p.spanWidth = w * 1.3f;
  p.isoWidth = w;
  p.bandWidth = static_cast<float>(s.continuity.width);
  p.bandSlot = s.continuity.attribute;
  // The shaded background between lenses is a mid grey well below the ramps' light ends, so that white lenses
  // (K = 0 on a flat face) stand apart from it under any lighting (issue 30: at 0.66 a lit plane's white
  // lenses were 1.47x the background, a fandisk top read as an empty grid); the no-data grey is darker still.
  p.baseColor = glm::vec4(0.52f, 0.52f, 0.50f, 1.0f);
  p.noDataColor = glm::vec4(0.34f, 0.34f, 0.34f, 1.0f);
  p.edgeColor = glm::vec4(0.15f, 0.15f, 0.15f, 1.0f);
  p.spanColor = glm::vec4(0.05f, 0.05f, 0.05f, 1.0f);
  p.ambient = 0.3f;
  p.diffuse = 0.7f;
  p.specular = 0.15f;
  const HighlightSpec& h = s.highlights;
  p.zebra = glm::vec4(glm::vec3(glm::normalize(h.zebraAxis)), static_cast<float>(h.zebraStripes));
  p.isophotes = glm::vec4(glm::vec3(glm::normalize(h.light)), static_cast<float>(h.isophoteBands));
  for (int i = 0; i < shared::kMaxCells; ++i) p.cells[i / 4][i % 4] = -1;
  for (int r = 0; r < s.rows(); ++r)
    for (int c = 0; c < s.columns(); ++c) {
      const int i = r * s.columns() + c;
      p.cells[i / 4][i % 4] = s.cells[r][c];
    }
  for (int i = 0; i < prepared.slotCount; ++i)
    b.ramps[i] = prepared.displays[static_cast<std::size_t>(i)].ramp(s.attributes[static_cast<std::size_t>(i)]);
  return b;
}

double floatKnotRatio(const std::vector<shared::FaceParams>& faces, const std::vector<double>& knots) {
  double worst = 0.0;
  for (const shared::FaceParams& f : faces) {
    if (!shared::nurbsBasedFace(f.kind)) continue;
    for (int dir = 0; dir < 2; ++dir) {
      const int first = dir == 0 ? f.firstKnotU : f.firstKnotV;
      const int count = (dir == 0 ? f.countU + f.degreeU : f.countV + f.degreeV) + 1;
      double largest = 0.0, smallest = std::numeric_limits<double>::infinity();
      for (int k = first; k < first + count; ++k) {
        largest = std::max(largest, std::abs(knots[static_cast<std::size_t>(k)]));
        if (k > first) {
          const double h = knots[static_cast<std::size_t>(k)] - knots[static_cast<std::size_t>(k) - 1];
          if (h > 0.0) smallest = std::min(smallest, h);
        }
      }
      if (std::isfinite(smallest)) worst = std::max(worst, largest / smallest);
    }
  }
  return worst;
}

bool floatIsEnough(const std::vector<int>& shown, const std::vector<shared::FaceParams>& faces,
                   const std::vector<double>& knots) {
  // Codes without a row (the fields, kAttrNone) are interpolated from vertices: float is enough for them.
  for (int code : shown)
    if (const AttributeRow* row = catalogueRow(code);
        row && row->family == AttributeFamily::Surface && !row->floatIsEnough)
      return false;
  return floatKnotRatio(faces, knots) <= kFloatKnotRatio;
}

shared::Context makeContext(const PreparedScene& prepared, const shared::UniformBlock& block) {
  shared::Context c;
  c.block = &block;
  c.faces = prepared.faces.data();
  c.breaks = prepared.breaks.data();
  c.knots = prepared.knots.data();
  c.controlPoints = prepared.controlPoints.data();
  c.values = prepared.values.data();
  c.bandLines = prepared.bandLines.data();
  c.bandSamples = prepared.bandSamples.data();
  c.evaluatePatchFace = evaluatePatchSurface;
  c.patchFaceUser = &prepared.patchSurfaces;
  return c;
}

}  // namespace ab
