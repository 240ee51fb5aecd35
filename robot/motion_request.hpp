// What behaviour asks of the body each control tick. Plain data, robot frame, SI units.
#pragma once

namespace spotkick::robot {

enum class Foot { left, right };

/// Walk with these velocities (clamped by GaitParams); all zero means stand still.
struct WalkRequest {
  double vx_mps = 0.0;       ///< forward
  double vy_mps = 0.0;       ///< left
  double omega_radps = 0.0;  ///< counter-clockwise
};

struct KickRequest {
  Foot foot = Foot::right;
  double strength = 1.0;  ///< 0.3..1, scales the swing speed
  /// Where the kicker expects the ball: this far ahead of the robot origin on the kicking
  /// foot's line (a kick's direction error turns the body about that point).
  double spot_x_m = 0.15;
};

/// A dive plays dive_left / dive_right at once, interrupting a step (a dive is a fall: it
/// need not wait for the feet to come home). The base pose is the caller's (keeper_agent).
struct DiveRequest {
  Foot side = Foot::left;  ///< toward the robot's own left or right
};

struct MotionRequest {
  enum class Kind { stand, walk, kick, dive };
  Kind kind = Kind::stand;
  WalkRequest walk;
  KickRequest kick;
  DiveRequest dive;
};

/// Head joint targets, rad; tilt > 0 looks down.
struct HeadRequest {
  double pan_rad = 0.0;
  double tilt_rad = 0.5;
};

}  // namespace spotkick::robot
