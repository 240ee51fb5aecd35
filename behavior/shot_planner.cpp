#include "behavior/shot_planner.hpp"

#include <algorithm>

namespace spotkick::behavior {

double choose_target(const FieldInfo& field, std::optional<double> keeper_y,
                     double keeper_half_width_m, const ShotPlannerParams& params) {
  const double margin = field.ball_radius_m + params.aim_error_m;
  const double lo = -field.goal_half_width_m + margin;  // right post side (y < 0)
  const double hi = field.goal_half_width_m - margin;
  if (!keeper_y) return 0.0;
  const double k_lo = *keeper_y - keeper_half_width_m - margin;
  const double k_hi = *keeper_y + keeper_half_width_m + margin;
  // Two candidate gaps: right of the keeper [lo, k_lo] and left of it [k_hi, hi].
  const double right_w = std::min(k_lo, hi) - lo;
  const double left_w = hi - std::max(k_hi, lo);
  if (right_w <= 0 && left_w <= 0) return 0.0;
  if (right_w >= left_w) return 0.5 * (lo + std::min(k_lo, hi));
  return 0.5 * (std::max(k_hi, lo) + hi);
}

}  // namespace spotkick::behavior
