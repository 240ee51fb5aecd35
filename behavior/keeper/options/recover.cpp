#include "behavior/keeper/options/keeper_options.hpp"

namespace spotkick::behavior {

KeeperAction KeeperRecover::tick(const KeeperContext& ctx) {
  KeeperAction a = keeper_hold(ctx);
  if (child() == "get_up" && ctx.in.lying) {
    a.get_up = true;
    go("rise", ctx.in.time_s);
  }
  return a;
}

}  // namespace spotkick::behavior
