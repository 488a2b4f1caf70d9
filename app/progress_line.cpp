#include "app/progress_line.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace ab {
namespace {

// The line is redrawn this often, or as often as the delay before it when that is shorter (at least every
// millisecond: tests set the delay to 0 and must see phases of a few milliseconds).
constexpr std::chrono::milliseconds kRedraw{100};

void writeAll(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // a closed terminal: the work goes on without its line
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

// "12 s", "3 min 20 s", "2 h 5 min".
std::string duration(double seconds) {
  const long s = std::lround(std::max(seconds, 0.0));
  char buf[48];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%ld s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%ld min %ld s", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld h %ld min", s / 3600, s / 60 % 60);
  return buf;
}

// Columns of the terminal on `fd` less one (a full line would wrap on some terminals); 0 when unknown.
std::size_t lineWidth(int fd) {
  winsize ws{};
  if (::ioctl(fd, TIOCGWINSZ, &ws) != 0 || ws.ws_col < 2) return 0;
  return static_cast<std::size_t>(ws.ws_col) - 1;
}

}  // namespace

std::chrono::milliseconds progressDelay() {
  if (const char* text = std::getenv("AB_PROGRESS_AFTER_MS")) {
    char* end = nullptr;
    const long ms = std::strtol(text, &end, 10);
    if (end != text && *end == 0 && ms >= 0) return std::chrono::milliseconds(ms);
  }
  return std::chrono::milliseconds(2000);
}

std::string progressText(const Progress::Snapshot& s) {
  if (s.total == 0) return s.phase + " (" + duration(s.phaseSeconds) + ")";
  const double fraction = static_cast<double>(s.done) / static_cast<double>(s.total);
  std::string text = s.phase + ": " + std::to_string(static_cast<int>(std::floor(100.0 * fraction))) + "%";
  if (s.done > 0 && s.done < s.total)
    text += " (about " + duration(s.phaseSeconds * (1.0 - fraction) / fraction) + " left)";
  return text;
}

ProgressLine::ProgressLine(bool quiet) : ProgressLine(!quiet && ::isatty(STDERR_FILENO), progressDelay(), 2) {}

ProgressLine::ProgressLine(bool on, std::chrono::milliseconds after, int fd) : after_(after), fd_(fd) {
  if (!on) return;
  progress_ = std::make_unique<Progress>();
  drawer_ = std::thread([this] { draw(); });
}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::finish() {
  if (!drawer_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  drawer_.join();
}

void ProgressLine::draw() {
  const auto start = std::chrono::steady_clock::now();
  std::string shown;
  const auto period = std::clamp(after_, std::chrono::milliseconds(1), kRedraw);
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, period, [this] { return stop_; })) {
    if (std::chrono::steady_clock::now() - start < after_) continue;
    const Progress::Snapshot s = progress_->snapshot();
    // Between phases the line goes, so that what a command prints there starts on a clean line.
    std::string line = s.phase.empty() ? std::string() : progressText(s);
    if (const std::size_t width = lineWidth(fd_); width > 0 && line.size() > width) line.resize(width);
    if (line == shown) continue;
    writeAll(fd_, "\r" + line + "\x1b[K");
    shown = std::move(line);
    drawn_ = true;
  }
  if (drawn_) writeAll(fd_, "\r\x1b[K");
}

}  // namespace ab
