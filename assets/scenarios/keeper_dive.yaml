# The keeper waits in the centre and dives toward the predicted crossing point, at 1.2 m/s
# and tipping over sideways, after a reaction delay drawn per episode: 0.20 s +- 0.05 s.
# The humanoid keeper blocks a rolling shot with its legs and feet, so it must be quick:
# over 60 episodes (seed 2026, 2026-12-13) a 0.15 s delay saved 72%, 0.25 s 33%, 0.34 s
# 33%, 0.41 s 18% (100 episodes); 0.20 s makes this a contest by design.
keeper: {script: dive, reaction_delay_s: 0.20, reaction_jitter_s: 0.05, dive_speed_mps: 1.2}
