// q1 approach ball: track the ball with the head and walk (rolling plan) to the stand-off
// pose behind it on the current target line.
#pragma once

#include "behavior/option.hpp"

namespace spotkick::behavior {

class ApproachBall : public Option {
 public:
  ApproachBall() : Option("walk_to_ball") {}
  OptionOutput tick(OptionContext& ctx) override;
};

}  // namespace spotkick::behavior
