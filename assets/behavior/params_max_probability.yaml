# The shipped thresholds (params.yaml's values, the built-in defaults) with the error-aware
# shot planner: it aims where the probability of a goal is highest under the robot profile's
# kick error instead of the middle of the widest gap. Pick it with kicker.params or
# `--params assets/behavior/params_max_probability.yaml`.
shot_planner:
  method: max_probability
