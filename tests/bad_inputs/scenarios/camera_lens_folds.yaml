# bad input case (tests/bad_inputs/cases.txt)
camera: {distortion: [-1.5, 0, 0, 0, 0]}
