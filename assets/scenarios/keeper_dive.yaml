# The keeper waits in the centre and dives toward the predicted crossing point 0.25 s after
# the kick, at 1.5 m/s, tipping over sideways.
keeper: {script: dive, reaction_delay_s: 0.25, dive_speed_mps: 1.5}
