#include "geometry/model/attribute_catalogue.h"

#include "kernels/attribute_codes.h"

#include <iterator>

namespace ab {
namespace {

using F = AttributeFamily;
using N = NoiseFloorRule;
constexpr DefaultRamp kViridis{"viridis", false}, kMagma{"magma", false}, kBuRd{"BuRd", true};
constexpr DefaultRamp kStripes{"stops", false};  // black below 0.5, white above, over [0, 1]

AttributeRow row(int code, std::string_view name, std::string_view description, F family, N floor = N::None,
                 bool floatEnough = false, DefaultRamp ramp = kViridis, DefaultRamp overview = kViridis) {
  AttributeRow r;
  r.code = code;
  r.name = name;
  r.description = description;
  r.family = family;
  r.noiseFloor = floor;
  r.floatIsEnough = floatEnough;
  r.ramp = ramp;
  r.overview = overview;
  return r;
}

AttributeRow withParameters(AttributeRow r, std::initializer_list<AttributeParameter> parameters) {
  for (const AttributeParameter& p : parameters) r.parameters[static_cast<std::size_t>(r.parameterCount++)] = p;
  return r;
}

const AttributeRow kRows[] = {
    row(shared::kAttrSu, "su", "|Su|", F::Surface, N::Length, true),
    row(shared::kAttrSv, "sv", "|Sv|", F::Surface, N::Length, true, kViridis, kMagma),
    row(shared::kAttrSuv, "suv", "|Suv|", F::Surface, N::Length),
    row(shared::kAttrSuu, "suu", "|Suu|", F::Surface, N::Length),
    row(shared::kAttrSvv, "svv", "|Svv|", F::Surface, N::Length),
    row(shared::kAttrN, "n", "|Su x Sv|, area element", F::Surface, N::Area, true),
    row(shared::kAttrK, "K", "Gaussian curvature", F::Surface, N::PerArea, false, kViridis, kBuRd),
    row(shared::kAttrH, "H", "mean curvature", F::Surface, N::PerLength, false, kViridis, kBuRd),
    row(shared::kAttrK1, "k1", "max principal", F::Surface, N::PerLength, false, kViridis, kBuRd),
    row(shared::kAttrK2, "k2", "min principal", F::Surface, N::PerLength, false, kViridis, kBuRd),
    row(shared::kAttrRmin, "rmin", "min radius", F::Surface, N::Radius),
    row(shared::kAttrRmax, "rmax", "max radius", F::Surface, N::Radius),
    withParameters(row(shared::kAttrDraft, "draft", "draft angle (degrees)", F::Surface, N::None, false, kBuRd, kBuRd),
                   {{"pull", 3, 0, {0.0, 0.0, 1.0}}, {"limit", 1, kLimitParameter, {}}}),
    row(shared::kAttrZebra, "zebra", "zebra (reflected light strips)", F::Highlight, N::None, false, kStripes,
        kStripes),
    row(shared::kAttrIsophotes, "isophotes", "isophotes (bands of N.L)", F::Highlight, N::None, false, kStripes,
        kStripes),
    row(shared::kAttrC1Jump, "c1jump", "1st derivative jump", F::Line, N::None, false, kMagma, kMagma),
    row(shared::kAttrC2Jump, "c2jump", "2nd derivative jump", F::Line, N::None, false, kMagma, kMagma),
    row(shared::kAttrC3Jump, "c3jump", "3rd derivative jump", F::Line, N::None, false, kMagma, kMagma),
    row(shared::kAttrG1Angle, "g1angle", "normal angle (degrees)", F::Line, N::None, false, kMagma, kMagma),
    row(shared::kAttrG2Jump, "g2jump", "normal curvature jump", F::Line, N::None, false, kMagma, kMagma),
    row(shared::kAttrMultiplicity, "multiplicity", "knot multiplicity", F::Line, N::None, false, kMagma, kMagma),
    row(shared::kAttrContinuityClass, "class", "continuity class p - m", F::Line, N::None, false, kMagma, kMagma),
    row(shared::kAttrField, "field", "samples or reference distance", F::Field),
    row(shared::kAttrNone, "", "", F::Field),
};

}  // namespace

std::span<const AttributeRow> attributeCatalogue() {
  // The last two rows are the fields' code and the no-attribute code: no scene entry names them.
  return {kRows, std::size(kRows) - 2};
}

const AttributeRow* catalogueRow(int code) {
  for (const AttributeRow& r : kRows)
    if (r.code == code) return &r;
  return nullptr;
}

const AttributeRow* catalogueRow(std::string_view name) {
  for (const AttributeRow& r : attributeCatalogue())
    if (r.name == name) return &r;
  return nullptr;
}

glm::dvec4 defaultParameters(int code) {
  glm::dvec4 params(0.0);
  if (const AttributeRow* r = catalogueRow(code))
    for (const AttributeParameter& p : r->params())
      for (int i = 0; i < p.size && p.offset >= 0; ++i) params[p.offset + i] = p.defaultValue[i];
  return params;
}

std::string catalogueNames(AttributeFamily family) {
  std::string names;
  for (const AttributeRow& r : attributeCatalogue())
    if (r.family == family) names += (names.empty() ? "" : " ") + std::string(r.name);
  return names;
}

}  // namespace ab
