# Thresholds of the agent goalkeeper (policy `agent`). Units in the key names. Every key is
# optional (the built-in default is the value written here); unknown keys are errors. A
# scenario picks another file with keeper.params. Sources: README.md here.

tracker:                     # the ball filter (constant velocity + rolling deceleration)
  decel_mps2: 0.57           # the rolling deceleration of the calibrated ball (robot profiles)
  accel_noise_mps2: 1.0      # process noise (bumps, spin): an estimate
  meas_sd_m: 0.01            # sighting std-dev near the camera ...
  meas_sd_per_m: 0.015       # ... plus this per metre: 1.5 % of the distance (the vision's
                             # median error with the head moving or a JPEG frame, 0.9-1.2 %,
                             # rounded up for a moving ball)
  gate_sigma: 4.0            # sightings farther than this many sd from the prediction are gated
  max_speed_mps: 8.0         # two gated sightings agreeing within this speed restart the track
  initial_speed_sd_mps: 0.5  # velocity sd of a new track

symbolizer:
  lost_s: 0.5                # k2 (ball lost) after this long without a used sighting
  moving_mps: 0.4            # k3: toward the goal faster than this
  on_target_margin_m: 0.1    # crossings farther than this outside the posts are let go
  step_share: 0.5            # k4 counts on half of what side-stepping covers in the time left
  dive_margin_s: 0.0         # k5: dive when the ball arrives within the dive's time plus one
                             # frame period (the last frame it can) plus this
  dive_sd_max_m: 0.09        # ... when the crossing's sd is at most this (half the body's cover,
                             # body_reach 0.18 m); a less certain prediction waits for the
                             # last moment (a dive cannot be steered once begun)

position:
  spot_distance_m: 1.5       # before it has seen the ball it looks at the penalty mark
