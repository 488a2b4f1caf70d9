// Progress (base/progress.h): ticks from many threads add up exactly (a relaxed atomic, no lost counts),
// nested phases give the enclosing one back with its count, and a null Progress costs nothing and fails nothing.
#include "base/progress.h"
#include "base/parallel_for.h"

#include <gtest/gtest.h>

namespace ab {
namespace {

TEST(Progress, TicksFromParallelLoopsAddUp) {
  Progress progress;
  const ProgressPhase phase(&progress, "work", 100'000);
  parallelForShared(100'000, 4, 1, [&](std::size_t) { phase.tick(); });
  const Progress::Snapshot s = progress.snapshot();
  EXPECT_EQ(s.phase, "work");
  EXPECT_EQ(s.done, 100'000u);
  EXPECT_EQ(s.total, 100'000u);
}

TEST(Progress, NestedPhaseRestoresTheEnclosingOne) {
  Progress progress;
  EXPECT_EQ(progress.snapshot().phase, "");
  {
    const ProgressPhase outer(&progress, "outer", 10);
    outer.tick(3);
    {
      const ProgressPhase inner(&progress, "inner", 0);
      inner.tick(7);
      EXPECT_EQ(progress.snapshot().phase, "inner");
      EXPECT_EQ(progress.snapshot().done, 7u);
      EXPECT_EQ(progress.snapshot().total, 0u);
    }
    const Progress::Snapshot s = progress.snapshot();
    EXPECT_EQ(s.phase, "outer");
    EXPECT_EQ(s.done, 3u);
    EXPECT_EQ(s.total, 10u);
  }
  EXPECT_EQ(progress.snapshot().phase, "");
}

TEST(Progress, DoneNeverExceedsTheTotal) {
  Progress progress;
  const ProgressPhase phase(&progress, "work", 4);
  phase.tick(9);
  EXPECT_EQ(progress.snapshot().done, 4u);
}

TEST(Progress, NullProgressIsSilent) {
  const ProgressPhase phase(nullptr, "nobody watches", 5);
  phase.tick(5);  // nothing to check but that it neither crashes nor needs a Progress
  SUCCEED();
}

}  // namespace
}  // namespace ab
