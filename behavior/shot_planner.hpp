// Shoot-direction planner: aim at the middle of the widest free gap between the goal posts
// and the keeper, with margins for the ball radius and the aim error.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "behavior/behavior_types.hpp"

namespace spotkick::behavior {

/// Aim offset along the goal line from its mid point (+ toward the left post), given the
/// keeper's centre offset and half width on that line (nullopt: no keeper -> 0, the centre).
double choose_target(const FieldInfo& field, std::optional<double> keeper_y,
                     double keeper_half_width_m, const ShotPlannerParams& params = {});

}  // namespace spotkick::behavior
