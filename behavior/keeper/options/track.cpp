#include "behavior/keeper/options/keeper_options.hpp"

namespace spotkick::behavior {

KeeperAction KeeperTrack::tick(const KeeperContext& ctx) {
  KeeperAction a;
  a.head = keeper_look(ctx);
  a.target_y_m = crossing_target_y(ctx);
  return a;
}

}  // namespace spotkick::behavior
