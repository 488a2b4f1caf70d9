#include "render/scene_bands.h"

#include "kernels/attribute_codes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ab {

// LineAttribute C1Jump .. G2Jump index the profile's measures, and follow the codes kAttrC1Jump .. (scene.h).
static_assert(static_cast<int>(LineAttribute::G2Jump) - static_cast<int>(LineAttribute::C1Jump) == kG2Jump - kC1Jump);
static_assert(static_cast<int>(LineAttribute::Class) - static_cast<int>(LineAttribute::C1Jump) ==
              shared::kAttrContinuityClass - shared::kAttrC1Jump);

// The value of a continuity attribute at sample i of a profile: a measure of geometry/analysis/continuity.h, or the
// knot line's multiplicity or class (NaN on shared edges).
double lineAttributeValue(LineAttribute a, const ContinuityProfile& profile, std::size_t i) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  switch (a) {
    case LineAttribute::Multiplicity:
      return profile.sharedEdge ? kNaN : profile.line.multiplicity;
    case LineAttribute::Class:
      return profile.sharedEdge ? kNaN : profile.line.degree - profile.line.multiplicity;
    case LineAttribute::None:
      return kNaN;
    default:
      return profile.values[i][static_cast<int>(a) - static_cast<int>(LineAttribute::C1Jump)];
  }
}

// The continuity profiles the scene's bands draw: the knot lines and shared edges it asks for among the
// visible faces, in face order (the order FaceParams::firstBandLine needs), sampled by geometry/analysis/continuity.h
// (what `attrblocks continuity` maximizes). None without bands.
std::vector<ContinuityProfile> bandProfiles(const Scene& scene, const SurfaceModel& visible) {
  const ContinuityBandSpec& spec = scene.continuity;
  if (spec.attribute < 0) return {};
  std::vector<ContinuityProfile> profiles = continuityProfiles(visible, {}, spec.samples);
  std::erase_if(profiles,
                [&spec](const ContinuityProfile& p) { return p.sharedEdge ? !spec.sharedEdges : !spec.knotLines; });
  std::stable_sort(profiles.begin(), profiles.end(),
                   [](const ContinuityProfile& a, const ContinuityProfile& b) { return a.face < b.face; });
  return profiles;
}

namespace {

// Links a band line to its face (lines arrive in face order).
void addBandLine(const shared::BandLine& line, int face, PreparedScene& out) {
  shared::FaceParams& fp = out.faces[static_cast<std::size_t>(face)];
  if (fp.bandLineCount == 0) fp.firstBandLine = static_cast<int>(out.bandLines.size());
  ++fp.bandLineCount;
  out.bandLines.push_back(line);
}

// A profile that is not straight in u or v as polyline bands of at most 16 segments each, so that a fragment
// measures its distance only to the pieces whose bounding box (grown by the band's reach) holds it.
void addPolylineBands(const ContinuityProfile& p, LineAttribute shown, PreparedScene& out) {
  constexpr std::size_t kSegments = 16;
  for (std::size_t k0 = 0; k0 + 1 < p.uv.size(); k0 += kSegments) {
    const std::size_t k1 = std::min(k0 + kSegments, p.uv.size() - 1);
    shared::BandLine line{};
    line.direction = shared::kBandPolyline;
    line.firstSample = static_cast<int>(out.bandSamples.size());
    line.sampleCount = static_cast<int>(k1 - k0 + 1);
    glm::dvec2 lo = p.uv[k0], hi = p.uv[k0];
    for (std::size_t k = k0; k <= k1; ++k) lo = glm::min(lo, p.uv[k]), hi = glm::max(hi, p.uv[k]);
    for (double x : {lo.x, lo.y, hi.x, hi.y}) out.bandSamples.push_back(static_cast<float>(x));
    for (std::size_t k = k0; k <= k1; ++k)
      for (double x : {p.uv[k].x, p.uv[k].y, lineAttributeValue(shown, p, k)})
        out.bandSamples.push_back(static_cast<float>(x));
    addBandLine(line, p.face, out);
  }
}

}  // namespace

// BandLines and samples of the band attribute for each profile: straight lines in u or v as such, others
// (B-rep edges along their pcurves, slanted tile edges) as polylines; linked from their faces.
void flattenBands(const Scene& scene, const std::vector<ContinuityProfile>& profiles, PreparedScene& out) {
  if (scene.continuity.attribute < 0) return;
  const LineAttribute shown = scene.attributes[static_cast<std::size_t>(scene.continuity.attribute)].line;
  for (shared::FaceParams& fp : out.faces) fp.firstBandLine = fp.bandLineCount = 0;
  for (const ContinuityProfile& p : profiles) {
    const ParamSegment& g = p.segment;
    shared::BandLine line{};
    if (p.straight && g.u0 == g.u1) {
      line.direction = 0;
      line.value = static_cast<float>(g.u0);
      line.from = static_cast<float>(g.v0);
      line.to = static_cast<float>(g.v1);
    } else if (p.straight && g.v0 == g.v1) {
      line.direction = 1;
      line.value = static_cast<float>(g.v0);
      line.from = static_cast<float>(g.u0);
      line.to = static_cast<float>(g.u1);
    } else {
      addPolylineBands(p, shown, out);
      ++out.bandPolylines;
      continue;
    }
    line.firstSample = static_cast<int>(out.bandSamples.size());
    line.sampleCount = static_cast<int>(p.values.size());
    for (std::size_t i = 0; i < p.values.size(); ++i)
      out.bandSamples.push_back(static_cast<float>(lineAttributeValue(shown, p, i)));
    addBandLine(line, p.face, out);
  }
}

}  // namespace ab
