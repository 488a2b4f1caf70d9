// parallelForShared (base/parallel_for.h): every item runs exactly once, whatever the thread count and the
// per-thread minimum, and the call returns only after all of them (the helpers are detached).
#include "base/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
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

}  // namespace
}  // namespace ab
