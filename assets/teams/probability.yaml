# As paper, with the error-aware planner: it aims where its own kick error (from the robot
# profile) gives the highest scoring probability instead of the widest gap's middle.
name: probability
behavior: ../behavior/paper.yaml
kicker: {params: ../behavior/params_max_probability.yaml, profile: kidsize}
keeper: {script: dive, reaction_delay_s: 0.20, reaction_jitter_s: 0.05, dive_speed_mps: 1.2}
