// What the agent keeper believes, rebuilt from its own percepts only: its ball filter (the
// sightings moved from its robot frame into the field by its own odometry), the ball now
// and the predicted crossing of its goal line.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "behavior/keeper/ball_tracker.hpp"
#include "behavior/keeper/keeper_types.hpp"

namespace spotkick::behavior {

struct KeeperBelief {
  explicit KeeperBelief(const KeeperParams& params)
      : tracker(params.tracker), lost_s(params.lost_s) {}

  /// One camera tick: a delivered ball sighting updates the filter, then it is moved to now.
  void update(const KeeperInput& in, const FieldInfo& field);

  BallTracker tracker;
  double time_s = 0.0;
  robot::Pose2 pose;                           ///< its own, from the input
  std::optional<Eigen::Vector2d> ball;         ///< the filter's ball now, field frame
  std::optional<CrossingPrediction> crossing;  ///< of the goal line, from the filter
  bool seen_recently = false;                  ///< the filter used a sighting within lost_s
  double lost_s;
};

/// Where on its line the keeper halves the angle the goal subtends at BALL (the angle
/// bisector from the ball through the goal mouth), within +- REACH_Y.
double bisector_y(const Eigen::Vector2d& ball, const FieldInfo& field, double reach_y);

}  // namespace spotkick::behavior
