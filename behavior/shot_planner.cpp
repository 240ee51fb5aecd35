#include "behavior/shot_planner.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace spotkick::behavior {

double widest_gap_target(const FieldInfo& field, std::optional<double> keeper_y,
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

namespace {

// Seconds the ball needs to roll PATH_M starting at SPEED (constant deceleration DECEL);
// infinite when it stops short.
double time_to_roll(double path_m, double speed, double decel) {
  if (decel <= 0) return speed > 0 ? path_m / speed : INFINITY;
  const double disc = speed * speed - 2.0 * decel * path_m;
  if (disc < 0) return INFINITY;
  return (speed - std::sqrt(disc)) / decel;
}

// Nodes and weights of an N-point midpoint rule for N(0, 1) over +-4 sd (weights sum to 1).
struct Normal01Rule {
  std::vector<double> x, w;
  explicit Normal01Rule(int n) {
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double z = -4.0 + 8.0 * (i + 0.5) / n;
      x.push_back(z);
      w.push_back(std::exp(-0.5 * z * z));
      sum += w.back();
    }
    for (double& v : w) v /= sum;
  }
};

}  // namespace

double goal_probability(const FieldInfo& field, std::optional<KeeperCover> keeper, double aim_y,
                        const ShotPlannerParams& p, const ShotOrigin& o) {
  static const Normal01Rule heading_rule(48), speed_rule(9);
  const double sd =
      std::sqrt(p.direction_sd_rad * p.direction_sd_rad + p.contact_sd_rad * p.contact_sd_rad +
                p.zone_yaw_rad * p.zone_yaw_rad / 3.0);
  const double aim_heading = std::atan2(aim_y - o.lateral_m, o.distance_m);
  // Inside the posts with the whole ball: the posts' inner faces less a ball radius.
  const double inside = field.goal_half_width_m - field.ball_radius_m;
  double total = 0.0;
  for (size_t i = 0; i < heading_rule.x.size(); ++i) {
    const double heading = aim_heading + sd * heading_rule.x[i];
    if (std::abs(heading) >= 0.5 * M_PI - 1e-3) continue;
    const double y = o.lateral_m + o.distance_m * std::tan(heading);
    if (std::abs(y) >= inside) continue;  // wide or onto a post
    const double path = o.distance_m / std::cos(heading);
    for (size_t j = 0; j < speed_rule.x.size(); ++j) {
      const double speed = p.kick_speed_mps * (1.0 + p.speed_rel_sd * speed_rule.x[j]);
      const double t = time_to_roll(path, speed, p.ball_decel_mps2);
      if (!std::isfinite(t)) continue;  // stops short of the line
      if (keeper) {
        const double reach = keeper->half_width_m + field.ball_radius_m +
                             p.keeper_speed_mps * std::max(0.0, t - p.keeper_reaction_s);
        if (std::abs(y - keeper->y_m) < reach) continue;
      }
      total += heading_rule.w[i] * speed_rule.w[j];
    }
  }
  return total;
}

double max_probability_target(const FieldInfo& field, std::optional<KeeperCover> keeper,
                              const ShotPlannerParams& params, const ShotOrigin& origin) {
  const double half = field.goal_half_width_m;
  double best_y = 0.0, best_p = -1.0;
  // Ties go to the aim nearest the middle (the grid is scanned outward from it).
  for (int k = 0; k <= static_cast<int>(std::floor(half / 0.005)); ++k) {
    for (double y : {k * 0.005, -k * 0.005}) {
      const double prob = goal_probability(field, keeper, y, params, origin);
      if (prob > best_p + 1e-12) {
        best_p = prob;
        best_y = y;
      }
    }
  }
  return best_y;
}

double choose_target(const FieldInfo& field, std::optional<double> keeper_y,
                     double keeper_half_width_m, const ShotPlannerParams& params,
                     const ShotOrigin& origin) {
  if (params.method == ShotPlannerParams::Method::widest_gap)
    return widest_gap_target(field, keeper_y, keeper_half_width_m, params);
  std::optional<KeeperCover> keeper;
  if (keeper_y) keeper = KeeperCover{*keeper_y, keeper_half_width_m};
  return max_probability_target(field, keeper, params, origin);
}

}  // namespace spotkick::behavior
