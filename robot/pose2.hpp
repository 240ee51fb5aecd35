// A planar pose on the ground, the robot frame of kicker and keeper.
#pragma once

#include <Eigen/Geometry>

namespace spotkick::robot {

/// A planar pose on the ground: x, y in m, yaw in rad.
struct Pose2 {
  double x = 0, y = 0, yaw = 0;
  Eigen::Isometry3d to_isometry(double z = 0.0) const;
  /// This pose moved by (dx, dy, dyaw) expressed in its own frame.
  Pose2 moved(double dx, double dy, double dyaw) const;
};

}  // namespace spotkick::robot
