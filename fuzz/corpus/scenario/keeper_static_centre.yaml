# The keeper stands still in the middle of the goal.
keeper: {script: static, y_m: 0.0}
