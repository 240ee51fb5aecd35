# A KidSize humanoid as public figures describe it: the kick's direction and speed vary
# from kick to kick, and the robot kicks as soon as the ball is inside its kick zone.
# Units are in the key names; the source of every number: README.md here.
name: kidsize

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
  direction_sd_deg: 5.0     # Rhoban Sigmaban+ classic kick model
  speed_rel_sd: 0.05        # Rhoban's distance sd 0.1 halved: distance ~ speed^2

kick_zone:
  tol_x_m: 0.04             # Rhoban's +-4 cm (lateral), along x too
  tol_y_m: 0.04             # Rhoban's kick zone: +-4 cm laterally
  tol_yaw_rad: 0.0873       # Rhoban's +-5 deg
  stop_fraction: 1.0        # kicks as soon as the ball is inside the zone

falls:                      # estimates, not measurements (README.md here says why)
  per_step: 0.0005          # a step at walking pace: 1 in 2000
  per_step_at_full_speed: 0.002  # added at full speed (x (speed / limit)^2)
  per_step_at_full_turn: 0.002   # added at full turn rate (x (rate / limit)^2)
  per_kick: 0.05            # a full-strength kick: 1 in 20 ends on the ground
  lie_s: 1.0                # lies this long, then plays get_up (3 s)
