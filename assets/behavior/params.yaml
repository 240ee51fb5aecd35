# Thresholds of the penalty kicker's behaviour (the paper's automaton and its options).
# Units are in the key names: _m metres, _rad radians, _s seconds. Every key is optional
# (the built-in default is the value written here); unknown keys are errors. A scenario
# picks another file with kicker.params. Where each number comes from: README.md here.

symbolizer:
  lost_frames: 10          # w2 (ball lost) after this many frames without the ball
  near_m: 0.55             # w3 (ball near) when the ball is closer than this
  near_exit_m: 0.70        # w3 stays true until the ball is farther than this
  aligned_rad: 0.10        # w4: heading error to the target line (5.7 deg)
  aligned_offset_m: 0.05   # w4: lateral offset from the target line

kick:                      # (w5's tolerances, the kick zone, are the robot profile's)
  spot_x_m: 0.15           # ball centre ahead of the robot origin for a kick
  strength: 1.0            # 0.3..1: the strongest kick (ball speed = strength x 3.36 m/s)
  arrive_speed_mps: 5.0    # the ball should reach the aim this fast: the strength follows from
                           # the distance (5: more than the full kick gives, so a penalty is
                           # always kicked at full strength)

approach:
  standoff_m: 0.30         # q1/q2 stop this far behind the ball
  ball_clearance_m: 0.25   # keep the body this far from the ball while circling it
  search_after_frames: 30  # no ball where it was for this many frames (1 s): stand, sweep the head

timing:
  look_goal_s: 1.8         # q2 looks at the left post, the right post and the keeper: a third each
  scan_turn_after_s: 4.0   # q0 turns on the spot after scanning this long

shot_planner:
  method: widest_gap       # widest_gap (the paper's) | max_probability (knows its own error)
  aim_error_m: 0.15        # widest_gap: margin for the kick's lateral error at the goal line
  # max_probability: the planner's model of its kick, the ball and the keeper (the robot
  # profile adds its own kick direction and speed error and its kick zone):
  contact_sd_deg: 0.43     # the contact's own direction spread (measured, ideal kick)
  kick_speed_mps: 3.36     # ball speed of a full kick (measured)
  ball_decel_mps2: 0.57    # rolling deceleration of the calibrated ball
  keeper_speed_mps: 0.3    # the keeper covers ground this fast after the kick...
  keeper_reaction_s: 0.3   # ...after this reaction time

belief:
  keeper_window_s: 6.0           # keeper sightings kept this long
  keeper_velocity_window_s: 1.0  # the keeper's velocity is fitted over this window
  keeper_lead_s: 1.5             # the keeper's swept interval is led this far ahead
  ball_jump_m: 0.5               # looking away, a ball this far from the believed one is false
  post_match_m: 0.6              # a post sighting this far from the believed post is false
  lost_ball_jump_m: 2.0          # the ball lost, a sighting this far from the stale one is taken
