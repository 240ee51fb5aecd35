#include "behavior/keeper/keeper_option.hpp"

#include <algorithm>
#include <cmath>

#include "behavior/keeper/options/keeper_options.hpp"

namespace spotkick::behavior {

robot::HeadRequest keeper_look(const KeeperContext& ctx) {
  const KeeperBelief& b = ctx.belief;
  const Eigen::Vector2d target =
      b.ball ? *b.ball : Eigen::Vector2d(ctx.field.goal_line_x_m - ctx.params.spot_distance_m, 0.0);
  // The target in the keeper's robot frame.
  const Eigen::Vector2d d = target - Eigen::Vector2d(b.pose.x, b.pose.y);
  const double c = std::cos(b.pose.yaw), s = std::sin(b.pose.yaw);
  const Eigen::Vector2d rel(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  robot::HeadRequest h;
  h.pan_rad = std::atan2(rel.y(), rel.x());
  h.tilt_rad =
      std::atan2(ctx.params.camera_height_m - ctx.field.ball_radius_m, std::max(0.05, rel.norm()));
  return h;
}

KeeperAction keeper_hold(const KeeperContext& ctx) {
  KeeperAction a;
  a.target_y_m = ctx.belief.pose.y;
  a.head = keeper_look(ctx);
  return a;
}

double crossing_target_y(const KeeperContext& ctx) {
  const KeeperBelief& b = ctx.belief;
  const double y = b.crossing ? b.crossing->y_m : b.pose.y;
  return std::clamp(y, -ctx.params.reach_y_m, ctx.params.reach_y_m);
}

std::unique_ptr<KeeperOption> make_keeper_option(const std::string& name) {
  if (name == "position") return std::make_unique<KeeperPosition>();
  if (name == "track") return std::make_unique<KeeperTrack>();
  if (name == "block") return std::make_unique<KeeperBlock>();
  if (name == "dive") return std::make_unique<KeeperDive>();
  if (name == "recover") return std::make_unique<KeeperRecover>();
  if (name == "done") return std::make_unique<KeeperDone>();
  return nullptr;
}

const char* keeper_option_names() { return "position, track, block, dive, recover, done"; }

}  // namespace spotkick::behavior
