// q4 shoot: play the kick with the chosen foot, then stand and watch the ball.
// q5 goal (final): stand and watch.
#pragma once

#include "behavior/option.hpp"

namespace spotkick::behavior {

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
