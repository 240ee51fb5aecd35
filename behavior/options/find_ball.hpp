// q0 find ball: scan with the head (near and far rows), then turn in place while scanning.
#pragma once

#include "behavior/option.hpp"

namespace spotkick::behavior {

class FindBall : public Option {
 public:
  FindBall() : Option("scan") {}
  OptionOutput tick(OptionContext& ctx) override;
};

}  // namespace spotkick::behavior
