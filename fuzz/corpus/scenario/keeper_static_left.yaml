# The keeper stands still 0.6 m to the kicker's left of the goal centre.
keeper: {script: static, y_m: 0.6}
