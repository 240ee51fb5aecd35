#include "behavior/shot_planner.hpp"
#include "behavior/world_belief.hpp"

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

namespace spotkick::behavior {
namespace {

// Sightings of a keeper at the goal line, then the shot the planner would take.
double target_for_sightings(const std::vector<std::pair<double, double>>& t_y, double lead_s) {
  WorldBelief b;
  b.keeper_lead_s = lead_s;
  for (const auto& [t, y] : t_y) b.keeper_track.push_back({t, Eigen::Vector2d(4.5, y)});
  const auto swept = b.keeper_swept();
  return choose_target(FieldInfo{}, 0.5 * (swept->first + swept->second),
                       0.5 * (swept->second - swept->first));
}

TEST(ShotPlanner, KeeperStandingLeftMeansAimRightAndAMovingKeeperIsLed) {
  std::vector<std::pair<double, double>> standing, moving;
  for (int i = 0; i <= 30; ++i) standing.push_back({i / 30.0, 0.3});
  EXPECT_LT(target_for_sightings(standing, 1.5), 0.0);  // standing left: aim right
  // From -0.45 to +0.05 in 1 s, heading left at 0.5 m/s. Without a lead the left gap looks
  // widest -- exactly where the keeper is going; leading it by 1.5 s (to +0.8) aims right.
  for (int i = 0; i <= 30; ++i) moving.push_back({i / 30.0, -0.45 + 0.5 * i / 30.0});
  EXPECT_GT(target_for_sightings(moving, 0.0), 0.5);
  EXPECT_LT(target_for_sightings(moving, 1.5), -0.5);
}

}  // namespace
}  // namespace spotkick::behavior
