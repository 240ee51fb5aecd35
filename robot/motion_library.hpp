// The set of motions a GaitPlayer plays, loaded once and shared by every episode: either the
// files of a motion folder (assets/motions/) or the same motions made in memory by the
// generator and passed through the file format, so both play identically.
#pragma once

#include <string>
#include <vector>

#include "robot/motion_file.hpp"
#include "robot/motion_request.hpp"

namespace spotkick::robot {

class MotionLibrary {
 public:
  /// Loads DIR/NAME.yaml for every generated motion name; InputError on a missing or bad file.
  static MotionLibrary load(const std::string& dir, const RobotModel& model);
  /// The generator's motions with default parameters, rounded through the file format.
  static MotionLibrary generated(const RobotModel& model);

  /// The motion NAME; throws InputError when there is none.
  const Motion& get(const std::string& name) const;
  const Motion& kick(Foot foot) const {
    return get(foot == Foot::left ? "kick_left" : "kick_right");
  }
  const std::vector<Motion>& motions() const { return motions_; }

 private:
  std::vector<Motion> motions_;
};

}  // namespace spotkick::robot
