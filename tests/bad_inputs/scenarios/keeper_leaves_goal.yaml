# bad input case (tests/bad_inputs/cases.txt)
keeper: {script: sway, y_m: 1.0, amplitude_m: 0.6}
