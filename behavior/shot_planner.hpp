// Shoot-direction planner: aim at the middle of the widest free gap between the goal posts
// and the keeper, with margins for the ball radius and the aim error.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "behavior/behavior_types.hpp"

namespace spotkick::behavior {

struct ShotPlannerParams {
  double aim_error_m = 0.10;  ///< margin for the kick's lateral error at the goal line
};

/// Aim point on the goal line (field frame) given the keeper's centre y and half width
/// (nullopt: no keeper seen -> goal centre).
Eigen::Vector2d choose_target(const FieldInfo& field, std::optional<double> keeper_y,
                              double keeper_half_width_m, const ShotPlannerParams& params = {});

}  // namespace spotkick::behavior
