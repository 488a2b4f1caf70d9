#include "render/picking.h"

#include "render/raster_fragment.h"

#include "geometry/analysis/surface_newton.h"
#include "geometry/analysis/triangle_index.h"
#include "geometry/model/attributes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ab {
namespace {

// Index of the interval of `breaks` (increasing, the face's distinct knots) that contains t.
int intervalIndex(const std::vector<double>& breaks, double t) {
  if (breaks.size() < 2) return 0;
  const auto it = std::upper_bound(breaks.begin(), breaks.end(), t);
  return std::clamp(static_cast<int>(it - breaks.begin()) - 1, 0, static_cast<int>(breaks.size()) - 2);
}

std::optional<std::array<int, 2>> knotSpan(const ModelFace& face, double u, double v) {
  if (!face.surface->nurbsData()) return std::nullopt;  // no knots (subdivision faces)
  // The face's knots within its domain (a CAD face or an OBJ `surf` range may use part of the surface).
  const SpanLayout layout = face.surface->spanLayout();
  auto inDomain = [](std::vector<double> b, double lo, double hi) {
    std::erase_if(b, [&](double t) { return t <= lo || t >= hi; });
    b.insert(b.begin(), lo);
    b.push_back(hi);
    return b;
  };
  const ParamDomain& d = face.domain;
  return std::array<int, 2>{intervalIndex(inDomain(layout.breaksU, d.u0, d.u1), u),
                            intervalIndex(inDomain(layout.breaksV, d.v0, d.v1), v)};
}

}  // namespace

CameraView renderCameraView(const PreparedScene& p, int viewportWidth, int viewportHeight) {
  return makeCameraView(p.scene.camera, 0.5 * (p.boundsMin + p.boundsMax), p.radius, viewportWidth, viewportHeight);
}

Picker::Picker(const PreparedScene& prepared, const SurfaceModel& model) : prepared_(prepared), model_(model) {
  std::vector<glm::dvec3> positions = renderedPositions(prepared);
  size_ = std::max(glm::length(prepared.boundsMax - prepared.boundsMin), 1e-300);
  triangles_ = std::make_unique<TriangleIndex>(std::move(positions), prepared.indices);
}

Picker::~Picker() = default;

std::optional<PixelHit> Picker::pick(int viewportWidth, int viewportHeight, double seconds, int x, int y) const {
  return pick(renderCameraView(prepared_, viewportWidth, viewportHeight),
              makeUniformBlock(prepared_, viewportWidth, viewportHeight, seconds), x, y);
}

std::vector<int> Picker::facesUnder(const CameraView& view, const std::vector<std::pair<int, int>>& pixels) const {
  std::vector<int> faces;
  for (const auto& [x, y] : pixels) {
    if (x < 0 || y < 0 || x >= view.width || y >= view.height) continue;
    glm::dvec3 origin, dir;
    pixelRay(view, x, y, origin, dir);
    double tnear = 0.0;
    for (int layer = 0; layer < kShadedLayers; ++layer) {
      const std::optional<TriangleRayHit> hit = triangles_->intersect(origin, dir, tnear);
      if (!hit) break;
      faces.push_back(prepared_.vertices[triangles_->triangle(hit->triangle)[0]].face);
      tnear = rayBehind(hit->t);
    }
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

std::optional<PixelHit> Picker::pick(const CameraView& view, const shared::UniformBlock& block, int x, int y) const {
  if (x < 0 || y < 0 || x >= view.width || y >= view.height)
    throw std::out_of_range("pick: pixel outside the viewport");
  const PreparedScene& sc = prepared_;
  const shared::Context ctx = makeContext(sc, block);
  glm::dvec3 origin, dir;
  pixelRay(view, x, y, origin, dir);
  // The colour is the renderers' shared code on the fragment the rasterizer produces for this pixel (its
  // footprint, interpolated (u,v) and values) on the first layer that draws, so it is what `render` draws
  // (background "none" shows what lies behind the surface outside the lenses); the value is exact at the
  // refined location.
  const std::optional<ShadedHit> shaded = firstShadedHit(sc, ctx, *triangles_, view, x, y, origin, dir);
  if (!shaded) return std::nullopt;
  const TriangleRayHit& hit = shaded->hit;
  // The seed: the hit's barycentric (u,v) in double from the tessellation's vertices.
  const std::uint32_t* tri = triangles_->triangle(hit.triangle);
  const int visible = shaded->fragment.face;
  const int faceIndex = sc.scene.faces.empty() ? visible : sc.scene.faces.at(static_cast<std::size_t>(visible));
  const ModelFace& face = model_.faces.at(static_cast<std::size_t>(faceIndex));
  double u = 0, v = 0;
  for (int k = 0; k < 3; ++k) {
    u += hit.bary[k] * double(sc.vertices[tri[k]].uv.x);
    v += hit.bary[k] * double(sc.vertices[tri[k]].uv.y);
  }
  // A face meshed through its B-rep edges has boundary triangles that follow the edges' discretisation, not
  // its trim polylines: the exact point under such a pixel counts when it lies within the triangle's size
  // of the triangle's point, inside or just outside the polylines (as the picture shows it).
  double trimSlack = 0.0;
  if (!face.boundary.empty() && !model_.edges.empty()) {
    const glm::dvec3 a = triangles_->position(tri[0]), b = triangles_->position(tri[1]),
                     c = triangles_->position(tri[2]);
    trimSlack = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
  }
  const RayFaceHit r = refineRayHit(face, faceIndex, u, v, hit.t, origin, dir, size_, trimSlack);
  PixelHit out;
  out.location = r.location;
  out.refined = r.refined;
  out.rayT = r.t;
  const SurfaceSample s = face.surface->evaluate(r.location.u, r.location.v);
  out.point = s.p;
  const GeometricAttributes exact = computeAttributes(s);
  const int slot = shaded->slot;
  const float value = shaded->value;
  out.slot = slot;
  const bool attributeShown = slot >= 0 || sc.scene.background == BackgroundMode::Attribute;
  const int shownSlot = slot >= 0 ? slot : sc.scene.backgroundAttribute;
  if (attributeShown && std::isfinite(value)) {
    // Exact in double where refined; else what the shared code mapped. A continuity band shows the value
    // sampled along its line; a non-geometric attribute is evaluated at the refined point.
    const AttributeSpec& spec = sc.scene.attributes.at(static_cast<std::size_t>(shownSlot));
    const double e = spec.line != LineAttribute::None ? std::nan("")
                     : spec.field >= 0 ? sc.fields.at(static_cast<std::size_t>(spec.field))->evaluate(r.location, s.p)
                                       : exact.value(spec.attribute, spec.params);
    out.shown = r.refined && std::isfinite(e) ? e : static_cast<double>(value);
  }
  for (int c = 0; c < 3; ++c) out.color[c] = static_cast<int>(std::lround(shaded->color[c] * 255.0f));
  out.span = knotSpan(face, r.location.u, r.location.v);
  return out;
}

}  // namespace ab
