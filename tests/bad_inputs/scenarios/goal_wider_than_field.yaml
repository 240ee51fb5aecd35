# bad input case (tests/bad_inputs/cases.txt)
goal: {width_m: 7.0}
