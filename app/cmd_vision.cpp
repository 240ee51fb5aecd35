#include <iostream>

#include "app/commands.hpp"
#include "common/error.hpp"

namespace spotkick::app {

// Placeholder until the vision command lands (issue 3).
int cmd_vision(const VisionArgs& args) {
  throw InputError("vision: not implemented yet (" + args.image + ")");
}

}  // namespace spotkick::app
