# bad input case (tests/bad_inputs/cases.txt)
camera: {exposure_max_ms: 0.3}
