#pragma once
// Progress: how far long work has come, for whoever shows it (app/progress_line.h draws it on a terminal,
// the viewer as a progress bar). The work announces phases (a name and how many units it has) and ticks the
// units it finishes; a display reads snapshot() from another thread. A tick is one relaxed atomic add, so
// the workers of a parallel loop tick an item each without a lock; only starting and ending a phase lock.
// It is passed down as a context (a pointer, null when nobody watches: then nothing is counted at all),
// never reached through a global.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>

namespace ab {

class Progress {
 public:
  using Clock = std::chrono::steady_clock;

  // What a display shows: the running phase (empty: none), its units done of `total` (0: an unknown
  // amount) and the seconds since it began.
  struct Snapshot {
    std::string phase;
    std::uint64_t done = 0, total = 0;
    double phaseSeconds = 0.0;
  };
  // A phase as begin() found it, for end() to restore (phases nest: the enclosing one goes on after).
  struct Saved {
    std::string phase;
    std::uint64_t done = 0, total = 0;
    Clock::time_point start;
  };

  Saved begin(std::string_view phase, std::uint64_t total) {
    std::lock_guard<std::mutex> lock(mutex_);
    Saved saved{phase_, done_.load(std::memory_order_relaxed), total_, start_};
    phase_ = phase;
    total_ = total;
    start_ = Clock::now();
    done_.store(0, std::memory_order_relaxed);
    return saved;
  }
  void tick(std::uint64_t units = 1) { done_.fetch_add(units, std::memory_order_relaxed); }
  void end(Saved saved) {
    std::lock_guard<std::mutex> lock(mutex_);
    phase_ = std::move(saved.phase);
    total_ = saved.total;
    start_ = saved.start;
    done_.store(saved.done, std::memory_order_relaxed);
  }
  Snapshot snapshot() const {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::uint64_t done = done_.load(std::memory_order_relaxed);
    return {phase_, total_ > 0 ? std::min(done, total_) : done, total_,
            std::chrono::duration<double>(Clock::now() - start_).count()};
  }

 private:
  mutable std::mutex mutex_;
  std::string phase_;
  std::uint64_t total_ = 0;
  Clock::time_point start_ = Clock::now();
  std::atomic<std::uint64_t> done_{0};
};

// One phase of work on a Progress that may be null: begins when made, gives the enclosing phase back when
// destroyed. Cheap to tick from any thread.
class ProgressPhase {
 public:
  ProgressPhase(Progress* progress, std::string_view phase, std::uint64_t total) : progress_(progress) {
    if (progress_) saved_ = progress_->begin(phase, total);
  }
  ~ProgressPhase() {
    if (progress_) progress_->end(std::move(saved_));
  }
  ProgressPhase(const ProgressPhase&) = delete;
  ProgressPhase& operator=(const ProgressPhase&) = delete;
  void tick(std::uint64_t units = 1) const {
    if (progress_) progress_->tick(units);
  }

 private:
  Progress* progress_;
  Progress::Saved saved_;
};

}  // namespace ab
