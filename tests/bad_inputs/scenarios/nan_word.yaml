# bad input case (tests/bad_inputs/cases.txt)
ball: {friction: nan}
