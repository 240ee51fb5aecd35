// Shoot-direction planners. The paper's: aim at the middle of the widest free gap between the
// goal posts and the keeper, with margins for the ball radius and the aim error. The
// error-aware one: aim where the probability of a goal is highest, integrating the robot's
// own kick direction and speed error over the open goal, the posts and the keeper's reach.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "behavior/behavior_types.hpp"

namespace spotkick::behavior {

/// The keeper as the planner sees it: the interval of the goal line it covers (centre and
/// half width, offsets from the goal's mid point, + toward the left post).
struct KeeperCover {
  double y_m = 0.0;
  double half_width_m = 0.0;
};

/// Where the shot starts: the ball's distance in front of the goal line and its lateral
/// offset from the goal's mid point (+ toward the left post).
struct ShotOrigin {
  double distance_m = 1.5;
  double lateral_m = 0.0;
};

/// Aim offset along the goal line from its mid point (+ toward the left post) by the
/// params' method (nullopt keeper: none seen).
double choose_target(const FieldInfo& field, std::optional<double> keeper_y,
                     double keeper_half_width_m, const ShotPlannerParams& params = {},
                     const ShotOrigin& origin = {});

/// The paper's planner: the middle of the widest gap.
double widest_gap_target(const FieldInfo& field, std::optional<double> keeper_y,
                         double keeper_half_width_m, const ShotPlannerParams& params);

/// Probability of a goal when aiming at AIM_Y (offset along the goal line) from ORIGIN: the
/// kick's heading ~ N(aim, sd) with sd^2 = direction_sd^2 + contact_sd^2 + zone_yaw^2 / 3
/// (the robot kicks anywhere in its zone's heading window, uniformly), its speed ~
/// kick_speed * N(1, speed_rel_sd); a goal when the ball reaches the line inside the posts
/// (a post hit counts as no goal) outside the keeper's cover, which grows at keeper_speed
/// after keeper_reaction_s until the ball arrives. Integrated by a 48 x 9 quadrature.
double goal_probability(const FieldInfo& field, std::optional<KeeperCover> keeper, double aim_y,
                        const ShotPlannerParams& params, const ShotOrigin& origin);

/// The aim (5 mm grid over the goal mouth) with the highest goal_probability.
double max_probability_target(const FieldInfo& field, std::optional<KeeperCover> keeper,
                              const ShotPlannerParams& params, const ShotOrigin& origin);

}  // namespace spotkick::behavior
