// What the behaviour believes about the world between ticks: the ball kept in the field
// frame through odometry (so it survives frames where it is not seen, e.g. under the
// feet), the keeper, and the decisions taken so far (aim point, kicking foot).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "behavior/behavior_types.hpp"

namespace spotkick::behavior {

struct WorldBelief {
  robot::Pose2 robot;                        ///< odometry pose
  std::optional<Eigen::Vector2d> ball;       ///< field frame, last seen
  int frames_since_ball = 1 << 20;           ///< control ticks since the ball was seen
  std::optional<Eigen::Vector2d> keeper;     ///< field frame
  double keeper_half_width_m = 0.15;
  Eigen::Vector2d target = Eigen::Vector2d(4.5, 0.0);  ///< chosen aim point
  bool target_chosen = false;  ///< q2 has looked at the goal and chosen the target
  robot::Foot foot = robot::Foot::right;                ///< chosen kicking foot

  /// Folds one tick's input into the belief. A frame without the ball counts toward
  /// "lost" only when HEAD_ON_BALL (the head was pointed at the believed ball).
  void update(const BehaviorInput& in, bool head_on_ball);
  /// A field-frame point in the robot frame.
  Eigen::Vector2d to_robot(const Eigen::Vector2d& field) const;
  /// A robot-frame point in the field frame.
  Eigen::Vector2d to_field(const Eigen::Vector2d& robot_frame) const;
};

}  // namespace spotkick::behavior
