# bad input case (tests/bad_inputs/cases.txt)
keeper: {y_m: 1e400}
