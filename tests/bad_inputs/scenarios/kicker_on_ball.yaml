# The kicker starts where the ball is.
kicker: {start: [3.0, 0.0, 0]}
