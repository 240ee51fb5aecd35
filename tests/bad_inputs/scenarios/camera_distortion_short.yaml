# bad input case (tests/bad_inputs/cases.txt)
camera: {distortion: [-0.3, 0.1]}
