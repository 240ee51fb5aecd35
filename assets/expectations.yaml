# Bounds of the CI statistics gate (scripts/stats_gate.sh, ctest label `stats`), checked by
# `spotkick stats --expect`. A rate bound fails only when the whole Wilson 95% interval lies
# on the wrong side of it, so sampling noise does not flap CI; the other metrics are checked
# on their value. Numbers from 100-episode runs per scenario (seed 2026) on 2026-12-13:
# goal rate 100% everywhere except keeper_dive; median time to shot 9.4-10.6 s; mean shot
# speed 3.45 m/s. keeper_dive (the humanoid keeper, 0.20 s +- 0.05 s reaction): 61% [51%, 70%]
# (the gate caught the kick slowing from 3.72 to 3.45 m/s when penetration recovery became
# split-impulse only, and the box keeper's dive turning into a humanoid's: 45% -> 82% goals
# at the old 0.41 s delay, which is why the scenario's delay changed). The issue's targets are no keeper >= 95%, static centred keeper >= 90%,
# swaying keeper >= 70%, median time to shot <= 25 s.
scenarios:
  no_keeper:
    episodes: {min: 100}
    goal_rate: {min: 0.95}
    timeout_rate: {max: 0.05}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
  keeper_static_centre:
    goal_rate: {min: 0.90}
    timeout_rate: {max: 0.05}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
  keeper_static_left:
    goal_rate: {min: 0.90}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
  keeper_sway:
    goal_rate: {min: 0.70}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
  default:
    goal_rate: {min: 0.70}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
  keeper_track:
    goal_rate: {min: 0.85}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
  keeper_dive:
    # A two-sided band: the dive is meant to be a contest, neither hopeless nor harmless.
    goal_rate: {min: 0.35, max: 0.85}
    save_rate: {min: 0.10}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
  ball_offset:
    goal_rate: {min: 0.90}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
  dim_light:
    goal_rate: {min: 0.90}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
  spot_light:
    goal_rate: {min: 0.90}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
