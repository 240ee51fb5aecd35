// A keeper option: the child machine of one state of the keeper's automaton (one file each
// in behavior/keeper/options/), like the kicker's (behavior/option.hpp).
#pragma once

#include <memory>
#include <string>

#include "behavior/child_machine.hpp"
#include "behavior/keeper/keeper_belief.hpp"

namespace spotkick::behavior {

struct KeeperContext {
  const KeeperInput& in;
  const KeeperBelief& belief;
  const KeeperParams& params;
  const FieldInfo& field;
};

class KeeperOption : public ChildMachine {
 public:
  using ChildMachine::ChildMachine;
  virtual ~KeeperOption() = default;
  virtual void enter(const KeeperContext& ctx) { restart(ctx.in.time_s); }
  virtual KeeperAction tick(const KeeperContext& ctx) = 0;
};

/// Head angles toward the believed ball, else toward the penalty mark.
robot::HeadRequest keeper_look(const KeeperContext& ctx);
/// Stand where it is now, looking at the ball.
KeeperAction keeper_hold(const KeeperContext& ctx);
/// The predicted crossing's y within the keeper's reach (its own y without a prediction).
double crossing_target_y(const KeeperContext& ctx);

/// The option of NAME (position, track, block, dive, recover, done), or null.
std::unique_ptr<KeeperOption> make_keeper_option(const std::string& name);
/// The names make_keeper_option knows, for error messages.
const char* keeper_option_names();

}  // namespace spotkick::behavior
