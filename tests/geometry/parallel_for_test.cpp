// parallelForShared (base/parallel_for.h): every item runs exactly once, whatever the thread count and the
// per-thread minimum, and the call returns only after all of them (the helpers are detached or pooled).
#include "base/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>
#include <vector>

namespace ab {
namespace {

TEST(ParallelForShared, RunsEveryItemOnceBeforeReturning) {
  for (std::size_t count : {0u, 1u, 7u, 64u, 1000u})
    for (int threads : {1, 2, 4, 8})
      for (std::size_t minimum : {1u, 16u, 5000u}) {
        std::vector<std::atomic<int>> hits(count);
        parallelForShared(count, threads, minimum, [&](std::size_t i) {
          if (i % 97 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));  // uneven items
          hits[i].fetch_add(1);
        });
        for (std::size_t i = 0; i < count; ++i)
          ASSERT_EQ(hits[i].load(), 1) << "item " << i << " of " << count << ", " << threads << " threads";
      }
}

TEST(ParallelForShared, StaysOnTheCallingThreadBelowTheMinimum) {
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> elsewhere{0};
  parallelForShared(31, 8, 16, [&](std::size_t) {
    if (std::this_thread::get_id() != caller) elsewhere.fetch_add(1);
  });
  EXPECT_EQ(elsewhere.load(), 0);
}

// The kept helper pool serves one call at a time: a call from inside a body (nested) and calls from two
// threads at once find it busy and start their own helpers; every item still runs once, and calls right
// after each other (helpers woken, not started) too.
TEST(ParallelForShared, NestedConcurrentAndBackToBackCallsRunEveryItemOnce) {
  std::vector<std::atomic<int>> hits(64 * 16);
  parallelForShared(64, 2, 1, [&](std::size_t i) {
    parallelForShared(16, 2, 1, [&](std::size_t j) { hits[i * 16 + j].fetch_add(1); });
  });
  for (std::size_t k = 0; k < hits.size(); ++k) ASSERT_EQ(hits[k].load(), 1) << "nested item " << k;
  std::vector<std::atomic<int>> a(5000), b(5000);
  auto many = [](std::vector<std::atomic<int>>& h) {
    for (int round = 0; round < 50; ++round)
      parallelForShared(h.size(), 4, 1, [&](std::size_t i) { h[i].fetch_add(1); });
  };
  std::thread other([&] { many(b); });
  many(a);
  other.join();
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].load(), 50) << "item " << k;
    ASSERT_EQ(b[k].load(), 50) << "item " << k;
  }
}

// A forked child (as the isolated CAD reader is) has none of the parent's pool threads: its calls start
// their own helpers and finish.
TEST(ParallelForShared, ForkedChildDoesNotWaitForThePool) {
  std::vector<std::atomic<int>> warm(64);
  parallelForShared(warm.size(), 2, 1, [&](std::size_t i) { warm[i].fetch_add(1); });  // the pool exists now
  GTEST_FLAG_SET(death_test_style, "fast");  // plain fork of this process, pool threads and all
  EXPECT_EXIT(
      {
        std::vector<std::atomic<int>> hits(1000);
        for (int round = 0; round < 20; ++round)
          parallelForShared(hits.size(), 2, 1, [&](std::size_t i) { hits[i].fetch_add(1); });
        for (const std::atomic<int>& h : hits)
          if (h.load() != 20) std::_Exit(1);
        std::_Exit(0);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace ab
