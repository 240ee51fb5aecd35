// Rolling (receding-horizon) approach, the paper's section 1: every tick, from fresh
// percepts, plan a short local path to the pre-kick pose behind the ball on the target
// line and return the first walk command of it. A via point beside the ball keeps the body
// clear of it until the robot is behind the ball.
#pragma once

#include <Eigen/Core>

#include "behavior/behavior_types.hpp"

namespace spotkick::behavior {

/// Pose that puts the ball at the kick spot of FOOT facing TARGET (field frame).
robot::Pose2 kick_pose(const Eigen::Vector2d& ball, const Eigen::Vector2d& target, robot::Foot foot,
                       const BehaviorParams& params);

/// Pose STANDOFF_M behind the ball on the ball->target line, facing the target.
robot::Pose2 standoff_pose(const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                           double standoff_m);

/// The local path's next point: GOAL itself, or a via point beside the ball when the robot
/// is not yet behind it.
Eigen::Vector2d local_waypoint(const robot::Pose2& robot, const robot::Pose2& goal,
                               const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                               double clearance_m);

/// Walk command toward GOAL through local_waypoint; GAIN scales all speeds (creeping < 1).
robot::WalkRequest walk_command(const robot::Pose2& robot, const robot::Pose2& goal,
                                const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                                const BehaviorParams& params, double gain = 1.0);

}  // namespace spotkick::behavior
