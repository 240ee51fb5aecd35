# bad input case (tests/bad_inputs/cases.txt)
camera: {model: ideal, distortion: [-0.3, 0.1, 0, 0, 0]}
