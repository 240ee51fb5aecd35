// A robot profile: the kicker's execution noise and body limits in one file
// (assets/profiles/NAME.yaml; keys, units and each value's source in assets/profiles/README.md
// and docs/realism.md). `ideal` is the bench's original robot (kept for regression and to
// isolate the behaviour), `kidsize` a KidSize robot as public figures describe it. A scenario
// names one (kicker.profile) and may override any of its keys in a `profile:` section.
#pragma once

#include <string>

#include "robot/gait_params.hpp"

namespace spotkick {
class YamlMap;
}

namespace spotkick::robot {

/// Where the behaviour accepts the ball for a kick, relative to the kick spot (robot frame).
struct KickZone {
  double tol_x_m = 0.025;      ///< ball ahead/behind the kick spot
  double tol_y_m = 0.018;      ///< ball beside it
  double tol_yaw_rad = 0.08;   ///< heading error to the aim
  double stop_fraction = 0.5;  ///< the robot stops lining up once inside this part of the zone
};

struct RobotProfile {
  std::string name;  ///< the file's `name:` (its stem unless it says otherwise)
  std::string file;  ///< where it was read from
  GaitParams gait;   ///< walk limits, foot slip, the kick's execution error and falls
  KickZone kick_zone;
};

/// Reads PATH; throws InputError naming file, line, key and value.
RobotProfile load_robot_profile(const std::string& path);
/// The same from TEXT, named FILE_NAME in errors (tests, fuzzers).
RobotProfile parse_robot_profile(const std::string& text, const std::string& file_name);
/// Reads the profile sections (gait, kick, kick_zone, falls) of TOP over P's values: the profile
/// file's reader, and the scenario's `profile:` overrides. Unknown keys inside a section
/// are refused; TOP's own unknown keys are left to the caller.
void read_robot_profile_sections(YamlMap& top, RobotProfile& p);

}  // namespace spotkick::robot
