#include "behavior/options/shoot.hpp"

#include <algorithm>
#include <cmath>

namespace spotkick::behavior {

double kick_strength_for(const OptionContext& ctx) {
  const ShotPlannerParams& k = ctx.params.shot;
  const double distance = ctx.belief.ball ? (ctx.belief.target - *ctx.belief.ball).norm() : 0.0;
  // The speed that still arrives at arrive_speed_mps after rolling DISTANCE (constant
  // deceleration), as a fraction of the full kick's (ball speed is strength times it).
  const double v0 = std::sqrt(ctx.params.kick_arrive_speed_mps * ctx.params.kick_arrive_speed_mps +
                              2.0 * k.ball_decel_mps2 * distance);
  return std::clamp(v0 / k.kick_speed_mps, 0.3, ctx.params.kick_strength);
}

void Shoot::enter(const OptionContext& ctx) {
  Option::enter(ctx);
  kicks_at_enter_ = ctx.in.kicks_done;
}

OptionOutput Shoot::tick(OptionContext& ctx) {
  OptionOutput out;
  out.head = look_at_ball(ctx.belief, ctx.field, ctx.params.camera_height_m);
  if (child() == "kick") {
    if (ctx.in.kicks_done > kicks_at_enter_) {
      go("watch", ctx.in.time_s);
    } else if (!ctx.in.kicking) {
      out.motion.kind = robot::MotionRequest::Kind::kick;
      out.motion.kick.foot = ctx.belief.foot;
      out.motion.kick.strength = kick_strength_for(ctx);
      out.motion.kick.spot_x_m = ctx.params.kick_spot_x_m;
    }
  }
  return out;
}

OptionOutput Done::tick(OptionContext& ctx) {
  OptionOutput out;
  out.head = look_at_ball(ctx.belief, ctx.field, ctx.params.camera_height_m);
  return out;
}

}  // namespace spotkick::behavior
