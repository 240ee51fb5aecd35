// The gait's definition: speed, acceleration and step limits, slip noise (SI). A scenario's
// kicker.gait section sets them (assets/scenarios/README.md); the keeper uses its own.
#pragma once

namespace spotkick::robot {

/// Gait definition with documented limits (SI).
struct GaitParams {
  double max_vx_mps = 0.20;          ///< forward speed limit
  double min_vx_mps = -0.08;         ///< backward speed limit
  double max_vy_mps = 0.08;          ///< sideways speed limit
  double max_omega_radps = 0.7;      ///< turn rate limit
  double accel_mps2 = 0.4;           ///< velocity change limit (omega: accel / 0.1 m)
  double step_period_s = 0.28;       ///< one swing
  double step_height_m = 0.03;       ///< swing apex above the ground
  double hip_height_m = 0.23;        ///< pelvis (hip axis) above the ground while walking
  double slip_sigma = 0.05;          ///< relative std-dev of each step's real displacement
  double slip_yaw_sigma_rad = 0.01;  ///< std-dev of yaw slip per step
  double head_speed_radps = 4.0;     ///< head joint rate limit
  /// Kick execution error, drawn per kick (robot profiles, assets/profiles/): the kicking
  /// leg's hip yaw is offset by N(0, sd) during the kick (the swing and the toe face turn
  /// with it), and the swing's speed is scaled by 1 + N(0, sd).
  double kick_direction_sd_rad = 0.0;
  double kick_speed_rel_sd = 0.0;
  /// Falls (robot profiles): the probability of falling instead of taking a step is
  /// fall_per_step + fall_per_step_speed * s^2 + fall_per_step_turn * w^2, with s and w the
  /// step's speed and turn rate as fractions of the limits; after a kick, fall_per_kick. A
  /// fall tips the body over, it lies fall_lie_s, then plays the get_up motion.
  double fall_per_step = 0.0;
  double fall_per_step_speed = 0.0;
  double fall_per_step_turn = 0.0;
  double fall_per_kick = 0.0;
  double fall_lie_s = 1.0;
};

}  // namespace spotkick::robot
