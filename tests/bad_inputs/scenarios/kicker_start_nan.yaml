# bad input case (tests/bad_inputs/cases.txt)
kicker: {start: [2.0, 0.0, .nan]}
