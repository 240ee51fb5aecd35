# bad input case (tests/bad_inputs/cases.txt)
ball: {spot: [3.0, 0.0, 1.0]}
