// The pitch a World is built from: field lines, the attacked goal and the ball, in SI units
// (read from a scenario's field:, goal: and ball: sections). Defaults follow the RoboCup
// Humanoid KidSize laws (2025). Also the one definition of where a post stands.
#pragma once

#include <Eigen/Core>

namespace spotkick::sim {

struct FieldDef {
  double length_m = 9.0;  ///< touch line length (x)
  double width_m = 6.0;   ///< goal line length (y)
  double border_m = 1.0;  ///< carpet beyond the lines
  double line_width_m = 0.05;
  double penalty_mark_m = 1.5;  ///< from the goal line
  double centre_circle_diameter_m = 1.5;
  double goal_area_depth_m = 1.0;
  double goal_area_width_m = 3.0;
};

struct GoalDef {
  double width_m = 2.6;   ///< inner distance between the posts
  double height_m = 1.2;  ///< lower edge of the crossbar
  double depth_m = 0.6;
  double post_diameter_m = 0.1;
};

struct BallDef {
  double radius_m = 0.07;
  double mass_kg = 0.2;
  double friction = 0.5;
  /// Bullet's coefficient (m): resistance torque / normal force. 0.0057 gives the constant
  /// deceleration (5/7) mu_r g / r = 0.57 m/s^2 of a real RoboCup ball on artificial grass
  /// (the Webots calibration, cyberbotics/webots pull request 2878: 0.841 m/s rolled 0.621 m).
  double rolling_friction = 0.0057;
  double spinning_friction = 0.0015;
  /// Bullet multiplies it with the other body's: the carpet's 1.0 makes the ball-carpet
  /// pair 0.5, so a 2 m drop bounces to 2 * 0.5^2 = 0.5 m, as the real ball of the same
  /// calibration did; the kicker's foot (0.6) makes the kick's 0.3.
  double restitution = 0.5;
  Eigen::Vector2d spot = Eigen::Vector2d(3.0, 0.0);  ///< default: the penalty mark
};

/// x of the attacked goal line (the goal is at +x, the field centred on the origin).
inline double goal_line_x(const FieldDef& field) { return 0.5 * field.length_m; }

/// Ground point of a post's axis; SIDE +1 is the left post (+y), -1 the right. The posts
/// stand wholly behind the goal line and outside the inner width: axis one radius beyond both.
inline Eigen::Vector2d post_axis_xy(const FieldDef& field, const GoalDef& goal, int side) {
  const double r = 0.5 * goal.post_diameter_m;
  return {goal_line_x(field) + r, side * (0.5 * goal.width_m + r)};
}

}  // namespace spotkick::sim
