# bad input case (tests/bad_inputs/cases.txt)
camera: {noise_sigma: 3}
