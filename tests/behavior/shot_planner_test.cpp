#include "behavior/shot_planner.hpp"

#include <gtest/gtest.h>

namespace spotkick::behavior {
namespace {

TEST(ShotPlanner, NoKeeperAimsAtTheGoalCentre) {
  EXPECT_DOUBLE_EQ(choose_target(FieldInfo{}, std::nullopt, 0.15), 0.0);
}

TEST(ShotPlanner, KeeperLeftAimsRightAndViceVersa) {
  EXPECT_LT(choose_target(FieldInfo{}, 0.5, 0.15), 0.0);
  EXPECT_GT(choose_target(FieldInfo{}, -0.5, 0.15), 0.0);
}

TEST(ShotPlanner, AimsAtTheMiddleOfTheWidestGapWithMargins) {
  ShotPlannerParams p;
  p.aim_error_m = 0.10;
  // Keeper at y = 0.4, half width 0.15; margin = ball 0.07 + aim 0.10.
  // Right gap: [-1.3 + 0.17, 0.4 - 0.15 - 0.17] = [-1.13, 0.08], middle -0.525.
  EXPECT_NEAR(choose_target(FieldInfo{}, 0.4, 0.15, p), -0.525, 1e-12);
  // Keeper centred: both gaps equal; the planner takes the right one deterministically.
  EXPECT_NEAR(choose_target(FieldInfo{}, 0.0, 0.15, p), -0.5 * (1.13 + 0.32), 1e-12);
  // A keeper sweeping [-0.65, 0.65] leaves only the corners.
  EXPECT_NEAR(std::abs(choose_target(FieldInfo{}, 0.0, 0.65, p)), 0.5 * (1.13 + 0.82), 1e-12);
}

}  // namespace
}  // namespace spotkick::behavior
