// q2 adjust shoot direction: look at the goal and keeper (look_goal), choose the target with
// the shot planner, then circle the ball to the stand-off pose on the new target line.
#pragma once

#include "behavior/option.hpp"

namespace spotkick::behavior {

class AdjustDirection : public Option {
 public:
  AdjustDirection() : Option("look_goal") {}
  void enter(const OptionContext& ctx) override;
  OptionOutput tick(OptionContext& ctx) override;
};

}  // namespace spotkick::behavior
