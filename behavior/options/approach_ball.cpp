#include "behavior/options/approach_ball.hpp"

#include "behavior/approach_planner.hpp"

namespace spotkick::behavior {

OptionOutput ApproachBall::tick(OptionContext& ctx) { return walk_to_standoff(ctx); }

OptionOutput walk_to_standoff(const OptionContext& ctx) {
  OptionOutput out;
  const WorldBelief& b = ctx.belief;
  if (!b.ball) return out;
  if (b.frames_since_ball >= ctx.params.search_after_frames) {
    // Not where it was for a second (a fall bumped it, say) where the table has no way out
    // on w2 (the paper's q2): stand and sweep the head until the ball is seen again (the
    // belief then takes a sighting farther from the stale one), then walk on to it.
    out.looking_at_ball = false;
    out.head = scan_head(ctx.in.time_s);
    return out;
  }
  out.head = look_at_ball(b, ctx.field, ctx.params.camera_height_m);
  const robot::Pose2 goal = standoff_pose(*b.ball, b.target, ctx.params.approach_standoff_m);
  out.motion = walk(walk_command(b.robot, goal, *b.ball, b.target, ctx.params));
  return out;
}

}  // namespace spotkick::behavior
