# bad input case (tests/bad_inputs/cases.txt)
camera: {width: 99999999999999999999}
