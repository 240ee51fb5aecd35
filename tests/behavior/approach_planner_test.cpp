#include "behavior/approach_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace spotkick::behavior {
namespace {

TEST(ApproachPlanner, KickPosePutsTheBallAtTheFootsKickSpot) {
  const BehaviorParams p;
  const Eigen::Vector2d ball(3.0, 0.5), target(4.5, 0.0);
  for (robot::Foot f : {robot::Foot::left, robot::Foot::right}) {
    const robot::Pose2 pose = kick_pose(ball, target, f, p);
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    const Eigen::Vector2d d = ball - Eigen::Vector2d(pose.x, pose.y);
    EXPECT_NEAR(c * d.x() + s * d.y(), p.kick_spot_x_m, 1e-12);
    EXPECT_NEAR(-s * d.x() + c * d.y(), f == robot::Foot::left ? 0.045 : -0.045, 1e-12);
    EXPECT_NEAR(pose.yaw, std::atan2(-0.5, 1.5), 1e-12);
  }
}

TEST(ApproachPlanner, RobotInFrontOfTheBallGoesAroundIt) {
  const Eigen::Vector2d ball(3.0, 0.0), target(4.5, 0.0);
  const robot::Pose2 goal = standoff_pose(ball, target, 0.3);
  // Behind the ball: straight to the goal pose.
  const Eigen::Vector2d direct = local_waypoint({2.0, 0.1, 0.0}, goal, ball, target, 0.25);
  EXPECT_NEAR((direct - Eigen::Vector2d(goal.x, goal.y)).norm(), 0.0, 1e-12);
  // In front (between ball and goal), on the left: a via point behind-left of the ball.
  const Eigen::Vector2d via = local_waypoint({3.5, 0.2, M_PI}, goal, ball, target, 0.25);
  EXPECT_NEAR(via.x(), 2.75, 1e-12);
  EXPECT_NEAR(via.y(), 0.25, 1e-12);
}

TEST(ApproachPlanner, WalkCommandPointsAtTheGoalAndStopsThere) {
  const BehaviorParams p;
  const Eigen::Vector2d ball(3.0, 0.0), target(4.5, 0.0);
  const robot::Pose2 goal = standoff_pose(ball, target, 0.3);
  const robot::WalkRequest far = walk_command({1.0, 0.0, 0.0}, goal, ball, target, p);
  EXPECT_GT(far.vx_mps, 0.1);
  const robot::WalkRequest there = walk_command(goal, goal, ball, target, p);
  EXPECT_NEAR(there.vx_mps, 0.0, 1e-12);
  EXPECT_NEAR(there.vy_mps, 0.0, 1e-12);
  EXPECT_NEAR(there.omega_radps, 0.0, 1e-12);
}

}  // namespace
}  // namespace spotkick::behavior
