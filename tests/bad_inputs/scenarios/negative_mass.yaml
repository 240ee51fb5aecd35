# bad input case (tests/bad_inputs/cases.txt)
ball: {mass_kg: -0.2}
