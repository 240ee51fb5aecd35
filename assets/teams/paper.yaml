# The reference team: the paper's automaton (formula 4) with the widest-gap shot planner,
# the kid-size robot profile, and the scripted diving keeper of keeper_dive.yaml (reaction
# 0.20 s +- 0.05 s, 1.2 m/s). Every other shipped team differs from it in one thing.
name: paper
behavior: ../behavior/paper.yaml
kicker: {params: ../behavior/params.yaml, profile: kidsize}
keeper: {script: dive, reaction_delay_s: 0.20, reaction_jitter_s: 0.05, dive_speed_mps: 1.2}
