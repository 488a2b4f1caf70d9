// parallelForShared and parallelInvoke (base/parallel_for.h): every item runs exactly once, whatever the thread
// count and the per-thread minimum, and the call returns only after all of them (the helpers are detached or
// pooled).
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

// Each worker starts on its own share (the caller on the first); one that runs out steals from the back of
// another's. Here the caller's first item waits until some other thread has run an item of the caller's share,
// which only a steal can do: without stealing the helper stops after its own share and the wait times out.
TEST(ParallelForShared, IdleWorkersStealFromTheOthersShares) {
  const std::thread::id caller = std::this_thread::get_id();
  constexpr std::size_t kCount = 64;
  std::vector<std::atomic<int>> hits(kCount);
  std::atomic<bool> stolen{false}, timedOut{false};
  parallelForShared(kCount, 2, 1, [&](std::size_t i) {
    hits[i].fetch_add(1);
    if (i < kCount / 2 && std::this_thread::get_id() != caller) stolen = true;
    if (i == 0) {
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (!stolen && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      timedOut = !stolen;
    }
  });
  EXPECT_FALSE(timedOut.load()) << "no other thread took an item of the caller's share";
  for (std::size_t i = 0; i < kCount; ++i) ASSERT_EQ(hits[i].load(), 1) << "item " << i;
}

// parallelInvoke runs the first body on the calling thread and the second once, on a helper or (one thread, or
// the pool busy in a nested call) on the caller after the first.
TEST(ParallelInvoke, RunsBothOnceTheFirstOnTheCaller) {
  const std::thread::id caller = std::this_thread::get_id();
  for (int threads : {1, 2, 4}) {
    std::atomic<int> first{0}, second{0};
    std::thread::id firstOn;
    parallelInvoke(
        threads,
        [&] {
          firstOn = std::this_thread::get_id();
          first.fetch_add(1);
        },
        [&] { second.fetch_add(1); });
    EXPECT_EQ(first.load(), 1);
    EXPECT_EQ(second.load(), 1);
    EXPECT_EQ(firstOn, caller);
  }
  std::vector<std::atomic<int>> hits(2 * 32);
  parallelForShared(32, 2, 1, [&](std::size_t i) {
    parallelInvoke(
        2, [&] { hits[2 * i].fetch_add(1); }, [&] { hits[2 * i + 1].fetch_add(1); });
  });
  for (std::size_t k = 0; k < hits.size(); ++k) ASSERT_EQ(hits[k].load(), 1) << "nested body " << k;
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
