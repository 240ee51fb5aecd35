#include "behavior/keeper/options/keeper_options.hpp"

namespace spotkick::behavior {

KeeperAction KeeperDive::tick(const KeeperContext& ctx) {
  KeeperAction a = keeper_hold(ctx);
  if (child() == "dive") {
    a.dive = true;
    // Toward the crossing: where the feet can slide the body puts the middle of where it
    // lies there; a body that falls where it stands takes only the side (a crossing right
    // where it stands still gives one).
    const double cross = crossing_target_y(ctx), y = ctx.belief.pose.y;
    const double side = cross >= y ? 1.0 : -1.0;
    a.dive_to_y_m = side * (cross - y) > 1e-3 ? cross : y + side * 1e-3;
    go("down", ctx.in.time_s);
  }
  return a;
}

}  // namespace spotkick::behavior
