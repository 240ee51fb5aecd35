// q3 adjust foot: choose the kicking foot from the ball's lateral offset, then creep
// (slow omnidirectional walk) until the ball sits at that foot's kick spot.
#pragma once

#include "behavior/option.hpp"

namespace spotkick::behavior {

class AdjustFoot : public Option {
 public:
  AdjustFoot() : Option("choose_foot") {}
  OptionOutput tick(OptionContext& ctx) override;
};

}  // namespace spotkick::behavior
