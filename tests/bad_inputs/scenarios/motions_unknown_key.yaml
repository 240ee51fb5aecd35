# bad input case (tests/bad_inputs/cases.txt)
kicker: {motions: ../motions/unknown_key}
