// q4 shoot: play the kick with the chosen foot, then stand and watch the ball.
// q5 goal (final): stand and watch.
#pragma once

#include "behavior/option.hpp"

namespace spotkick::behavior {

/// The kick's strength for the shot: the ball should still roll kick.arrive_speed_mps at
/// the target (the planner's kick model: ball speed = strength * kick_speed_mps, constant
/// deceleration), at most kick.strength and at least 0.3.
double kick_strength_for(const OptionContext& ctx);

class Shoot : public Option {
 public:
  Shoot() : Option("kick") {}
  void enter(const OptionContext& ctx) override;
  OptionOutput tick(OptionContext& ctx) override;

 private:
  int kicks_at_enter_ = 0;
};

class Done : public Option {
 public:
  Done() : Option("wait") {}
  OptionOutput tick(OptionContext& ctx) override;
};

}  // namespace spotkick::behavior
