// q2 adjust shoot direction: look at the left post, the right post and the keeper (the
// posts' sightings replace where odometry believes the goal is), choose the target with the
// shot planner, then circle the ball to the stand-off pose on the new target line.
#pragma once

#include "behavior/option.hpp"

namespace spotkick::behavior {

class AdjustDirection : public Option {
 public:
  AdjustDirection() : Option("look_left_post") {}
  void enter(const OptionContext& ctx) override;
  OptionOutput tick(OptionContext& ctx) override;
};

}  // namespace spotkick::behavior
