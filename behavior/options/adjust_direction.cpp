#include "behavior/options/adjust_direction.hpp"

#include "behavior/approach_planner.hpp"
#include "behavior/shot_planner.hpp"

namespace spotkick::behavior {

void AdjustDirection::enter(const OptionContext& ctx) {
  Option::enter(ctx);
  ctx.belief.target_chosen = false;
}

OptionOutput AdjustDirection::tick(OptionContext& ctx) {
  const double now = ctx.in.time_s;
  WorldBelief& b = ctx.belief;
  OptionOutput out;
  if (child() == "look_goal") {
    out.looking_at_ball = false;
    out.head = look_at(b, Eigen::Vector2d(ctx.field.goal_line_x_m, 0.0), 0.1);
    if (child_time(now) >= ctx.params.look_goal_s) {
      std::optional<double> keeper_y;
      if (b.keeper) keeper_y = b.keeper->y();
      b.target = choose_target(ctx.field, keeper_y, b.keeper_half_width_m);
      b.target_chosen = true;
      go("circle", now);
    }
    return out;
  }
  out.head = look_at_ball(b, ctx.field);
  if (!b.ball) return out;
  const robot::Pose2 goal = standoff_pose(*b.ball, b.target, ctx.params.approach_standoff_m);
  out.motion = walk(walk_command(b.robot, goal, *b.ball, b.target, ctx.params));
  return out;
}

}  // namespace spotkick::behavior
