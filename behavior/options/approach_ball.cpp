#include "behavior/options/approach_ball.hpp"

#include "behavior/approach_planner.hpp"

namespace spotkick::behavior {

OptionOutput ApproachBall::tick(OptionContext& ctx) { return walk_to_standoff(ctx); }

OptionOutput walk_to_standoff(const OptionContext& ctx) {
  OptionOutput out;
  const WorldBelief& b = ctx.belief;
  out.head = look_at_ball(b, ctx.field, ctx.params.camera_height_m);
  if (!b.ball) return out;
  const robot::Pose2 goal = standoff_pose(*b.ball, b.target, ctx.params.approach_standoff_m);
  out.motion = walk(walk_command(b.robot, goal, *b.ball, b.target, ctx.params));
  return out;
}

}  // namespace spotkick::behavior
