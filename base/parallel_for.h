#pragma once
// parallelFor: runs body(i) for i in [0, count) on a few std::threads. Indices are handed out in fixed
// contiguous chunks, so a body that writes only to slot i gives the same result for any thread count.
// body must not throw (evaluation code in hot loops reports NaN instead).
#include <pthread.h>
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

// std::thread::hardware_concurrency(), asked once: glibc reads it from /sys on every call (an open, a read
// and a close, tens of microseconds on a virtual machine), which a loop asking per face (a tessellation of
// 1M subdivision faces) pays a million times.
inline std::size_t hardwareThreads() {
  static const std::size_t n = std::max<std::size_t>(1, std::thread::hardware_concurrency());
  return n;
}

// threads <= 0: hardwareThreads(). Small counts run on the calling thread.
template <class Body>
void parallelFor(std::size_t count, int threads, const Body& body) {
  std::size_t workers = threads > 0 ? static_cast<std::size_t>(threads) : hardwareThreads();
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
    // whatever state the fork left it: it does not use the pool. (A flag set by a fork handler, not a getpid()
    // per call: a system call costs about a microsecond on these virtual machines, five per B-rep mesh.)
    if (forkedChild().load(std::memory_order_relaxed)) return false;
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

  HelperPool() {
    ::pthread_atfork(nullptr, nullptr, [] { forkedChild().store(true, std::memory_order_relaxed); });
  }
  static std::atomic<bool>& forkedChild() {
    static std::atomic<bool> flag{false};
    return flag;
  }
  std::atomic<bool> busy_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::shared_ptr<const std::function<void()>> task_;
  std::atomic<std::uint64_t> generation_{0};
  std::size_t slots_ = 0, started_ = 0;
};

}  // namespace parallel_detail

// parallelForShared: the same contract (body(i) writes only what item i owns, so results do not depend
// on the thread count), but uneven items (faces of very different sizes) balance, and the call returns once
// every item is done: a helper that the scheduler starts late (up to milliseconds on a loaded machine) finds
// nothing left and does not hold up the caller (helpers share only the counters with it, so they may outlive
// the call). Helpers come from parallel_detail::HelperPool (kept threads, woken per call), or are started and
// detached when the pool is busy.
// Each worker owns a contiguous share of the items (the caller the first) and takes runs from its front; a
// worker out of items steals half of what another has left, from the back. Items therefore stay on the same
// thread from one call to the next (a mesher called again on the same model finds its faces' data in that
// core's cache instead of the other core's, which costs a few hundred nanoseconds per line on a virtual
// machine), claims touch a counter no other worker is using, and threads write neighbouring output slots only
// where a share ends.
// `minPerThread`: items below which a further thread is not worth its start; count < 2 * minPerThread runs
// on the calling thread alone.
template <class Body>
void parallelForShared(std::size_t count, int threads, std::size_t minPerThread, const Body& body) {
  std::size_t workers = threads > 0 ? static_cast<std::size_t>(threads) : hardwareThreads();
  workers =
      std::clamp<std::size_t>(workers, 1, std::max<std::size_t>(count / std::max<std::size_t>(minPerThread, 1), 1));
  workers = std::min(workers, parallel_detail::HelperPool::kMaxHelpers + 1);
  if (workers == 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  if (count > 0xffffffffu) {  // shares are packed as two 32-bit bounds: split such a loop statically
    parallelFor(count, static_cast<int>(workers), body);
    return;
  }
  struct alignas(64) Share {  // [begin, end) packed as begin << 32 | end, one cache line per worker
    std::atomic<std::uint64_t> bounds{0};
  };
  struct Shared {
    std::unique_ptr<Share[]> shares;
    std::atomic<std::size_t> done{0}, nextWorker{1};
    std::size_t count = 0, workers = 0;
    const Body* body = nullptr;
  };
  auto shared = std::make_shared<Shared>();
  shared->shares = std::make_unique<Share[]>(workers);
  shared->count = count;
  shared->workers = workers;
  shared->body = &body;
  for (std::size_t w = 0; w < workers; ++w)
    shared->shares[w].bounds.store((std::uint64_t{count * w / workers} << 32) | (count * (w + 1) / workers),
                                   std::memory_order_relaxed);
  // Takes a run from the front of share `w` (its owner: an eighth of what is left, at least one item) or from its
  // back (a thief: half of what is left) as [first, last); false when the share is empty.
  auto take = [](Shared& s, std::size_t w, bool front, std::size_t& first, std::size_t& last) {
    std::atomic<std::uint64_t>& bounds = s.shares[w].bounds;
    for (std::uint64_t b = bounds.load(std::memory_order_relaxed);;) {
      const std::size_t begin = static_cast<std::size_t>(b >> 32), end = static_cast<std::size_t>(b & 0xffffffffu);
      if (begin >= end) return false;
      const std::size_t n = front ? std::max<std::size_t>((end - begin) / 8, 1) : (end - begin + 1) / 2;
      first = front ? begin : end - n;
      last = front ? begin + n : end;
      const std::uint64_t next = front ? (std::uint64_t{last} << 32) | end : (std::uint64_t{begin} << 32) | first;
      if (bounds.compare_exchange_weak(b, next, std::memory_order_relaxed)) return true;
    }
  };
  // Only a claimed item (i < count) touches body, and the caller waits for every claimed item to finish.
  auto run = [take](Shared& s, std::size_t w) {
    auto work = [&s](std::size_t first, std::size_t last) {
      for (std::size_t i = first; i < last; ++i) (*s.body)(i);
      if (s.done.fetch_add(last - first, std::memory_order_acq_rel) + (last - first) == s.count) s.done.notify_all();
    };
    std::size_t first = 0, last = 0;
    while (take(s, w, true, first, last)) work(first, last);
    for (bool stole = true; stole;) {
      stole = false;
      for (std::size_t k = 1; k < s.workers; ++k)
        while (take(s, (w + k) % s.workers, false, first, last)) work(first, last), stole = true;
    }
  };
  auto helper = [shared, run] {
    const std::size_t w = shared->nextWorker.fetch_add(1, std::memory_order_relaxed);
    if (w < shared->workers) run(*shared, w);
  };
  parallel_detail::HelperPool& pool = parallel_detail::HelperPool::instance();
  const bool pooled = pool.post(helper, workers - 1);
  if (!pooled)
    for (std::size_t w = 1; w < workers; ++w) std::thread(helper).detach();
  run(*shared, 0);
  for (std::size_t d; (d = shared->done.load(std::memory_order_acquire)) < count;) shared->done.wait(d);
  if (pooled) pool.release();
}

// parallelInvoke: runs `first` on the calling thread and `second` on a pool helper at the same time, and
// returns when both are done; with threads < 2 (or the pool held by another call) both run here, first then
// second. The caller keeps what `first` allocates and builds (the B-rep mesher's OpenMesh connectivity lives
// on in the result), and runs `second` itself when no helper has started it by the time `first` is done.
// Bodies must not throw.
template <class First, class Second>
void parallelInvoke(int threads, const First& first, const Second& second) {
  const int workers = threads > 0 ? threads : static_cast<int>(hardwareThreads());
  if (workers < 2) {
    first();
    second();
    return;
  }
  struct Shared {
    std::atomic<int> state{0};  // 0 waiting, 1 taken by a helper, 2 done by it, 3 taken by the caller
    const Second* second = nullptr;
  };
  auto shared = std::make_shared<Shared>();
  shared->second = &second;
  parallel_detail::HelperPool& pool = parallel_detail::HelperPool::instance();
  // A helper that wakes after the caller took `second` finds state 3 and touches nothing else.
  const bool pooled = pool.post(
      [shared] {
        int expected = 0;
        if (!shared->state.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) return;
        (*shared->second)();
        shared->state.store(2, std::memory_order_release);
        shared->state.notify_all();
      },
      1);
  first();
  int expected = 0;
  if (!pooled || shared->state.compare_exchange_strong(expected, 3, std::memory_order_acq_rel)) {
    second();
  } else {
    for (int s; (s = shared->state.load(std::memory_order_acquire)) != 2;) shared->state.wait(s);
  }
  if (pooled) pool.release();
}

}  // namespace ab
