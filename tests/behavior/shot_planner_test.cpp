#include "behavior/shot_planner.hpp"

#include <gtest/gtest.h>

namespace spotkick::behavior {
namespace {

TEST(ShotPlanner, NoKeeperAimsAtTheGoalCentre) {
  const Eigen::Vector2d t = choose_target(FieldInfo{}, std::nullopt, 0.15);
  EXPECT_DOUBLE_EQ(t.x(), 4.5);
  EXPECT_DOUBLE_EQ(t.y(), 0.0);
}

TEST(ShotPlanner, KeeperLeftAimsRightAndViceVersa) {
  EXPECT_LT(choose_target(FieldInfo{}, 0.5, 0.15).y(), 0.0);
  EXPECT_GT(choose_target(FieldInfo{}, -0.5, 0.15).y(), 0.0);
}

TEST(ShotPlanner, AimsAtTheMiddleOfTheWidestGapWithMargins) {
  // Keeper at y = 0.4, half width 0.15; margin = ball 0.07 + aim 0.10.
  // Right gap: [-1.3 + 0.17, 0.4 - 0.15 - 0.17] = [-1.13, 0.08], middle -0.525.
  const Eigen::Vector2d t = choose_target(FieldInfo{}, 0.4, 0.15);
  EXPECT_NEAR(t.y(), -0.525, 1e-12);
  // Keeper centred: both gaps equal; the planner takes the right one deterministically.
  const Eigen::Vector2d c = choose_target(FieldInfo{}, 0.0, 0.15);
  EXPECT_NEAR(std::abs(c.y()), 0.5 * (1.13 + 0.32), 1e-12);
}

}  // namespace
}  // namespace spotkick::behavior
