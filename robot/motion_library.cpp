#include "robot/motion_library.hpp"

#include "common/error.hpp"
#include "robot/gait_generator.hpp"

namespace spotkick::robot {

MotionLibrary MotionLibrary::load(const std::string& dir, const RobotModel& model) {
  MotionLibrary lib;
  for (const std::string& name : generated_motion_names())
    lib.motions_.push_back(load_motion(dir + "/" + name + ".yaml", model));
  return lib;
}

MotionLibrary MotionLibrary::generated(const RobotModel& model) {
  MotionLibrary lib;
  for (const Motion& m : generate_motions(model))
    lib.motions_.push_back(parse_motion(motion_file_text(m), m.name + ".yaml", model));
  return lib;
}

const Motion& MotionLibrary::get(const std::string& name) const {
  for (const Motion& m : motions_)
    if (m.name == name) return m;
  throw InputError("motion library: no motion '" + name + "'");
}

}  // namespace spotkick::robot
