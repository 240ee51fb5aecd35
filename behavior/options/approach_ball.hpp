// q1 approach ball: track the ball with the head and walk (rolling plan) to the stand-off
// pose behind it on the current target line.
#pragma once

#include "behavior/option.hpp"

namespace spotkick::behavior {

/// Head on the ball, rolling plan to the stand-off pose on the current target line (shared
/// by q1 and q2's circle).
OptionOutput walk_to_standoff(const OptionContext& ctx);

class ApproachBall : public Option {
 public:
  ApproachBall() : Option("walk_to_ball") {}
  OptionOutput tick(OptionContext& ctx) override;
};

}  // namespace spotkick::behavior
