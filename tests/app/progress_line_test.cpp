// ProgressLine (app/progress_line.h) on a pipe standing for the terminal: the line is drawn with "\r",
// names the phase with its percentage and time left, and is cleared at the end; nothing at all is written
// before the delay has passed or when it is off. progressText's wording is checked against hand-made snapshots.
#include "app/progress_line.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

namespace ab {
namespace {

using namespace std::chrono_literals;

// What a ProgressLine wrote to a pipe while `work` ran.
template <class Work>
std::string linesOf(bool on, std::chrono::milliseconds after, const Work& work) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  ::fcntl(fds[0], F_SETFL, O_NONBLOCK);
  {
    ProgressLine line(on, after, fds[1]);
    work(line.progress());
  }
  ::close(fds[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  return text;
}

TEST(ProgressLine, DrawsThePhaseAndClearsTheLineAtTheEnd) {
  const std::string text = linesOf(true, 0ms, [](Progress* progress) {
    ASSERT_NE(progress, nullptr);
    const ProgressPhase phase(progress, "rendering frames", 4);
    phase.tick(2);
    std::this_thread::sleep_for(400ms);
  });
  EXPECT_NE(text.find("\rrendering frames: 50% (about "), std::string::npos) << text;
  EXPECT_NE(text.find(" left)\x1b[K"), std::string::npos) << text;
  ASSERT_GE(text.size(), 4u);
  EXPECT_EQ(text.substr(text.size() - 4), "\r\x1b[K");  // nothing left on the line
}

TEST(ProgressLine, QuietBeforeTheDelay) {
  const std::string text = linesOf(true, 60'000ms, [](Progress* progress) {
    const ProgressPhase phase(progress, "loading", 0);
    std::this_thread::sleep_for(300ms);
  });
  EXPECT_EQ(text, "");
}

TEST(ProgressLine, OffMeansNoProgressAndNoOutput) {
  const std::string text = linesOf(false, 0ms, [](Progress* progress) {
    EXPECT_EQ(progress, nullptr);
    const ProgressPhase phase(progress, "loading", 0);
    std::this_thread::sleep_for(250ms);
  });
  EXPECT_EQ(text, "");
}

TEST(ProgressLine, TextNamesPhasePercentageAndTimeLeft) {
  EXPECT_EQ(progressText({"tessellating: vertices", 25, 100, 3.0}), "tessellating: vertices: 25% (about 9 s left)");
  EXPECT_EQ(progressText({"exporting", 1, 3, 100.0}), "exporting: 33% (about 3 min 20 s left)");
  EXPECT_EQ(progressText({"ranges", 0, 10, 1.0}), "ranges: 0%");
  EXPECT_EQ(progressText({"reading a.obj", 0, 0, 4.2}), "reading a.obj (4 s)");
}

}  // namespace
}  // namespace ab
