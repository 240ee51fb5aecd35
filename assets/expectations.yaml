# Bounds of the CI statistics gate (scripts/stats_gate.sh, ctest label `stats`), checked by
# `spotkick stats --expect`. A rate bound fails only when the whole Wilson 95% interval lies
# on the wrong side of it, so sampling noise does not flap CI; the other metrics are checked
# on their value. Numbers from 100-episode runs per scenario (seed 2026) on 2026-12-13:
# goal rate 100% everywhere except keeper_dive; median time to shot 9.4-10.6 s; mean shot
# speed 3.45 m/s. keeper_dive (the humanoid keeper, 0.20 s +- 0.05 s reaction): 61% [51%, 70%]
# (the gate caught the kick slowing from 3.72 to 3.45 m/s when penetration recovery became
# split-impulse only, and the box keeper's dive turning into a humanoid's: 45% -> 82% goals
# at the old 0.41 s delay, which is why the scenario's delay changed). On 2026-12-15 the ball
# was calibrated to a real ball's roll (0.57 m/s^2 instead of 0.15): shots arrive slower, the
# mean shot speed is 3.39 m/s and keeper_dive fell from 55% [45, 64] to 26% [18, 35] goals,
# so its lower band went from 0.35 to 0.15 (still a contest, not hopeless). The issue's
# targets are no keeper >= 95%, static centred keeper >= 90%, swaying keeper >= 70%, median
# time to shot <= 25 s.
#
# These are sanity bands, wide on purpose. The sensitive check is the regression baseline
# (assets/gate_baseline.json, the same 100 episodes per scenario measured before): Fisher's
# exact test on each goal rate and Welch's test on the mean shot speed and time to shot;
# stats_gate.sh prints the drop it detects. The shot-speed band is B-Human's range of NAO
# kick speeds, 0.5 to 5.4 m/s (published kick figures): a mean outside it is no kick a
# kid-size robot makes.
scenarios:
  no_keeper:
    episodes: {min: 100}
    goal_rate: {min: 0.95}
    timeout_rate: {max: 0.05}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
    mean_shot_speed_mps: {min: 0.5, max: 5.4}
  keeper_static_centre:
    goal_rate: {min: 0.90}
    timeout_rate: {max: 0.05}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
    mean_shot_speed_mps: {min: 0.5, max: 5.4}
  keeper_static_left:
    goal_rate: {min: 0.90}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
    mean_shot_speed_mps: {min: 0.5, max: 5.4}
  keeper_sway:
    goal_rate: {min: 0.70}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
    mean_shot_speed_mps: {min: 0.5, max: 5.4}
  default:
    goal_rate: {min: 0.70}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
    mean_shot_speed_mps: {min: 0.5, max: 5.4}
  keeper_track:
    goal_rate: {min: 0.85}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
    mean_shot_speed_mps: {min: 0.5, max: 5.4}
  keeper_dive:
    # A two-sided band: the dive is meant to be a contest, neither hopeless nor harmless.
    goal_rate: {min: 0.15, max: 0.85}
    save_rate: {min: 0.10}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
    mean_shot_speed_mps: {min: 0.5, max: 5.4}
  ball_offset:
    goal_rate: {min: 0.90}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
    mean_shot_speed_mps: {min: 0.5, max: 5.4}
  dim_light:
    goal_rate: {min: 0.90}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
    mean_shot_speed_mps: {min: 0.5, max: 5.4}
  spot_light:
    goal_rate: {min: 0.90}
    error_rate: {max: 0.0}
    median_time_to_shot_s: {max: 25}
    mean_shot_speed_mps: {min: 0.5, max: 5.4}
