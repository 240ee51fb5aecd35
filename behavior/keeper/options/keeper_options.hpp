// The agent keeper's options, one per state of assets/behavior/keeper.yaml (one file each).
#pragma once

#include "behavior/keeper/keeper_option.hpp"

namespace spotkick::behavior {

/// s0: on its line where the bisector of the angle the goal subtends at the ball meets it
/// (child `bisector`), or at the centre while it has not seen the ball (`wait`).
class KeeperPosition : public KeeperOption {
 public:
  KeeperPosition() : KeeperOption("wait") {}
  KeeperAction tick(const KeeperContext& ctx) override;
};

/// s1: the ball comes toward the goal: side-step toward the predicted crossing at the
/// gait's full speed.
class KeeperTrack : public KeeperOption {
 public:
  explicit KeeperTrack(std::string child = "follow") : KeeperOption(std::move(child)) {}
  KeeperAction tick(const KeeperContext& ctx) override;
};

/// s2: the crossing is within standing reach: get the body in line with it, as s1 does; the
/// states differ in the table (s2 stays when the ball is lost near the body, s1 goes back to
/// positioning).
class KeeperBlock : public KeeperTrack {
 public:
  KeeperBlock() : KeeperTrack("step") {}
};

/// s3: dive toward the predicted crossing (child `dive` the first tick, then `down`); where
/// the feet can slide they go where the falling body's middle lands on it.
class KeeperDive : public KeeperOption {
 public:
  KeeperDive() : KeeperOption("dive") {}
  KeeperAction tick(const KeeperContext& ctx) override;
};

/// s4: lying after the dive: get up (child `get_up`), then `rise` until it stands.
class KeeperRecover : public KeeperOption {
 public:
  KeeperRecover() : KeeperOption("get_up") {}
  KeeperAction tick(const KeeperContext& ctx) override;
};

/// s5: the play is decided: stand.
class KeeperDone : public KeeperOption {
 public:
  KeeperDone() : KeeperOption("stand") {}
  KeeperAction tick(const KeeperContext& ctx) override { return keeper_hold(ctx); }
};

}  // namespace spotkick::behavior
