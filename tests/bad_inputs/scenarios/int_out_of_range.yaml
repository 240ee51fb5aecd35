# bad input case (tests/bad_inputs/cases.txt)
camera: {width: 8}
