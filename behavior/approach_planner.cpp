#include "behavior/approach_planner.hpp"
#include "common/angles.hpp"

#include <algorithm>
#include <cmath>

namespace spotkick::behavior {

namespace {

Eigen::Vector2d unit_to(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return d.norm() > 1e-9 ? Eigen::Vector2d(d / d.norm()) : Eigen::Vector2d(1, 0);
}

}  // namespace

robot::Pose2 kick_pose(const Eigen::Vector2d& ball, const Eigen::Vector2d& target, robot::Foot foot,
                       const BehaviorParams& params) {
  const Eigen::Vector2d u = unit_to(ball, target);
  const double yaw = std::atan2(u.y(), u.x());
  const double foot_y = foot == robot::Foot::left ? params.foot_y_m : -params.foot_y_m;
  // ball = pose + R(yaw) * (kick_spot_x, foot_y)
  const Eigen::Vector2d left(-u.y(), u.x());
  const Eigen::Vector2d p = ball - params.kick_spot_x_m * u - foot_y * left;
  return {p.x(), p.y(), yaw};
}

robot::Pose2 standoff_pose(const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                           double standoff_m) {
  const Eigen::Vector2d u = unit_to(ball, target);
  const Eigen::Vector2d p = ball - standoff_m * u;
  return {p.x(), p.y(), std::atan2(u.y(), u.x())};
}

Eigen::Vector2d local_waypoint(const robot::Pose2& robot, const robot::Pose2& goal,
                               const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                               double clearance_m) {
  const Eigen::Vector2d u = unit_to(ball, target);
  const Eigen::Vector2d left(-u.y(), u.x());
  const Eigen::Vector2d rel = Eigen::Vector2d(robot.x, robot.y) - ball;
  const double behind = -rel.dot(u);  // > 0: robot on the far side from the target
  if (behind > 0.5 * clearance_m) return {goal.x, goal.y};
  // Beside or in front of the ball: go around it on the robot's side.
  const double side = rel.dot(left) >= 0 ? 1.0 : -1.0;
  return ball - clearance_m * u + side * clearance_m * left;
}

robot::WalkRequest walk_command(const robot::Pose2& robot, const robot::Pose2& goal,
                                const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                                const BehaviorParams& params, double gain) {
  const Eigen::Vector2d way = local_waypoint(robot, goal, ball, target, params.ball_clearance_m);
  const Eigen::Vector2d d = way - Eigen::Vector2d(robot.x, robot.y);
  const double c = std::cos(robot.yaw), s = std::sin(robot.yaw);
  const Eigen::Vector2d e(c * d.x() + s * d.y(), -s * d.x() + c * d.y());  // robot frame
  const double dist = e.norm();
  // Far away: face the way point and walk; close: hold the goal heading and side-step.
  const double face = dist > 0.4 ? std::atan2(d.y(), d.x()) : goal.yaw;
  const double yaw_err = wrap_angle(face - robot.yaw);
  robot::WalkRequest w;
  w.omega_radps = gain * 2.0 * yaw_err;
  const double forward_ok = std::max(0.0, std::cos(yaw_err));
  w.vx_mps = gain * 1.2 * e.x() * forward_ok;
  w.vy_mps = gain * 1.2 * e.y();
  return w;
}

}  // namespace spotkick::behavior
