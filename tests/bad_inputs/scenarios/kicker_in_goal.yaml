# The kicker starts inside the goal.
kicker: {start: [4.7, 0.1, 180]}
