# bad input case (tests/bad_inputs/cases.txt)
kicker: {start: [20.0, 0.0, 0.0]}
