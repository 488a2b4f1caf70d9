#include "render/default_scene.h"

#include "render/legend.h"

#include "base/parallel_for.h"
#include "geometry/model/attribute_catalogue.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

namespace ab {

namespace {

// An entry of the default scene: the attribute with its catalogue row's overview ramp.
AttributeSpec attributeSpec(Attribute a) {
  const AttributeRow& row = *catalogueRow(attributeCode(a));
  AttributeSpec spec;
  spec.name = spec.kind = std::string(row.name);
  spec.code = row.code;
  spec.params = defaultParameters(row.code);
  spec.attribute = a;
  spec.ramp = std::string(row.overview.name);
  spec.diverging = row.overview.diverging;
  return spec;
}

Scene baseScene(const std::string& surfaceFile, bool controlMesh) {
  Scene s;
  // surfacePath() resolves surfaces against the folder of `file`, so the file name alone comes back as
  // the path the caller gave.
  s.file = surfaceFile;
  s.surfaces = {std::filesystem::path(surfaceFile).filename().string()};
  s.attributes = {attributeSpec(Attribute::K), attributeSpec(Attribute::H)};
  if (controlMesh) {
    s.attributes.push_back(attributeSpec(Attribute::K1));
    s.attributes.push_back(attributeSpec(Attribute::K2));
  } else {
    s.attributes.push_back(attributeSpec(Attribute::Su));
    s.attributes.push_back(attributeSpec(Attribute::Sv));
  }
  s.cells = {{0, 1}, {2, 3}};
  return s;
}

// A box grown by finite points only (a Loop triangle evaluates to NaN beyond its diagonal).
struct Box {
  glm::dvec3 lo{std::numeric_limits<double>::max()}, hi{-std::numeric_limits<double>::max()};
  void add(const glm::dvec3& q) {
    if (!(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z))) return;
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
};

// Mean lengths of a face's u and v iso lines (five of each across the domain, eight chords each) and the
// box of their points, for the model's extent. Trims are ignored: the lens array spans the whole domain.
struct FaceExtent {
  double lu = 0.0, lv = 0.0;
};

FaceExtent faceExtent(const ModelFace& f, Box& box) {
  constexpr int kLines = 5, kChords = 8;
  const ParamDomain& d = f.domain;
  auto finite = [](const glm::dvec3& q) { return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z); };
  // Mean chord length times the chord count, over the chords with both ends defined (a Loop triangle's
  // iso lines end at its diagonal s + t = 1, beyond which it evaluates to NaN).
  double su = 0.0, sv = 0.0;
  int nu = 0, nv = 0;
  for (int l = 0; l < kLines; ++l) {
    const double a = (l + 0.5) / kLines;
    glm::dvec3 pu = f.surface->position(d.u0, d.v0 + a * (d.v1 - d.v0));
    glm::dvec3 pv = f.surface->position(d.u0 + a * (d.u1 - d.u0), d.v0);
    for (int k = 1; k <= kChords; ++k) {
      const double t = static_cast<double>(k) / kChords;
      const glm::dvec3 qu = f.surface->position(d.u0 + t * (d.u1 - d.u0), d.v0 + a * (d.v1 - d.v0));
      const glm::dvec3 qv = f.surface->position(d.u0 + a * (d.u1 - d.u0), d.v0 + t * (d.v1 - d.v0));
      box.add(qu);
      box.add(qv);
      if (finite(pu) && finite(qu)) su += glm::length(qu - pu), ++nu;
      if (finite(pv) && finite(qv)) sv += glm::length(qv - pv), ++nv;
      pu = qu;
      pv = qv;
    }
  }
  FaceExtent e;
  if (nu > 0) e.lu = su / nu * kChords;
  if (nv > 0) e.lv = sv / nv * kChords;
  return e;
}

// The points of a face's 3 x 3 grid: its share of the model's extent where its iso lines are not measured.
void faceGridBox(const ModelFace& f, Box& box) {
  const ParamDomain& d = f.domain;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i)
      box.add(f.surface->position(d.u0 + 0.5 * i * (d.u1 - d.u0), d.v0 + 0.5 * j * (d.v1 - d.v0)));
}

// Faces whose iso lines are measured: all of them up to this many, evenly spread ones beyond (the medians and
// the tenth percentile the scene takes of their sizes settle long before a million faces).
constexpr std::size_t kMeasuredFaces = 20000;

// The automatic camera fits the bounding sphere (render/camera.cpp), which leaves a long thin part small
// in the middle of the picture. The largest zoom (1..4) at which the eight corners of the bounding box
// still project inside 92% of the viewport, with the camera's own perspective.
double framingZoom(const Scene& s, const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec3 center = 0.5 * (lo + hi);
  const double radius = std::max(0.5 * glm::length(hi - lo), 1e-300);
  const double az = glm::radians(s.camera.azimuth), el = glm::radians(s.camera.elevation);
  const glm::dvec3 dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const glm::dvec3 up = std::abs(dir.z) > 0.999 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0);
  const glm::dvec3 right = glm::normalize(glm::cross(-dir, up)), upward = glm::cross(right, -dir);
  const double aspect = static_cast<double>(std::max(s.width - legendPanelWidth(s, s.width), 16)) / s.height;
  const double fovY = glm::radians(s.camera.fov), tanY = std::tan(0.5 * fovY), tanX = tanY * aspect;
  const double halfFov = std::min(fovY, 2.0 * std::atan(tanX)) * 0.5;
  for (double zoom = 4.0; zoom > 1.0; zoom -= 0.05) {
    const double distance = 1.04 * radius / std::sin(halfFov) / zoom;
    bool fits = true;
    for (int c = 0; c < 8 && fits; ++c) {
      const glm::dvec3 q = glm::dvec3(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z) - center;
      const double depth = distance - glm::dot(q, dir);
      fits = depth > 0.05 * distance && std::abs(glm::dot(q, right)) / depth <= 0.92 * tanX &&
             std::abs(glm::dot(q, upward)) / depth <= 0.92 * tanY;
    }
    if (fits) return zoom;
  }
  return 1.0;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Tiling when nothing is known about the faces' sizes: pixel space with 48 px cells for many faces.
Scene withPlainTiling(Scene s, std::size_t faceCount) {
  if (faceCount > kDefaultSceneMaxParameterTiledFaces) {
    s.space = TilingSpace::Pixel;
    s.blocks = {96.0, 96.0};
  }
  return s;
}

}  // namespace

Scene defaultScene(const std::string& surfaceFile, std::size_t faceCount) {
  return withPlainTiling(baseScene(surfaceFile, false), faceCount);
}

Scene defaultScene(const std::string& surfaceFile, const SurfaceModel& model) {
  // Subdivision limit patches say which control-mesh face they belong to (Surface::controlFace).
  const bool controlMesh =
      !model.faces.empty() && std::all_of(model.faces.begin(), model.faces.end(), [](const ModelFace& f) {
        return f.surface && f.surface->controlFace().mesh != nullptr;
      });
  Scene s = baseScene(surfaceFile, controlMesh);
  // Per face in parallel, then gathered in face order (the same scene for any thread count).
  const std::size_t count = model.faces.size(), stride = (count + kMeasuredFaces - 1) / kMeasuredFaces;
  std::vector<FaceExtent> extents(count);
  std::vector<Box> boxes(count);
  parallelFor(count, 0, [&](std::size_t i) {
    const ModelFace& f = model.faces[i];
    if (!f.surface) return;
    if (i % stride == 0) {
      extents[i] = faceExtent(f, boxes[i]);
    } else {
      faceGridBox(f, boxes[i]);
    }
  });
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  std::vector<double> sizes, aspects;  // per measured face: sqrt(lu lv), log(lu / lv)
  for (std::size_t i = 0; i < count; ++i) {
    lo = glm::min(lo, boxes[i].lo);
    hi = glm::max(hi, boxes[i].hi);
    const FaceExtent& e = extents[i];
    if (!(e.lu > 0.0 && e.lv > 0.0)) continue;
    sizes.push_back(std::sqrt(e.lu * e.lv));
    aspects.push_back(std::log(e.lu / e.lv));
  }
  if (sizes.empty() || !(hi.x >= lo.x)) return withPlainTiling(s, model.faces.size());
  // The automatic camera fits the bounding sphere into the image height (render/camera.cpp): about
  // height / (2.2 radius) pixels per model unit at the centre.
  const double radius = 0.5 * glm::length(hi - lo);
  s.camera.zoom = std::round(framingZoom(s, lo, hi) * 20.0) / 20.0;
  const double pxPerUnit = s.camera.zoom * s.height / (2.2 * std::max(radius, 1e-300));
  const double typicalPx = median(sizes) * pxPerUnit;  // a typical face's side on screen
  const int kr = s.rows(), kc = s.columns();
  // One block count serves every face in parameter tiling, so it makes square lenses of one size only on
  // faces like the typical one: faces of other sizes or shapes (a screw's long shank next to its head's thin
  // rings) would get slivers or huge cells. Those models, like models of many faces, tile in pixels.
  const double typicalAspect = median(aspects), typicalSize = median(sizes);
  const bool alike = std::all_of(aspects.begin(), aspects.end(),
                                 [&](double a) { return std::abs(a - typicalAspect) <= std::log(2.0); }) &&
                     std::all_of(sizes.begin(), sizes.end(),
                                 [&](double z) { return z <= 2.0 * typicalSize && z >= 0.5 * typicalSize; });
  if (model.faces.size() > kDefaultSceneMaxParameterTiledFaces || !alike) {
    // Pixel tiling: every lens the same square on screen; a cell of a third of a small face (the tenth
    // percentile of the faces' sizes, so the big faces of a part do not blow the cells up), 12-32 px.
    s.space = TilingSpace::Pixel;
    std::vector<double> sorted = sizes;
    std::sort(sorted.begin(), sorted.end());
    const double smallPx = sorted[sorted.size() / 10] * pxPerUnit;
    const double cell = std::clamp(std::round(smallPx / 3.0), kPixelCellMin, kPixelCellMax);
    s.blocks = {cell * kc, cell * kr};
    return s;
  }
  // Parameter tiling: square cells on the typical face (the median aspect), 12 cells across its shorter
  // side unless that makes cells under 24 px, and at most 64 along the longer one.
  const double aspect = std::exp(median(aspects));  // lu / lv
  const double elongation = std::max(aspect, 1.0 / aspect);
  const double shortPx = typicalPx / std::sqrt(elongation);
  const double shortCells = std::clamp(std::min(std::floor(shortPx / 24.0), std::floor(64.0 / elongation)), 2.0, 12.0);
  const double longCells = std::clamp(std::round(shortCells * elongation), shortCells, 64.0);
  const double cellsU = aspect >= 1.0 ? longCells : shortCells, cellsV = aspect >= 1.0 ? shortCells : longCells;
  // Whole blocks (kc x kr cells each), so the lens array closes up across periodic seams.
  s.blocks = {std::max(1.0, std::round(cellsU / kc)), std::max(1.0, std::round(cellsV / kr))};
  return s;
}

}  // namespace ab
