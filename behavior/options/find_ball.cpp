#include "behavior/options/find_ball.hpp"

#include <cmath>

namespace spotkick::behavior {

OptionOutput FindBall::tick(OptionContext& ctx) {
  const double now = ctx.in.time_s;
  const double t = child_time(now);
  if (child() == "scan" && t > ctx.params.scan_turn_after_s) go("turn", now);
  if (child() == "turn" && t > 6.0) go("scan", now);
  OptionOutput out;
  out.looking_at_ball = false;
  out.head = scan_head(t);
  if (child() == "turn") {
    robot::WalkRequest w;
    w.omega_radps = 0.5;
    out.motion = walk(w);
  }
  return out;
}

}  // namespace spotkick::behavior
