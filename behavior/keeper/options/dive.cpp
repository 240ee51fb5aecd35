#include "behavior/keeper/options/keeper_options.hpp"

namespace spotkick::behavior {

KeeperAction KeeperDive::tick(const KeeperContext& ctx) {
  KeeperAction a = keeper_hold(ctx);
  if (child() == "dive") {
    a.dive = true;
    // The body falls about its feet. Where they can slide (params.dive_speed_mps > 0) they
    // go to where its middle lands on the crossing, never back across where it stands (a
    // short dive only tips over); a body that falls where it stands takes only the side.
    const double cross = crossing_target_y(ctx), y = ctx.belief.pose.y;
    const double side = cross >= y ? 1.0 : -1.0;
    const double feet = cross - side * 0.5 * ctx.params.dive_cover_m;
    a.dive_to_y_m = side * (feet - y) > 1e-3 ? feet : y + side * 1e-3;
    go("down", ctx.in.time_s);
  }
  return a;
}

}  // namespace spotkick::behavior
