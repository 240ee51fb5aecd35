# bad input case (tests/bad_inputs/cases.txt)
ball: 0.07
