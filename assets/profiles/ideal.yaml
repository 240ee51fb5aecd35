# The bench's original robot: a kick without execution error, lining up to half the kick
# zone before kicking. Kept for regression and to isolate the behaviour from the body.
# Units are in the key names; where each number comes from: README.md here.
name: ideal

gait:
  max_vx_mps: 0.20          # this model's gait (the walk files are solved at these limits)
  min_vx_mps: -0.08
  max_vy_mps: 0.08
  max_omega_radps: 0.7
  accel_mps2: 0.4
  step_period_s: 0.28
  slip_sigma: 0.05          # relative sd of each step's real displacement (foot placement)
  slip_yaw_sigma_rad: 0.01  # sd of each step's yaw slip at full effort

kick:
  direction_sd_deg: 0.0     # no execution error: the contact alone spreads the ball
  speed_rel_sd: 0.0

kick_zone:
  tol_x_m: 0.025            # the behaviour's original line-up tolerances
  tol_y_m: 0.018
  tol_yaw_rad: 0.08         # 4.6 deg
  stop_fraction: 0.5        # lines up to half the zone, then kicks

falls:
  per_step: 0.0             # never falls
  per_step_at_full_speed: 0.0
  per_step_at_full_turn: 0.0
  per_kick: 0.0
  lie_s: 1.0                # (would lie this long before getting up)
