# bad input case (tests/bad_inputs/cases.txt)
ball: {spot: 3.0}
