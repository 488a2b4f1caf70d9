#include "geometry/analysis/triangle_index.h"

#include <embree3/rtcore.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace ab {

struct TriangleIndex::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

glm::dvec3 closestPointBarycentric(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double w = d1 / (d1 - d3);
    return {1 - w, w, 0};
  }
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {1 - w, 0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - w, w};
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0)) return {1, 0, 0};  // degenerate triangle: its first corner
  const double v = vb / denom, w = vc / denom;
  return {1 - v - w, v, w};
}

TriangleIndex::TriangleIndex(std::vector<glm::dvec3> positions, std::vector<std::uint32_t> triangles)
    : positions_(std::move(positions)), triangles_(std::move(triangles)), embree_(std::make_unique<Embree>()) {
  build(positions_, triangles_, false);
}

TriangleIndex::TriangleIndex(const std::vector<glm::dvec3>& positions, const std::vector<std::uint32_t>& triangles,
                             RaysOnly)
    : embree_(std::make_unique<Embree>()) {
  build(positions, triangles, true);
}

void TriangleIndex::build(const std::vector<glm::dvec3>& positions, const std::vector<std::uint32_t>& triangles,
                          bool compact) {
  triangleCount_ = triangles.size() / 3;
  Embree& e = *embree_;
  e.device = rtcNewDevice(nullptr);
  if (!e.device) throw std::runtime_error("cannot create an Embree device");
  e.scene = rtcNewScene(e.device);
  rtcSetSceneFlags(e.scene, compact ? RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_COMPACT : RTC_SCENE_FLAG_ROBUST);
  // High quality where the index is queried many times (picking, inversion); medium for a one-off ray cast.
  rtcSetSceneBuildQuality(e.scene, compact ? RTC_BUILD_QUALITY_MEDIUM : RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* p = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), std::max<std::size_t>(positions.size(), 1)));
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (int c = 0; c < 3; ++c) p[3 * i + c] = static_cast<float>(positions[i][c]);
  auto* t = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangleCount_));
  std::copy(triangles.begin(), triangles.begin() + static_cast<std::ptrdiff_t>(3 * triangleCount_), t);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(e.scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(e.scene);
}

TriangleIndex::~TriangleIndex() = default;

std::optional<TriangleRayHit> TriangleIndex::intersect(const glm::dvec3& origin, const glm::dvec3& direction,
                                                       double tnear) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(origin.x);
  rh.ray.org_y = static_cast<float>(origin.y);
  rh.ray.org_z = static_cast<float>(origin.z);
  rh.ray.dir_x = static_cast<float>(direction.x);
  rh.ray.dir_y = static_cast<float>(direction.y);
  rh.ray.dir_z = static_cast<float>(direction.z);
  rh.ray.tnear = static_cast<float>(tnear);
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xffffffffu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  // Embree asserts on a ray it cannot trace (NaN from a camera driven by NaN options, a point beyond float
  // range): such a ray hits nothing.
  const float parts[] = {rh.ray.org_x, rh.ray.org_y, rh.ray.org_z, rh.ray.dir_x,
                         rh.ray.dir_y, rh.ray.dir_z, rh.ray.tnear};
  if (!std::all_of(std::begin(parts), std::end(parts), [](float x) { return std::isfinite(x); }) ||
      rh.ray.tnear < 0.0f || (rh.ray.dir_x == 0.0f && rh.ray.dir_y == 0.0f && rh.ray.dir_z == 0.0f))
    return std::nullopt;
  rtcIntersect1(embree_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  TriangleRayHit hit;
  hit.triangle = rh.hit.primID;
  hit.bary = {1.0 - double(rh.hit.u) - double(rh.hit.v), rh.hit.u, rh.hit.v};
  hit.t = rh.ray.tfar;
  return hit;
}

namespace {

struct NearQuery {
  const TriangleIndex* index;
  glm::dvec3 x;
  double slack;
  double best = std::numeric_limits<double>::infinity();
  std::vector<TriangleNear> found;
};

bool nearCallback(RTCPointQueryFunctionArguments* args) {
  auto& q = *static_cast<NearQuery*>(args->userPtr);
  const std::uint32_t* t = q.index->triangle(args->primID);
  const glm::dvec3 &a = q.index->position(t[0]), &b = q.index->position(t[1]), &c = q.index->position(t[2]);
  const glm::dvec3 w = closestPointBarycentric(q.x, a, b, c);
  const double d = glm::length(w.x * a + w.y * b + w.z * c - q.x);
  if (!(d <= q.best + q.slack)) return false;
  q.found.push_back({args->primID, w, d});
  if (d >= q.best) return false;
  q.best = d;
  // Float radius, rounded up so that Embree's pruning never drops a triangle we still want.
  const float r = static_cast<float>(d + q.slack);
  args->query->radius = std::nextafter(r, std::numeric_limits<float>::infinity()) * (1.0f + 1e-6f);
  return true;
}

}  // namespace

std::vector<TriangleNear> TriangleIndex::nearest(const glm::dvec3& x, double slack) const {
  if (triangleCount() == 0) return {};
  NearQuery q{this, x, std::max(slack, 0.0), std::numeric_limits<double>::infinity(), {}};
  RTCPointQuery query;
  query.x = static_cast<float>(x.x);
  query.y = static_cast<float>(x.y);
  query.z = static_cast<float>(x.z);
  query.time = 0.0f;
  query.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(embree_->scene, &query, &context, nearCallback, &q);
  const double limit = q.best + q.slack;
  std::erase_if(q.found, [&](const TriangleNear& n) { return n.distance > limit; });
  std::sort(q.found.begin(), q.found.end(),
            [](const TriangleNear& a, const TriangleNear& b) { return a.distance < b.distance; });
  return q.found;
}

}  // namespace ab
