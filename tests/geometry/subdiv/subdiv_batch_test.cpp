// SubdivFace::batchEvaluator against the point-by-point path (SubdivFace::evaluate + computeAttributes) and
// against Bfr (SubdivBfrReference), at 1000 seeded points per face type of subdiv_test_meshes.h: runs of
// points on one face as the product's bulk paths hand them over (tessellation rows inside one patch, patch
// cell edges at multiples of 1/64, scattered points, points off the surface). The batch takes the same
// locate, patch basis and sums, so it equals the pointwise path bit for bit (stronger than the 1e-12
// relative asked for), and Bfr to the face type's tolerance. SubdivFace::position equals evaluate's P bit for bit.
#include "geometry/model/attribute_sampler.h"
#include "geometry/model/attributes.h"
#include "geometry/subdiv/subdiv_bfr.h"
#include "geometry/subdiv/subdiv_surface.h"
#include "tests/geometry/subdiv/subdiv_test_meshes.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace ab {
namespace {

// Bit for bit, NaN equal to NaN (the quiet NaNs of one path are those of the other).
bool sameBits(const GeometricAttributes& a, const GeometricAttributes& b) {
  const double x[16] = {a.point.x, a.point.y, a.point.z, a.normal.x, a.normal.y, a.normal.z, a.su, a.sv,
                        a.suv,     a.suu,     a.svv,     a.n,        a.K,        a.H,        a.k1, a.k2};
  const double y[16] = {b.point.x, b.point.y, b.point.z, b.normal.x, b.normal.y, b.normal.z, b.su, b.sv,
                        b.suv,     b.suu,     b.svv,     b.n,        b.K,        b.H,        b.k1, b.k2};
  for (int k = 0; k < 16; ++k)
    if (!(std::isnan(x[k]) ? std::isnan(y[k]) : std::memcmp(&x[k], &y[k], sizeof(double)) == 0)) return false;
  return true;
}

// A run of points on one face: a row of a tessellation grid (many points per patch cell), points on the
// cell edges of the deepest patches (multiples of 1/64), or scattered points (returns true); a few beyond
// [0,1].
bool makeRun(std::mt19937_64& rng, std::vector<double>& s, std::vector<double>& t) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int kind = static_cast<int>(rng() % 3), count = 1 + static_cast<int>(rng() % 40);
  const double row = unit(rng);
  s.clear(), t.clear();
  for (int i = 0; i < count; ++i) {
    if (kind == 0) {
      s.push_back(static_cast<double>(i) / std::max(1, count - 1)), t.push_back(row);
    } else if (kind == 1) {
      s.push_back(static_cast<double>(rng() % 65) / 64.0), t.push_back(static_cast<double>(rng() % 65) / 64.0);
    } else {
      s.push_back(unit(rng)), t.push_back(unit(rng));
    }
  }
  if (rng() % 8 == 0) s.back() = 1.0 + 1e-13;  // within the parameter slack of a printed edge value
  return kind == 2;
}

TEST(SubdivBatch, EqualsPointwiseAndBfrAtRandomPointsOfEveryFaceType) {
  std::uint64_t seed = 100;
  for (const test::FaceType& type : test::subdivFaceTypes()) {
    const SurfaceModel model = buildSubdivModel(type.mesh, type.scheme);
    const SubdivBfrReference bfr(type.mesh, type.scheme);
    std::mt19937_64 rng(seed++);
    std::vector<double> s, t;
    std::vector<GeometricAttributes> batch, pointwise, reference;
    int differing = 0, differingPositions = 0, onSurface = 0;
    while (batch.size() < 1000) {
      const int f = static_cast<int>(rng() % model.faces.size());
      const Surface& face = *model.faces[static_cast<size_t>(f)].surface;
      const std::unique_ptr<BatchAttributeEvaluator> evaluator = face.batchEvaluator();
      ASSERT_NE(evaluator, nullptr) << type.name;
      // Bfr at the scattered points: on the edges between patches (where Gregory end caps meet their
      // neighbours only with C0 continuity) either side is right, and beyond [0,1] Bfr clamps.
      const bool scattered = makeRun(rng, s, t);
      std::vector<GeometricAttributes> out(s.size());
      evaluator->evaluate(s, t, out);
      for (size_t i = 0; i < s.size(); ++i) {
        const GeometricAttributes want = computeAttributes(face.evaluate(s[i], t[i]));
        if (!sameBits(out[i], want)) ++differing;
        GeometricAttributes position = want;  // Surface::position: P alone, evaluate's bit for bit
        position.point = face.position(s[i], t[i]);
        if (!sameBits(position, want)) ++differingPositions;
        if (std::isnan(want.point.x) || !scattered || s[i] > 1.0) continue;
        ++onSurface;
        batch.push_back(out[i]);
        reference.push_back(computeAttributes(bfr.evaluate(f, s[i], t[i])));
      }
    }
    EXPECT_EQ(differing, 0) << type.name;
    EXPECT_EQ(differingPositions, 0) << type.name;
    EXPECT_GE(onSurface, 1000) << type.name;
    // Against Bfr: P and the derivative lengths, each relative to its largest magnitude over the samples.
    auto fields = [](const GeometricAttributes& a) {
      return std::vector<double>{a.point.x, a.point.y, a.point.z, a.su, a.sv, a.suv, a.suu, a.svv};
    };
    std::vector<double> scale(8, 1e-300);
    for (const GeometricAttributes& r : reference)
      for (int k = 0; k < 8; ++k) scale[static_cast<size_t>(k)] = std::max(scale[k], std::abs(fields(r)[k]));
    scale[0] = scale[1] = scale[2] = std::max({scale[0], scale[1], scale[2]});
    double worst = 0.0;
    for (size_t i = 0; i < batch.size(); ++i) {
      const std::vector<double> a = fields(batch[i]), b = fields(reference[i]);
      for (int k = 0; k < 8; ++k) {
        const double e = std::abs(a[k] - b[k]) / scale[static_cast<size_t>(k)];
        worst = std::isnan(e) ? INFINITY : std::max(worst, e);
      }
    }
    EXPECT_LE(worst, type.tolerance) << type.name;
  }
}

// The model-level sampler (tessellation vertices, ranges, export --grid) takes the batch path for subdivision
// faces: its values equal the scalar path's bit for bit, over runs of many faces and several threads.
TEST(SubdivBatch, SamplerBatchPathEqualsScalarPath) {
  for (const test::FaceType& type : test::subdivFaceTypes()) {
    const SurfaceModel model = buildSubdivModel(type.mesh, type.scheme);
    std::mt19937_64 rng(7);
    std::vector<SurfaceLocation> where;
    std::vector<double> s, t;
    while (where.size() < 5000) {
      const int f = static_cast<int>(rng() % model.faces.size());
      makeRun(rng, s, t);
      for (size_t i = 0; i < s.size(); ++i) where.push_back({f, s[i], t[i]});
    }
    std::vector<GeometricAttributes> batch(where.size()), scalar(where.size());
    auto into = [](std::vector<GeometricAttributes>& out) {
      return [&out](std::size_t first, std::span<const GeometricAttributes> values) {
        std::copy(values.begin(), values.end(), out.begin() + static_cast<std::ptrdiff_t>(first));
      };
    };
    evaluateAttributes(model, where, 2, into(batch), EvaluationPath::Batch);
    evaluateAttributes(model, where, 2, into(scalar), EvaluationPath::Scalar);
    int differing = 0;
    for (size_t i = 0; i < where.size(); ++i) differing += sameBits(batch[i], scalar[i]) ? 0 : 1;
    EXPECT_EQ(differing, 0) << type.name;
  }
}

// SubdivFace::evaluateGrid (the tessellation planner's span samples) is evaluate() at every grid point, bit
// for bit, on every face type: regular faces take the shared-rows grid path, the others evaluate per point.
TEST(SubdivBatch, EvaluateGridEqualsPointwise) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const test::FaceType& type : test::subdivFaceTypes()) {
    const SurfaceModel model = buildSubdivModel(type.mesh, type.scheme);
    int differing = 0;
    for (size_t f = 0; f < model.faces.size(); ++f) {
      const Surface& face = *model.faces[f].surface;
      std::vector<double> us(1 + rng() % 9), vs(1 + rng() % 9);
      for (double& u : us) u = unit(rng);
      for (double& v : vs) v = unit(rng);
      us[0] = 0.0, vs.back() = 1.0;
      std::vector<SurfaceSample> grid(us.size() * vs.size());
      face.evaluateGrid(us, vs, grid);
      for (size_t b = 0; b < vs.size(); ++b)
        for (size_t a = 0; a < us.size(); ++a)
          differing +=
              sameBits(computeAttributes(grid[a + b * us.size()]), computeAttributes(face.evaluate(us[a], vs[b]))) ? 0
                                                                                                                   : 1;
    }
    EXPECT_EQ(differing, 0) << type.name;
  }
}

// SubdivFace::controlHullBox (what `info` skips faces by) holds the face: every point of a 33 x 33 grid lies
// in the box, on every face type; regular faces without a boundary have one, Gregory end caps and boundary
// patches none.
TEST(SubdivBatch, ControlHullBoxHoldsTheFace) {
  for (const test::FaceType& type : test::subdivFaceTypes()) {
    const SurfaceModel model = buildSubdivModel(type.mesh, type.scheme);
    int outside = 0, hulls = 0;
    for (const ModelFace& f : model.faces) {
      glm::dvec3 lo, hi;
      const auto& face = static_cast<const SubdivFace&>(*f.surface);
      if (!face.controlHullBox(lo, hi)) continue;
      EXPECT_TRUE(face.isRegular()) << type.name;
      ++hulls;
      for (int j = 0; j <= 32; ++j)
        for (int i = 0; i <= 32; ++i) {
          const glm::dvec3 p = face.position(i / 32.0, j / 32.0);
          if (std::isnan(p.x)) continue;
          outside += glm::all(glm::greaterThanEqual(p, lo)) && glm::all(glm::lessThanEqual(p, hi)) ? 0 : 1;
        }
    }
    EXPECT_EQ(outside, 0) << type.name;
    RecordProperty("hulls_" + type.name, hulls);
  }
}

}  // namespace
}  // namespace ab
