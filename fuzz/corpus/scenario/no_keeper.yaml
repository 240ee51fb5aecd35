# An empty goal: the kicker only has to find, approach and kick the ball.
keeper: {script: none}
