// base/check.h: a passing check does nothing and evaluates each operand once; a failing one aborts with the
// condition, both operands and the place.
#include "base/check.h"

#include <gtest/gtest.h>

#include <vector>

namespace ab {
namespace {

TEST(Check, PassingChecksEvaluateOperandsOnce) {
  int calls = 0;
  auto next = [&calls] { return ++calls; };
  CHECK(next() == 1);
  CHECK_EQ(next(), 2);
  CHECK_NE(next(), 0);
  CHECK_LT(next(), 5);
  CHECK_LE(next(), 5);
  CHECK_GT(next(), 5);
  CHECK_GE(next(), 7);
  EXPECT_EQ(calls, 7);
}

TEST(CheckDeathTest, FailingCheckNamesConditionAndBothValues) {
  const std::vector<int> sizes{3, 4};
  EXPECT_DEATH(CHECK_EQ(sizes.size(), std::size_t{3}),
               "check_test.cpp:[0-9]+: internal check failed: "
               "sizes.size\\(\\) == std::size_t\\{3\\} with 2 and 3");
  EXPECT_DEATH(CHECK(sizes.empty()), "internal check failed: sizes.empty\\(\\)");
  EXPECT_DEATH(CHECK_LT(sizes[1], sizes[0]), "sizes\\[1\\] < sizes\\[0\\] with 4 and 3");
}

}  // namespace
}  // namespace ab
