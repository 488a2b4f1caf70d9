// GlRenderer's value cache (the viewer's): frames drawn from the cached per-pixel values must be the
// frames an uncached renderer draws, while the lenses crawl, after the camera moves (the cache must be
// refilled, not reused) and with the data target; background "none" bypasses the cache.
#include "render_fixtures.h"

#include "render/gl_renderer.h"
#include "render/picking.h"
#include "render/prepared_scene.h"

#include <gtest/gtest.h>

#include <cstring>

namespace ab {
namespace {

constexpr int kWidth = 160, kHeight = 120;

struct Pair {
  PreparedScene prepared;
  GlRenderer plain, cached;
  explicit Pair(const LoadedScene& example)
      : prepared(prepareScene(example.scene, example.model, example.prepareOptions())),
        plain(test::testContext()),
        cached(test::testContext()) {
    cached.setValueCache(true);
    plain.setScene(prepared);
    cached.setScene(prepared);
  }
  CameraView view(double azimuth) {
    CameraView v = renderCameraView(prepared, kWidth, kHeight);
    if (azimuth != 0.0) {
      CameraSpec spec = prepared.scene.camera;
      spec.azimuth += azimuth;
      v = makeCameraView(spec, 0.5 * (prepared.boundsMin + prepared.boundsMax), prepared.radius, kWidth, kHeight);
    }
    return v;
  }
};

// Number of pixels whose colour differs (any channel), and whether coverage and data agree bit for bit.
std::size_t differingPixels(const RenderResult& a, const RenderResult& b) {
  std::size_t n = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (std::memcmp(a.color.pixel(x, y), b.color.pixel(x, y), 3) != 0) ++n;
  return n;
}

TEST(ValueCache, CachedFramesEqualUncachedFrames) {
  Pair r(test::loadExample("torus_2x2.scene.json"));
  ASSERT_EQ(r.prepared.scene.evaluation, Evaluation::Exact);
  RenderResult previous;
  for (double azimuth : {0.0, 40.0}) {
    const CameraView view = r.view(azimuth);
    for (double seconds : {0.0, 0.7, 1.9}) {
      const shared::UniformBlock block = makeUniformBlock(r.prepared, kWidth, kHeight, seconds);
      const bool readData = seconds == 0.7;
      const RenderResult a = r.plain.render(view, block, readData);
      const RenderResult b = r.cached.render(view, block, readData);
      ASSERT_EQ(a.covered, b.covered) << "azimuth +" << azimuth << ", t " << seconds;
      EXPECT_GT(std::count(a.covered.begin(), a.covered.end(), 1), kWidth * kHeight / 4);
      EXPECT_EQ(differingPixels(a, b), 0u) << "azimuth +" << azimuth << ", t " << seconds;
      if (readData) {
        ASSERT_EQ(a.data.size(), b.data.size());
        std::size_t differ = 0;
        for (std::size_t i = 0; i < a.data.size(); ++i)
          if (std::memcmp(&a.data[i], &b.data[i], sizeof a.data[i]) != 0) ++differ;
        EXPECT_EQ(differ, 0u) << "data target, azimuth +" << azimuth;
      }
      // The frames themselves change (the lenses crawl, the camera turns): the comparison is not of
      // one picture with itself.
      if (!previous.covered.empty()) {
        EXPECT_GT(differingPixels(previous, a), 100u);
      }
      previous = a;
    }
  }
}

TEST(ValueCache, BackgroundNoneIsNotCached) {
  LoadedScene example = test::loadExample("torus_2x2.scene.json");
  example.scene.background = BackgroundMode::None;
  Pair r(example);
  const CameraView view = r.view(0.0);
  for (double seconds : {0.0, 1.3}) {
    const shared::UniformBlock block = makeUniformBlock(r.prepared, kWidth, kHeight, seconds);
    const RenderResult a = r.plain.render(view, block), b = r.cached.render(view, block);
    ASSERT_EQ(a.covered, b.covered);
    EXPECT_EQ(differingPixels(a, b), 0u) << "t " << seconds;
  }
}

}  // namespace
}  // namespace ab
