# The keeper waits in the centre and dives toward the predicted crossing point, at 1.2 m/s
# and tipping over sideways, after a reaction delay drawn per episode: 0.41 s +- 0.05 s.
# With the default kick (3.45 m/s) the keeper reaches corner shots up to a delay of about
# 0.40 s and misses them from 0.42 s (measured 2026-12-13), so this is a contest by design.
keeper: {script: dive, reaction_delay_s: 0.41, reaction_jitter_s: 0.05, dive_speed_mps: 1.2}
