#include "app/commands.hpp"
#include "common/error.hpp"

namespace spotkick::app {

// Placeholder until the motion files land (issue 4).
int cmd_gaitgen(const GaitgenArgs& args) {
  throw InputError("gaitgen: not implemented yet (" + args.out_dir + ")");
}

}  // namespace spotkick::app
