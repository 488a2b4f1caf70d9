#pragma once
// rasterFragment: the fragment the GL rasterizer produces for one pixel on one triangle of a PreparedScene:
// parameters, normal, barycentrics and attribute values interpolated at the hit's barycentric coordinates,
// and screen-space gradient lengths as GL's coarse derivatives (differences across the pixel's 2x2 quad,
// helper pixels extrapolated on the triangle's plane). The CPU renderer draws with it and the picker
// evaluates the colour of a pixel with it, so both see the footprint the GL renderer sees.
#include "geometry/analysis/triangle_index.h"
#include "kernels/attribute_blocks.h"
#include "render/camera.h"
#include "render/prepared_scene.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace ab {

// `bary`: weights of the triangle's corners at the pixel's hit; (x, y): pixel from the top-left corner.
shared::FragmentInput rasterFragment(const PreparedScene& scene, const CameraView& view, std::uint32_t triangle,
                                     const glm::dvec3& bary, int x, int y);

// The vertex positions as drawn (float, widened to double): the triangles both renderers and the picker
// intersect rays with.
std::vector<glm::dvec3> renderedPositions(const PreparedScene& scene);

// Ray start just behind a hit at ray parameter t (Embree's float t), for layers seen through a surface
// that draws nothing there (background "none" outside the lenses).
double rayBehind(double t);

// The first layer along a pixel's ray (origin, dir from pixelRay) that the shared shading code draws: its
// hit, fragment and colour with the slot and value shown. Background "none" lets rays pass through the
// surface outside the lenses, so up to 16 layers are tried. What the CPU renderer draws and the picker
// reports for the pixel; none where the ray shows nothing.
inline constexpr int kShadedLayers = 16;
struct ShadedHit {
  TriangleRayHit hit;
  shared::FragmentInput fragment;
  glm::vec4 color;
  int slot = -1;
  float value = 0.0f;
};
std::optional<ShadedHit> firstShadedHit(const PreparedScene& scene, const shared::Context& ctx,
                                        const TriangleIndex& triangles, const CameraView& view, int x, int y,
                                        const glm::dvec3& origin, const glm::dvec3& dir);

}  // namespace ab
