# bad input case (tests/bad_inputs/cases.txt)
ball: {radius_m: 0.07, colour: orange}
