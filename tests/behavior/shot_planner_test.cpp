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

// --- The error-aware planner ----------------------------------------------------------

#include <cmath>
#include <iostream>

#include "common/rng.hpp"

namespace spotkick::behavior {
namespace {

ShotPlannerParams kidsize_model() {
  ShotPlannerParams p;
  p.method = ShotPlannerParams::Method::max_probability;
  p.direction_sd_rad = 5.0 * M_PI / 180.0;
  p.speed_rel_sd = 0.05;
  p.zone_yaw_rad = 5.0 * M_PI / 180.0;
  return p;
}

// An independent estimate of goal_probability: draw kicks one by one and roll each ball
// along its line in 1 ms steps (no closed form), with the keeper's cover growing as it goes.
double monte_carlo_probability(const FieldInfo& f, std::optional<KeeperCover> keeper, double aim,
                               const ShotPlannerParams& p, const ShotOrigin& o, int n) {
  Rng rng(42);
  const double sd =
      std::sqrt(p.direction_sd_rad * p.direction_sd_rad + p.contact_sd_rad * p.contact_sd_rad);
  int goals = 0;
  for (int i = 0; i < n; ++i) {
    // The zone's heading error is uniform in +-zone_yaw, the kick's and contact's normal.
    const double heading = std::atan2(aim - o.lateral_m, o.distance_m) + sd * rng.normal() +
                           rng.uniform(-p.zone_yaw_rad, p.zone_yaw_rad);
    double v = p.kick_speed_mps * (1.0 + p.speed_rel_sd * rng.normal());
    double x = 0.0, y = o.lateral_m, t = 0.0;
    const double dt = 1e-3;
    while (x < o.distance_m && v > 0) {
      x += v * std::cos(heading) * dt;
      y += v * std::sin(heading) * dt;
      v -= p.ball_decel_mps2 * dt;
      t += dt;
    }
    if (x < o.distance_m) continue;  // stopped short
    if (std::abs(y) >= f.goal_half_width_m - f.ball_radius_m) continue;
    if (keeper &&
        std::abs(y - keeper->y_m) < keeper->half_width_m + f.ball_radius_m +
                                        p.keeper_speed_mps * std::max(0.0, t - p.keeper_reaction_s))
      continue;
    ++goals;
  }
  return static_cast<double>(goals) / n;
}

TEST(ShotPlanner, GoalProbabilityAgreesWithAMonteCarloOfTheSameModel) {
  const FieldInfo f;
  const ShotPlannerParams p = kidsize_model();
  const ShotOrigin o{1.5, 0.1};
  const int n = 8000;
  for (const std::optional<KeeperCover> keeper :
       {std::optional<KeeperCover>{}, std::optional<KeeperCover>{KeeperCover{0.0, 0.2}},
        std::optional<KeeperCover>{KeeperCover{-0.4, 0.3}}})
    for (double aim : {0.0, 0.6, -0.9, 1.2}) {
      const double q = goal_probability(f, keeper, aim, p, o);
      const double mc = monte_carlo_probability(f, keeper, aim, p, o, n);
      // The Monte Carlo's own sd is at most 0.5 / sqrt(n) = 0.006; the rules differ by
      // the quadrature (48 x 9 points) and the uniform zone term approximated as normal.
      EXPECT_NEAR(q, mc, 0.03) << "aim " << aim << " keeper " << (keeper ? keeper->y_m : 99);
    }
}

TEST(ShotPlanner, ErrorAwareAimsCentreWithoutKeeperAndAwayFromIt) {
  const FieldInfo f;
  const ShotPlannerParams p = kidsize_model();
  EXPECT_NEAR(choose_target(f, std::nullopt, 0.0, p, ShotOrigin{1.5, 0.0}), 0.0, 1e-9);
  EXPECT_LT(choose_target(f, 0.4, 0.2, p, ShotOrigin{1.5, 0.0}), -0.3);
  EXPECT_GT(choose_target(f, -0.4, 0.2, p, ShotOrigin{1.5, 0.0}), 0.3);
}

// The error-aware aim is the best of its own model: no grid neighbour and not the widest
// gap's aim does better. With a small error both planners are near certain to score; with a
// large one the widest gap's middle (which ignores the error) scores measurably less.
TEST(ShotPlanner, ErrorAwareAimIsTheBestOfItsModel) {
  const FieldInfo f;
  ShotPlannerParams small = kidsize_model(), large = kidsize_model();
  small.direction_sd_rad = 1.0 * M_PI / 180.0;
  small.zone_yaw_rad = 0.0;
  large.direction_sd_rad = 15.0 * M_PI / 180.0;
  const ShotOrigin o{1.5, 0.0};
  const KeeperCover keeper{0.3, 0.2};
  for (const ShotPlannerParams* p : {&small, &large}) {
    const double aim = max_probability_target(f, keeper, *p, o);
    const double best = goal_probability(f, keeper, aim, *p, o);
    for (double d : {-0.01, 0.01}) EXPECT_GE(best, goal_probability(f, keeper, aim + d, *p, o));
    const double gap = goal_probability(f, keeper, widest_gap_target(f, 0.3, 0.2, *p), *p, o);
    EXPECT_GE(best, gap);
    std::cout << "[shot_planner] sd " << p->direction_sd_rad * 180 / M_PI << " deg: aim " << aim
              << " m scores " << best << ", the widest gap's " << gap << "\n";
    if (p == &small) {
      EXPECT_GT(gap, 0.99);
    } else {
      EXPECT_GT(best - gap, 0.01);
    }
  }
}

}  // namespace
}  // namespace spotkick::behavior
