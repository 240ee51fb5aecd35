# The keeper waits in the centre and dives toward the predicted crossing point 0.35 s after
# the ball comes into play, at 1.2 m/s, tipping over sideways.
keeper: {script: dive, reaction_delay_s: 0.35, dive_speed_mps: 1.2}
