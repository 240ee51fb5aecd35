# bad input case (tests/bad_inputs/cases.txt)
ball: {spot: [6.0, 0.0]}
