#include "render/raster_fragment.h"

#include <cmath>
#include <limits>

namespace ab {
namespace {

// Barycentric coordinates (b0, b1, b2) where the line origin + s * dir meets the plane of triangle abc,
// extrapolated outside the triangle (what the rasterizer's helper pixels see).
glm::dvec3 planeBarycentric(const glm::dvec3& origin, const glm::dvec3& dir, const glm::dvec3& a, const glm::dvec3& b,
                            const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a, n = glm::cross(e1, e2);
  const double s = glm::dot(a - origin, n) / glm::dot(dir, n);
  const glm::dvec3 q = origin + s * dir - a;
  const double d = glm::dot(n, n);
  const double b1 = glm::dot(glm::cross(q, e2), n) / d, b2 = glm::dot(glm::cross(e1, q), n) / d;
  return {1.0 - b1 - b2, b1, b2};
}

// The interpolated quantities whose screen-space gradients the overlays need.
struct Interpolated {
  glm::vec2 st, uv;
  glm::vec3 bary;
};

Interpolated interpolate(const RenderVertex* v[3], const glm::dvec3& b) {
  Interpolated r;
  const glm::vec3 bf(b);
  r.st = bf.x * v[0]->st + bf.y * v[1]->st + bf.z * v[2]->st;
  r.uv = bf.x * v[0]->uv + bf.y * v[1]->uv + bf.z * v[2]->uv;
  r.bary = bf;
  return r;
}

}  // namespace

shared::FragmentInput rasterFragment(const PreparedScene& sc, const CameraView& view, std::uint32_t triangle,
                                     const glm::dvec3& b, int x, int y) {
  const std::uint32_t* tri = sc.indices.data() + 3 * static_cast<std::size_t>(triangle);
  const RenderVertex* v[3] = {&sc.vertices[tri[0]], &sc.vertices[tri[1]], &sc.vertices[tri[2]]};
  const glm::dvec3 pa(v[0]->position), pb(v[1]->position), pc(v[2]->position);
  // GL's coarse derivatives: differences across the 2x2 pixel quad this pixel belongs to (rows are counted
  // from the bottom in GL).
  const int h = view.height;
  const int qx = x & ~1, glY = h - 1 - y, qy = glY & ~1;
  glm::dvec3 o0, d0, o1, d1, o2, d2;
  pixelRay(view, qx, h - 1 - qy, o0, d0);
  pixelRay(view, qx + 1, h - 1 - qy, o1, d1);
  pixelRay(view, qx, h - 1 - (qy + 1), o2, d2);
  const Interpolated i0 = interpolate(v, planeBarycentric(o0, d0, pa, pb, pc));
  const Interpolated ix = interpolate(v, planeBarycentric(o1, d1, pa, pb, pc));
  const Interpolated iy = interpolate(v, planeBarycentric(o2, d2, pa, pb, pc));
  const Interpolated here = interpolate(v, b);
  auto grad = [](float a0, float ax, float ay) { return glm::length(glm::vec2(ax - a0, ay - a0)); };
  shared::FragmentInput f{};
  f.st = here.st;
  f.uv = here.uv;
  f.stGrad = {grad(i0.st.x, ix.st.x, iy.st.x), grad(i0.st.y, ix.st.y, iy.st.y)};
  f.uvGrad = {grad(i0.uv.x, ix.uv.x, iy.uv.x), grad(i0.uv.y, ix.uv.y, iy.uv.y)};
  f.uvDeriv = {ix.uv.x - i0.uv.x, ix.uv.y - i0.uv.y, iy.uv.x - i0.uv.x, iy.uv.y - i0.uv.y};
  f.pixel = {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f};
  const glm::vec3 bf(b);
  f.normal = bf.x * v[0]->normal + bf.y * v[1]->normal + bf.z * v[2]->normal;
  const glm::vec3 hitPos = bf.x * v[0]->position + bf.y * v[1]->position + bf.z * v[2]->position;
  f.toEye = glm::vec3(view.eye) - hitPos;
  f.bary = here.bary;
  f.baryGrad = {grad(i0.bary.x, ix.bary.x, iy.bary.x), grad(i0.bary.y, ix.bary.y, iy.bary.y),
                grad(i0.bary.z, ix.bary.z, iy.bary.z)};
  f.face = v[0]->face;
  f.tri = glm::ivec3(static_cast<int>(tri[0]), static_cast<int>(tri[1]), static_cast<int>(tri[2]));
  f.span = triangle < sc.triangleSpans.size() ? sc.triangleSpans[triangle] : glm::ivec2(-1);
  return f;
}

std::vector<glm::dvec3> renderedPositions(const PreparedScene& scene) {
  std::vector<glm::dvec3> out(scene.vertices.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = glm::dvec3(scene.vertices[i].position);
  return out;
}

double rayBehind(double t) {
  return std::nextafter(static_cast<float>(t), std::numeric_limits<float>::infinity()) * (1.0f + 1e-6f);
}

std::optional<ShadedHit> firstShadedHit(const PreparedScene& scene, const shared::Context& ctx,
                                        const TriangleIndex& triangles, const CameraView& view, int x, int y,
                                        const glm::dvec3& origin, const glm::dvec3& dir) {
  double tnear = 0.0;
  for (int layer = 0; layer < kShadedLayers; ++layer) {
    const std::optional<TriangleRayHit> hit = triangles.intersect(origin, dir, tnear);
    if (!hit) return std::nullopt;
    ShadedHit out{*hit, rasterFragment(scene, view, hit->triangle, hit->bary, x, y), {}, -1, 0.0f};
    out.color = shared::shadeFragment(ctx, out.fragment, out.slot, out.value);
    if (out.color.w != 0.0f) return out;
    tnear = rayBehind(hit->t);
  }
  return std::nullopt;
}

}  // namespace ab
