#pragma once
// ProgressLine: a command's progress on stderr, one line redrawn in place ("\r", cleared at the end): the
// phase, a percentage and an estimate of the time left. It draws only while stderr is a terminal and only
// once the command has run `after` (about 2 s), so short commands, scripts and pipes see exactly the bytes
// they saw without it. Off (progress() is null, no thread, nothing counted) with --quiet or when stderr is
// not a terminal. A drawing thread reads the Progress (base/progress.h) a few times a second; the work only
// ticks its counter.
#include "base/progress.h"

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace ab {

// The wait before the first line: 2 s, or AB_PROGRESS_AFTER_MS (milliseconds, >= 0) when set (tests use 0).
std::chrono::milliseconds progressDelay();

// "tessellating: 42% (about 12 s left)"; an unknown amount: "loading (3 s)".
std::string progressText(const Progress::Snapshot& snapshot);

class ProgressLine {
 public:
  // On when !quiet and stderr is a terminal.
  explicit ProgressLine(bool quiet);
  ProgressLine(bool on, std::chrono::milliseconds after, int fd);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // What the work ticks; null when off.
  Progress* progress() const { return progress_.get(); }
  // Stops drawing and clears the line (before a command prints its own lines on stderr); the destructor
  // does it too.
  void finish();

 private:
  void draw();

  std::unique_ptr<Progress> progress_;
  std::chrono::milliseconds after_{0};
  int fd_ = 2;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false, drawn_ = false;
  std::thread drawer_;
};

}  // namespace ab
