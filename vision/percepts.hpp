// Percepts: plain data in the robot frame (docs/design.md, Coordinate frames: origin on the ground
// between the feet, x forward, y left, z up), with a status and a verify(). Filled by
// vision::Pipeline from camera images, or by an oracle from ground truth.
#pragma once

#include <Eigen/Core>

namespace spotkick::vision {

enum class SeenStatus { not_seen, seen };

struct BallPercept {
  SeenStatus status = SeenStatus::not_seen;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< ball centre on the ground, robot frame
  Eigen::Vector2d image_center_px = Eigen::Vector2d::Zero();
  double image_radius_px = 0.0;
  double confidence = 0.0;  ///< 0..1
  bool verify() const;
};

struct GoalPercept {
  SeenStatus left_post = SeenStatus::not_seen;
  SeenStatus right_post = SeenStatus::not_seen;
  /// Post foot, robot frame: the point of the post's base nearest the camera, which is what
  /// the lowest post pixel sees (post_axis_from_foot gives the axis the field defines).
  Eigen::Vector2d left_post_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d right_post_m = Eigen::Vector2d::Zero();
  /// One post seen alone whose side could not be told (no crossbar in view); never set
  /// together with left_post or right_post.
  SeenStatus unknown_post = SeenStatus::not_seen;
  Eigen::Vector2d unknown_post_m = Eigen::Vector2d::Zero();
  bool verify() const;
};

/// The one conversion between the two post conventions: a post percept is its foot (nearest
/// base point as seen from VIEWER), the field, the oracle and the behaviour's belief use the
/// post's axis. RADIUS is the post's; the three points lie on one line.
inline Eigen::Vector2d post_foot_from_axis(const Eigen::Vector2d& axis, double radius,
                                           const Eigen::Vector2d& viewer) {
  const Eigen::Vector2d d = viewer - axis;
  const double n = d.norm();
  return n > radius ? Eigen::Vector2d(axis + radius / n * d) : axis;
}
inline Eigen::Vector2d post_axis_from_foot(const Eigen::Vector2d& foot, double radius,
                                           const Eigen::Vector2d& viewer) {
  const Eigen::Vector2d d = foot - viewer;
  const double n = d.norm();
  return n > 0.0 ? Eigen::Vector2d(foot + radius / n * d) : foot;
}

struct KeeperPercept {
  SeenStatus status = SeenStatus::not_seen;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< keeper's foot point, robot frame
  double half_width_m = 0.0;                             ///< lateral half extent
  bool verify() const;
};

struct Percepts {
  double time_s = 0.0;
  BallPercept ball;
  GoalPercept goal;
  KeeperPercept keeper;
  bool verify() const { return ball.verify() && goal.verify() && keeper.verify(); }
};

}  // namespace spotkick::vision
