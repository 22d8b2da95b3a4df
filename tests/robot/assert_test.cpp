#include "veer/assert.hpp"

#include <gtest/gtest.h>

namespace {

int evaluations = 0;
bool counted(bool value) {
  ++evaluations;
  return value;
}

TEST(VeerDemand, PassesSilentlyWhenTheConditionHolds) {
  evaluations = 0;
  VEER_DEMAND(counted(true), "never shown");
  EXPECT_EQ(evaluations, 1);
}

TEST(VeerDemandDeathTest, AbortsWithTheExpressionAndTheMessageInEveryBuild) {
  EXPECT_DEATH(VEER_DEMAND(1 + 1 == 3, "arithmetic is broken"),
               "VEER_DEMAND\\(1 \\+ 1 == 3\\) failed .*arithmetic is broken");
}

TEST(VeerDemandDeathTest, NamesTheSourceFile) { EXPECT_DEATH(VEER_DEMAND(false, "here"), "assert_test.cpp:[0-9]+"); }

#ifdef NDEBUG
TEST(VeerAssert, IsCompiledOutInReleaseBuildsWithoutEvaluatingItsCondition) {
  evaluations = 0;
  VEER_ASSERT(counted(false), "not checked in release builds");
  EXPECT_EQ(evaluations, 0);
}
#else
TEST(VeerAssert, EvaluatesItsConditionOnceInDebugBuilds) {
  evaluations = 0;
  VEER_ASSERT(counted(true), "never shown");
  EXPECT_EQ(evaluations, 1);
}

TEST(VeerAssertDeathTest, AbortsInDebugBuilds) {
  EXPECT_DEATH(VEER_ASSERT(counted(false), "invariant broken"),
               "VEER_ASSERT\\(counted\\(false\\)\\) failed .*invariant broken");
}
#endif

}  // namespace
