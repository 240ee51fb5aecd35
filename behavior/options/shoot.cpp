#include "behavior/options/shoot.hpp"

namespace spotkick::behavior {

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
      out.motion.kick.strength = ctx.params.kick_strength;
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
