# bad input case (tests/bad_inputs/cases.txt)
camera: {exposure_min_ms: 9, exposure_max_ms: 5}
