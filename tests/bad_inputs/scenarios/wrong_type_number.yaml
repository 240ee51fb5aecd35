# bad input case (tests/bad_inputs/cases.txt)
ball: {radius_m: small}
