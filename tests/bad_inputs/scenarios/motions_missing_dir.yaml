# bad input case (tests/bad_inputs/cases.txt)
kicker: {motions: ../motions/no_such_dir}
