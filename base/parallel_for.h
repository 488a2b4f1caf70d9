#pragma once
// parallelFor: runs body(i) for i in [0, count) on a few std::threads. Indices are handed out in fixed
// contiguous chunks, so a body that writes only to slot i gives the same result for any thread count.
// body must not throw (evaluation code in hot loops reports NaN instead).
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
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

namespace parallel_detail {

// Helper threads for parallelForShared, started on first use (as many as a call has asked for so far, at
// most kMaxHelpers) and then woken per call: a loop of a few milliseconds (the B-rep mesher's phases on a
// 160-face part) does not pay a thread start per helper and phase, and a woken helper starts sooner than a
// new thread. One call uses them at a time; a nested or concurrent call (the pool busy) starts detached
// helpers of its own instead. Never destroyed: its threads wait, detached, until the process ends.
class HelperPool {
 public:
  static constexpr std::size_t kMaxHelpers = 64;
  static constexpr std::chrono::microseconds kSpin{200};
  static HelperPool& instance() {
    static HelperPool* pool = new HelperPool;
    return *pool;
  }
  // Hands `task` to `helpers` pool threads, each calling it once; false (nothing posted) when the pool is
  // held by another call. The caller must call release() after its loop, whether or not helpers came.
  bool post(std::function<void()> task, std::size_t helpers) {
    // A forked child (the isolated CAD reader) has none of the pool's threads and may hold its mutex in
    // whatever state the fork left it: it does not use the pool.
    if (::getpid() != owner_) return false;
    if (busy_.exchange(true, std::memory_order_acquire)) return false;
    helpers = std::min(helpers, kMaxHelpers);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_ = std::make_shared<const std::function<void()>>(std::move(task));
      slots_ = helpers;
      generation_.fetch_add(1, std::memory_order_release);
      for (; started_ < helpers; ++started_) std::thread([this] { work(); }).detach();
    }
    wake_.notify_all();
    return true;
  }
  void release() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      slots_ = 0;  // a helper that wakes only now does not join (the task would find nothing left anyway)
      task_.reset();
    }
    busy_.store(false, std::memory_order_release);
  }

 private:
  void work() {
    std::uint64_t seen = 0;
    for (;;) {
      // A short spin before sleeping: a caller's loops often come in a row (the B-rep mesher's phases, a
      // few hundred microseconds each with short serial steps between them), and a helper asleep in the
      // condition variable takes tens of microseconds to run again once woken (more on a virtual machine).
      const auto spinUntil = std::chrono::steady_clock::now() + kSpin;
      while (generation_.load(std::memory_order_acquire) == seen && std::chrono::steady_clock::now() < spinUntil)
        for (int k = 0; k < 64; ++k) pause();
      std::shared_ptr<const std::function<void()>> task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return generation_.load(std::memory_order_relaxed) != seen && slots_ > 0; });
        seen = generation_.load(std::memory_order_relaxed);
        --slots_;
        task = task_;
      }
      (*task)();
    }
  }
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#elif defined(__aarch64__)
    asm volatile("yield");
#endif
  }

  const pid_t owner_ = ::getpid();
  std::atomic<bool> busy_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::shared_ptr<const std::function<void()>> task_;
  std::atomic<std::uint64_t> generation_{0};
  std::size_t slots_ = 0, started_ = 0;
};

}  // namespace parallel_detail

// parallelForShared: the same contract (body(i) writes only what item i owns, so results do not depend
// on the thread count), but items are handed out in shrinking runs from a shared counter, so uneven items
// (faces of very different sizes) balance, and the call returns once every item is done: a helper that the
// scheduler starts late (up to milliseconds on a loaded machine) finds nothing left and does not hold up the
// caller (helpers share only the counters with it, so they may outlive the call). Helpers come from
// parallel_detail::HelperPool (kept threads, woken per call), or are started and detached when the pool is busy.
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
    std::size_t count = 0, divisor = 1;
    const Body* body = nullptr;
  };
  auto shared = std::make_shared<Shared>();
  shared->count = count;
  shared->divisor = 4 * workers;
  shared->body = &body;
  // Claims are guided (as OpenMP's schedule(guided)): each takes 1/(4 workers) of what is left, at least one
  // item, so a loop of many small items (the mesher's edges and knot spans, about a microsecond each) touches
  // the shared counters a few dozen times instead of once per item, and threads write neighbouring output
  // slots only at claim ends; the last claims are single items, so uneven items still balance.
  // Only a claimed item (i < count) touches body, and the caller waits for every claimed item to finish.
  auto run = [](Shared& s) {
    for (std::size_t begin = s.next.load(std::memory_order_relaxed);;) {
      if (begin >= s.count) return;
      const std::size_t end = begin + std::max<std::size_t>((s.count - begin) / s.divisor, 1);
      if (!s.next.compare_exchange_weak(begin, end, std::memory_order_relaxed)) continue;  // begin reloaded
      for (std::size_t i = begin; i < end; ++i) (*s.body)(i);
      if (s.done.fetch_add(end - begin, std::memory_order_acq_rel) + (end - begin) == s.count) s.done.notify_all();
      begin = s.next.load(std::memory_order_relaxed);
    }
  };
  parallel_detail::HelperPool& pool = parallel_detail::HelperPool::instance();
  const bool pooled = pool.post([shared, run] { run(*shared); }, workers - 1);
  if (!pooled)
    for (std::size_t w = 1; w < workers; ++w) std::thread([shared, run] { run(*shared); }).detach();
  run(*shared);
  for (std::size_t d; (d = shared->done.load(std::memory_order_acquire)) < count;) shared->done.wait(d);
  if (pooled) pool.release();
}

}  // namespace ab
