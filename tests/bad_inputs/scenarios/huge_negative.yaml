# bad input case (tests/bad_inputs/cases.txt)
keeper: {phase_deg: -1e400}
