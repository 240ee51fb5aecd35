#include "behavior/keeper/options/keeper_options.hpp"

namespace spotkick::behavior {

KeeperAction KeeperPosition::tick(const KeeperContext& ctx) {
  const double now = ctx.in.time_s;
  if (child() == "wait" && ctx.belief.ball) go("bisector", now);
  KeeperAction a;
  a.head = keeper_look(ctx);
  // Without a ball it holds the centre; with one, the bisector of the goal at the ball.
  a.target_y_m =
      ctx.belief.ball ? bisector_y(*ctx.belief.ball, ctx.field, ctx.params.reach_y_m) : 0.0;
  return a;
}

}  // namespace spotkick::behavior
