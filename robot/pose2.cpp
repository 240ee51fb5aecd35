#include "robot/pose2.hpp"

#include <cmath>

#include "common/angles.hpp"

namespace spotkick::robot {

Eigen::Isometry3d Pose2::to_isometry(double z) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

Pose2 Pose2::moved(double dx, double dy, double dyaw) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {x + c * dx - s * dy, y + s * dx + c * dy, wrap_angle(yaw + dyaw)};
}

}  // namespace spotkick::robot
