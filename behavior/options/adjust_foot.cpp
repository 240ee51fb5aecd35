#include "behavior/options/adjust_foot.hpp"
#include "common/angles.hpp"

#include "behavior/approach_planner.hpp"

namespace spotkick::behavior {

OptionOutput AdjustFoot::tick(OptionContext& ctx) {
  WorldBelief& b = ctx.belief;
  OptionOutput out;
  out.head = look_at_ball(b, ctx.field, ctx.params.camera_height_m);
  if (!b.ball) return out;
  if (child() == "choose_foot") {
    b.foot = b.to_robot(*b.ball).y() >= 0 ? robot::Foot::left : robot::Foot::right;
    go("creep", ctx.in.time_s);
  }
  const robot::Pose2 goal = kick_pose(*b.ball, b.target, b.foot, ctx.params);
  robot::WalkRequest w = walk_command(b.robot, goal, *b.ball, b.target, ctx.params, 0.8);
  // Dead band: stop (so w5's "stopped" can hold) once within the profile's part of the kick
  // zone (ideal: half of it; a KidSize robot kicks as soon as the ball is inside).
  const Eigen::Vector2d rel = b.to_robot(Eigen::Vector2d(goal.x, goal.y));
  const robot::KickZone& zone = ctx.params.kick_zone;
  const double f = zone.stop_fraction;
  if (std::abs(rel.x()) < f * zone.tol_x_m && std::abs(rel.y()) < f * zone.tol_y_m &&
      std::abs(wrap_angle(goal.yaw - b.robot.yaw)) < f * zone.tol_yaw_rad) {
    out.motion = stand();
    return out;
  }
  out.motion = walk(w);
  return out;
}

}  // namespace spotkick::behavior
