# bad input case (tests/bad_inputs/cases.txt)
kicker: {motions: ../motions/binary_nul}
