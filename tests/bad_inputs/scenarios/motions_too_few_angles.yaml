# bad input case (tests/bad_inputs/cases.txt)
kicker: {motions: ../motions/too_few_angles}
