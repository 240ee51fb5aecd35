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
  // Pan sweeps +-1.5 rad every 4 s; tilt alternates between a far and a near row.
  out.head.pan_rad = 1.5 * std::sin(2.0 * M_PI * t / 4.0);
  out.head.tilt_rad = std::fmod(t, 4.0) < 2.0 ? 0.35 : 0.85;
  if (child() == "turn") {
    robot::WalkRequest w;
    w.omega_radps = 0.5;
    out.motion = walk(w);
  }
  return out;
}

}  // namespace spotkick::behavior
