// runIsolated: what the child returns, throws, or dies of comes back as the matching status; the parent
// survives segfaults, runaway allocation and endless loops; no state set in the child reaches the parent.
#include "io/isolated_call.h"

#include <gtest/gtest.h>

#include <csignal>
#include <new>
#include <stdexcept>
#include <vector>

namespace ab {
namespace {

using S = IsolatedOutcome::Status;

IsolationLimits limits(double seconds = 20.0) { return {std::uint64_t{1} << 30, seconds}; }

TEST(IsolatedCall, ReturnsTheChildsBytesExactly) {
  std::string big(3'000'000, '\0');  // larger than a pipe's buffer
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 7919 % 251);
  const IsolatedOutcome r = runIsolated([&] { return big; }, limits());
  ASSERT_EQ(r.status, S::Done);
  EXPECT_EQ(r.bytes, big);
}

TEST(IsolatedCall, StateSetInTheChildStaysThere) {
  int counter = 1;
  const IsolatedOutcome r = runIsolated(
      [&] {
        counter = 42;
        return std::to_string(counter);
      },
      limits());
  EXPECT_EQ(r.bytes, "42");
  EXPECT_EQ(counter, 1);
}

TEST(IsolatedCall, ExceptionsBecomeFailedWithTheMessage) {
  const IsolatedOutcome r = runIsolated([]() -> std::string { throw std::runtime_error("bad entity #12"); }, limits());
  EXPECT_EQ(r.status, S::Failed);
  EXPECT_EQ(r.bytes, "bad entity #12");
}

TEST(IsolatedCall, SegfaultBecomesCrashedWithTheSignal) {
  const IsolatedOutcome r = runIsolated(
      []() -> std::string {
        std::raise(SIGSEGV);
        return "unreachable";
      },
      limits());
  EXPECT_EQ(r.status, S::Crashed);
  EXPECT_EQ(r.signal, SIGSEGV);
}

TEST(IsolatedCall, RunawayAllocationBecomesOutOfMemory) {
  const IsolatedOutcome r = runIsolated(
      []() -> std::string {
        std::vector<std::vector<char>> hog;
        for (;;) hog.emplace_back(64 << 20, 'x');  // touched, so the resident size grows too
      },
      {std::uint64_t{256} << 20, 20.0});
  EXPECT_EQ(r.status, S::OutOfMemory);
}

TEST(IsolatedCall, EndlessLoopBecomesTimedOut) {
  const IsolatedOutcome r = runIsolated(
      []() -> std::string {
        volatile unsigned long spin = 0;
        for (;;) spin = spin + 1;
      },
      limits(1.0));
  EXPECT_EQ(r.status, S::TimedOut);
}

TEST(IsolatedCall, ExitWithoutAnswerIsACrash) {
  const IsolatedOutcome r = runIsolated([]() -> std::string { std::_Exit(3); }, limits());
  EXPECT_EQ(r.status, S::Crashed);
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.bytes, "exit status 3");
}

}  // namespace
}  // namespace ab
