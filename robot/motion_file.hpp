// One keyframe motion as loaded from assets/motions/NAME.yaml (file format in
// assets/motions/README.md): named joints, keys of joint angles, per-key durations, an
// interpolation kind and, for walks, the odometry of one step. Degrees and milliseconds live
// only in the file; a Motion holds rad and s. Every joint is checked against the URDF at
// load: an unknown joint, an angle outside the joint's limits, a bad duration or an unknown
// key throws InputError naming file, line, key and value.
#pragma once

#include <string>
#include <vector>

#include "robot/kinematics.hpp"
#include "robot/robot_model.hpp"

namespace spotkick::robot {

enum class MotionKind { stand, walk, kick, dive, get_up };
enum class Interpolation { linear, smooth };

/// One key: the angles reached DURATION_S after the previous key.
struct Keyframe {
  double duration_s = 0.0;         ///< s; 0 only for the first key
  std::vector<double> angles_rad;  ///< one per Motion::joints
  bool swing = false;              ///< kicks: the duration is divided by the kick strength
};

/// Odometry of one walk step, robot frame.
struct StepOdometry {
  double period_s = 0.0;  ///< s per step
  double dx_m = 0.0;      ///< forward
  double dy_m = 0.0;      ///< left
  double dyaw_rad = 0.0;  ///< counter-clockwise
};

struct Motion {
  std::string name;
  MotionKind kind = MotionKind::stand;
  Interpolation interpolation = Interpolation::linear;
  double pelvis_height_m = 0.23;  ///< hip axis above the ground the keys were solved for
  std::vector<std::string> joint_names;
  std::vector<int> joints;  ///< model joint indices, like joint_names
  std::vector<Keyframe> keys;
  StepOdometry step;  ///< walks only

  /// Total time with swing keys stretched by SWING_STRETCH (1 / kick strength).
  double duration_s(double swing_stretch = 1.0) const;
  /// Writes the motion's joints into Q at time T (clamped to the motion).
  void sample(double t, double swing_stretch, JointAngles& q) const;
};

/// Reads PATH (the name must equal the file stem) and checks it against MODEL.
Motion load_motion(const std::string& path, const RobotModel& model);
/// Same from TEXT as if read from FILE_NAME.
Motion parse_motion(const std::string& text, const std::string& file_name, const RobotModel& model);
/// The canonical file text of M (fixed number format: byte-reproducible). HEADER lines are
/// written as comments at the top.
std::string format_motion(const Motion& m, const std::string& header);

const char* to_string(MotionKind k);
const char* to_string(Interpolation i);

}  // namespace spotkick::robot
