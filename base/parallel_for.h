#pragma once
// parallelFor: runs body(i) for i in [0, count) on a few std::threads. Indices are handed out in fixed
// contiguous chunks, so a body that writes only to slot i gives the same result for any thread count.
// body must not throw (evaluation code in hot loops reports NaN instead).
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <memory>
#include <thread>
#include <vector>

namespace ab {

// threads <= 0: std::thread::hardware_concurrency(). Small counts run on the calling thread.
template <class Body>
void parallelFor(std::size_t count, int threads, const Body& body) {
  std::size_t workers = threads > 0 ? static_cast<std::size_t>(threads) : std::thread::hardware_concurrency();
  workers = std::clamp<std::size_t>(workers, 1, std::max<std::size_t>(count, 1));
  if (workers == 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  // The calling thread takes the first chunk itself: one thread fewer to start, and no idle wait for
  // a new thread to be scheduled on a loaded machine.
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t w = 1; w < workers; ++w) {
    const std::size_t begin = count * w / workers, end = count * (w + 1) / workers;
    pool.emplace_back([&body, begin, end] {
      for (std::size_t i = begin; i < end; ++i) body(i);
    });
  }
  for (std::size_t i = 0, end = count / workers; i < end; ++i) body(i);
  for (std::thread& t : pool) t.join();
}

// parallelForShared: the same contract (body(i) writes only what item i owns, so results do not depend
// on the thread count), but items are handed out one by one from a shared counter, so uneven items
// (faces of very different sizes) balance, and the call returns once every item is done: a helper that the
// scheduler starts late (up to milliseconds on a loaded machine) finds nothing left and does not hold up the
// caller (the helpers are detached and share only the counters with it, so they may outlive the call).
// `minPerThread`: items below which a further thread is not worth its start; count < 2 * minPerThread runs
// on the calling thread alone.
template <class Body>
void parallelForShared(std::size_t count, int threads, std::size_t minPerThread, const Body& body) {
  std::size_t workers = threads > 0 ? static_cast<std::size_t>(threads) : std::thread::hardware_concurrency();
  workers =
      std::clamp<std::size_t>(workers, 1, std::max<std::size_t>(count / std::max<std::size_t>(minPerThread, 1), 1));
  if (workers == 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  struct Shared {
    std::atomic<std::size_t> next{0}, done{0};
    std::size_t count = 0;
    const Body* body = nullptr;
  };
  auto shared = std::make_shared<Shared>();
  shared->count = count;
  shared->body = &body;
  // Only a claimed item (i < count) touches body, and the caller waits for every claimed item to finish.
  auto run = [](Shared& s) {
    for (std::size_t i; (i = s.next.fetch_add(1, std::memory_order_relaxed)) < s.count;) {
      (*s.body)(i);
      if (s.done.fetch_add(1, std::memory_order_acq_rel) + 1 == s.count) s.done.notify_all();
    }
  };
  for (std::size_t w = 1; w < workers; ++w) std::thread([shared, run] { run(*shared); }).detach();
  run(*shared);
  for (std::size_t d; (d = shared->done.load(std::memory_order_acquire)) < count;) shared->done.wait(d);
}

}  // namespace ab
